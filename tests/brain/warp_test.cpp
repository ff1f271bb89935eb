#include "brain/warp.h"

#include <gtest/gtest.h>

#include "sim/controller.h"

namespace evo {
namespace {

TEST(TimeWarp, KeepsTheCycleEndsAndIsMonotone) {
  for (double p : {-0.99, -0.9, -0.5, 0.0, 0.3, 0.9, 2.0}) {
    EXPECT_DOUBLE_EQ(time_warp(0.0, p), 0.0);
    EXPECT_NEAR(time_warp(1.0, p), 1.0, 1e-15);
    double prev = 0.0;
    for (int i = 1; i <= 1000; ++i) {
      const double tau = i / 1000.0;
      const double w = time_warp(tau, p);
      EXPECT_GT(w, prev) << p << " " << tau;
      EXPECT_GE(time_warp_rate(tau, p), 1.0 - kMaxWarp - 1e-15);
      prev = w;
    }
  }
}

TEST(TimeWarp, ZeroIsIdentityAndRateIsTheDerivative) {
  for (double tau : {0.0, 0.25, 0.7, 1.0}) {
    EXPECT_DOUBLE_EQ(time_warp(tau, 0.0), tau);
    EXPECT_DOUBLE_EQ(time_warp_rate(tau, 0.0), 1.0);
  }
  const double h = 1e-6;
  for (double tau : {0.1, 0.5, 0.8})
    EXPECT_NEAR((time_warp(tau + h, 0.6) - time_warp(tau - h, 0.6)) / (2 * h), time_warp_rate(tau, 0.6), 1e-8);
  // p > 0 runs the first half faster.
  EXPECT_GT(time_warp(0.5, 0.6), 0.5);
}

TEST(TimeWarp, AWarpedStrokeTurnsTheJointByTheSameAngle) {
  // ∫ U(w(τ)) w'(τ) dτ over a cycle = ∫ U(u) du: the warp changes the timing, not the travel.
  ControllerCurve c;
  c.count = 3;
  c.points = {0.9, -0.2, 0.4, 0, 0, 0};
  const int n = 200000;
  double warped = 0.0, plain = 0.0;
  for (int i = 0; i < n; ++i) {
    const double tau = (i + 0.5) / n;
    warped += controller_value(c, time_warp(tau, 0.7)) * time_warp_rate(tau, 0.7) / n;
    plain += controller_value(c, tau) / n;
  }
  EXPECT_NEAR(warped, plain, 1e-6);
}

}  // namespace
}  // namespace evo
