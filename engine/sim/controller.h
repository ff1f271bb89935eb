#pragma once
// Piecewise-sinusoidal motor controller (Shim & Kim §4, Fig. 4; docs/physics.md, Motors).
//
// N control points p_0..p_{N-1} in [-1, 1], closed so that p_N = p_0, period D. For
// nD/N <= t < (n+1)D/N:
//   U(t) = (p_n + p_{n+1})/2 + (p_n - p_{n+1})/2 · cos((N t/D - n) π)
// U passes through p_n at t = nD/N, is C¹ at the knots (the cosine's slope is zero there) and
// infinitely smooth inside each piece.
#include <array>

namespace evo {

inline constexpr int kMinControlPoints = 2;
inline constexpr int kMaxControlPoints = 6;

struct ControllerCurve {
  int count = 2;                                   // N, 2..6
  std::array<double, kMaxControlPoints> points{};  // p_0..p_{N-1}, each in [-1, 1]
};

// U at phase s = t/D (any real; wrapped into [0, 1)).
double controller_value(const ControllerCurve& c, double phase);

// Every point 0: U is 0 at every phase, the gait never moves the joint (a rudder, which only
// a stage-2 brain swings: brain/network.h, layout rudder).
bool is_flat(const ControllerCurve& c);

// U at time t for period D.
inline double controller_value(const ControllerCurve& c, double t, double period) {
  return controller_value(c, t / period);
}

}  // namespace evo
