#include "sim/segment.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace evo {

double segment_distance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1,
                        glm::dvec3* a, glm::dvec3* b) {
  // Closest points of two segments (the standard clamped solution of the 2x2 system).
  const glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double aa = glm::dot(d1, d1), ee = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  constexpr double eps = 1e-12;
  if (aa <= eps && ee <= eps) {
    s = t = 0.0;
  } else if (aa <= eps) {
    t = std::clamp(f / ee, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (ee <= eps) {
      s = std::clamp(-c / aa, 0.0, 1.0);
    } else {
      const double bb = glm::dot(d1, d2);
      const double denom = aa * ee - bb * bb;
      s = denom > eps ? std::clamp((bb * f - c * ee) / denom, 0.0, 1.0) : 0.0;
      t = (bb * s + f) / ee;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((bb - c) / aa, 0.0, 1.0);
      }
    }
  }
  const glm::dvec3 ca = p0 + d1 * s, cb = q0 + d2 * t;
  if (a) *a = ca;
  if (b) *b = cb;
  return glm::length(ca - cb);
}

}  // namespace evo
