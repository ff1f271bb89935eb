#include "sim/controller.h"

#include <algorithm>
#include <cmath>

namespace evo {

double controller_value(const ControllerCurve& c, double phase) {
  const int n_points = std::clamp(c.count, kMinControlPoints, kMaxControlPoints);
  double s = phase - std::floor(phase);  // [0, 1)
  if (s >= 1.0) s = 0.0;                 // floor rounding at tiny negative phases
  const double x = s * n_points;         // N t / D
  const int n = std::min(int(x), n_points - 1);
  const double pn = c.points[n];
  const double pn1 = c.points[(n + 1) % n_points];
  return 0.5 * (pn + pn1) + 0.5 * (pn - pn1) * std::cos((x - n) * 3.14159265358979323846);
}

bool is_flat(const ControllerCurve& c) {
  const int n_points = std::clamp(c.count, kMinControlPoints, kMaxControlPoints);
  return std::all_of(c.points.begin(), c.points.begin() + n_points, [](double p) { return p == 0.0; });
}

}  // namespace evo
