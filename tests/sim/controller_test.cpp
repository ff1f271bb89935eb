// The piecewise-sinusoidal controller (Shim & Kim 2005, §4, Fig. 4; docs/physics.md, Motors).
#include "sim/controller.h"

#include <gtest/gtest.h>
#include <cmath>

#include "core/rng.h"

namespace evo {
namespace {

ControllerCurve random_curve(Rng& rng, int n) {
  ControllerCurve c;
  c.count = n;
  for (int i = 0; i < n; ++i) c.points[i] = rng.uniform(-1, 1);
  return c;
}

TEST(Controller, PassesThroughEveryControlPoint) {
  Rng rng(7);
  for (int n = 2; n <= 6; ++n) {
    const ControllerCurve c = random_curve(rng, n);
    const double D = 0.73;
    for (int k = 0; k < n; ++k) EXPECT_NEAR(controller_value(c, k * D / n, D), c.points[k], 1e-12) << n << " " << k;
  }
}

TEST(Controller, MatchesTheFormulaAtRandomTimes) {
  Rng rng(11);
  for (int n = 2; n <= 6; ++n) {
    const ControllerCurve c = random_curve(rng, n);
    const double D = rng.uniform(0.3, 1.2);
    for (int i = 0; i < 200; ++i) {
      const double t = rng.uniform(0, D);
      const int piece = int(std::floor(n * t / D));
      const double pn = c.points[piece], pn1 = c.points[(piece + 1) % n];
      const double u = (pn + pn1) / 2 + (pn - pn1) / 2 * std::cos((n * t / D - piece) * M_PI);
      EXPECT_NEAR(controller_value(c, t, D), u, 1e-12);
    }
  }
}

TEST(Controller, IsPeriodicAndContinuousWithZeroSlopeAtKnots) {
  Rng rng(3);
  for (int n = 2; n <= 6; ++n) {
    const ControllerCurve c = random_curve(rng, n);
    const double D = 0.5;
    for (int i = 0; i < 50; ++i) {
      const double t = rng.uniform(-3, 3);
      EXPECT_NEAR(controller_value(c, t, D), controller_value(c, t + D, D), 1e-9);
      EXPECT_NEAR(controller_value(c, t, D), controller_value(c, t + 4 * D, D), 1e-9);
    }
    for (int k = 0; k <= n; ++k) {
      const double t = k * D / n, h = 1e-7;
      const double left = controller_value(c, t - h, D), right = controller_value(c, t + h, D);
      EXPECT_NEAR(left, right, 1e-6);                                   // continuous, also at t = D
      EXPECT_NEAR((right - controller_value(c, t, D)) / h, 0.0, 1e-4);  // flat at the knot
    }
  }
}

TEST(Controller, StaysWithinTheControlPoints) {
  Rng rng(5);
  for (int n = 2; n <= 6; ++n) {
    const ControllerCurve c = random_curve(rng, n);
    double lo = 1, hi = -1;
    for (int i = 0; i < n; ++i) lo = std::min(lo, c.points[i]), hi = std::max(hi, c.points[i]);
    for (int i = 0; i < 1000; ++i) {
      const double u = controller_value(c, i / 1000.0);
      EXPECT_GE(u, lo - 1e-12);
      EXPECT_LE(u, hi + 1e-12);
    }
  }
}

}  // namespace
}  // namespace evo
