// The dynamic-resolution policy: frame times in, render scale out.
#include "app/resolution_governor.h"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <vector>

#include "core/rng.h"

namespace evo {
namespace {

constexpr double kMs = 1e-3;

// The llvmpipe setting: a 0.5 default, floor 0.33, 33.3 ms budget.
GovernorSettings software() {
  GovernorSettings s;
  s.ceiling = 0.5f;
  return s;
}

// Feeds `frames` frames whose time is cost(scale now); returns the scale after each.
std::vector<float> drive(ResolutionGovernor& g, int frames, const std::function<double(float)>& cost) {
  std::vector<float> scales;
  for (int i = 0; i < frames; ++i) scales.push_back(g.add_frame(cost(g.scale())));
  return scales;
}

// Pixels cost scale^2, plus a fixed part; with +-10 % noise from a seeded generator.
std::function<double(float)> pixel_model(double fixed_ms, double full_ms, uint64_t seed) {
  auto rng = std::make_shared<Rng>(seed);
  return [=](float s) {
    const double noise = 1.0 + 0.1 * (2.0 * rng->uniform() - 1.0);
    return (fixed_ms + full_ms * double(s) * double(s)) * noise * kMs;
  };
}

TEST(ResolutionGovernor, StepsDownUnderLoadTowardsTheBudgetAndStopsAtTheFloor) {
  ResolutionGovernor g(software());
  EXPECT_FLOAT_EQ(g.scale(), 0.5f);
  // 60 ms frames at 0.5: nothing until a full window, then a jump to where the pixels
  // would fit (0.5 * sqrt(33.3 / 60) = 0.37), quantised down.
  const std::vector<float> s = drive(g, 200, [](float) { return 60 * kMs; });
  EXPECT_FLOAT_EQ(s[28], 0.5f);
  EXPECT_FLOAT_EQ(s[29], 0.35f);
  // Still 60 ms: down again a window later, to the floor, and it stays there.
  EXPECT_FLOAT_EQ(s[58], 0.35f);
  EXPECT_FLOAT_EQ(s[59], 0.33f);
  EXPECT_FLOAT_EQ(s.back(), 0.33f);
  EXPECT_EQ(g.changes(), 2);
}

TEST(ResolutionGovernor, AnIsolatedSlowFrameIsNotLoad) {
  ResolutionGovernor g(software());
  // Every third frame is a 100 ms hitch; the median is 20 ms.
  int i = 0;
  drive(g, 600, [&](float) { return (i++ % 3 == 0 ? 100 : 20) * kMs; });
  EXPECT_FLOAT_EQ(g.scale(), 0.5f);
  EXPECT_EQ(g.changes(), 0);
}

TEST(ResolutionGovernor, StepsUpOneQuantumAtATimeWhenComfortablyFast) {
  GovernorSettings set;  // a GPU: ceiling 1
  ResolutionGovernor g(set);
  drive(g, 30, [](float) { return 200 * kMs; });
  const float low = g.scale();
  ASSERT_LT(low, 0.5f);
  // 10 ms frames: the first step up waits for a full window, then `hold` fast frames (the
  // one that fills the window the first of them).
  const std::vector<float> s = drive(g, 3000, [](float) { return 10 * kMs; });
  EXPECT_FLOAT_EQ(s[set.window + set.hold - 3], low);
  EXPECT_NEAR(s[set.window + set.hold - 2], std::floor(low / 0.05f + 1e-4f) * 0.05f + 0.05f, 1e-5);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_LE(s[i] - s[i - 1], 0.05f + 1e-5f) << i;
  EXPECT_FLOAT_EQ(s.back(), 1.0f);  // and never past the ceiling
  for (float v : s) EXPECT_LE(v, 1.0f);
}

TEST(ResolutionGovernor, ASteadySignalNearTheBudgetNeverChangesTheScale) {
  // 30-36 ms, around the 33.3 ms budget: inside the band, so nothing moves, ever.
  ResolutionGovernor g(software());
  Rng rng(7);
  for (int i = 0; i < 10000; ++i) g.add_frame((30.0 + 6.0 * rng.uniform()) * kMs);
  EXPECT_EQ(g.changes(), 0);
  EXPECT_FLOAT_EQ(g.scale(), 0.5f);
}

TEST(ResolutionGovernor, SettlesOnTheLargestScaleThatFitsAndStaysThere) {
  // 8 ms fixed + 120 ms at full resolution, noisy: 0.45 costs 32 ms, 0.5 costs 38 ms.
  ResolutionGovernor g{GovernorSettings{}};
  const std::vector<float> s = drive(g, 6000, pixel_model(8.0, 120.0, 11));
  EXPECT_FLOAT_EQ(s.back(), 0.45f);
  EXPECT_LE(g.changes(), 3);
  EXPECT_GT(g.frames_since_change(), 5800);
  // Behind a 60 Hz vsync (frame times in whole 16.7 ms refreshes) it settles just the same.
  ResolutionGovernor v{GovernorSettings{}};
  auto raw = pixel_model(8.0, 120.0, 12);
  drive(v, 6000, [&](float sc) { return std::ceil(raw(sc) / (kMs * 1000.0 / 60.0)) / 60.0; });
  EXPECT_GE(v.scale(), 0.4f);
  EXPECT_LE(v.scale(), 0.45f + 1e-5f);
  EXPECT_GT(v.frames_since_change(), 5000);
}

TEST(ResolutionGovernor, AStepUpThatFailsIsRetriedEverLessOften) {
  // A cliff: at 0.4 frames are fast (20 ms), at 0.45 over budget (40 ms). Each try at 0.45
  // comes back down; the waits between tries grow 4x up to max_hold.
  ResolutionGovernor g(software());
  const std::vector<float> s = drive(g, 8000, [](float sc) { return (sc > 0.42f ? 40 : 20) * kMs; });
  std::vector<int> tries;  // frames at which it stepped up to 0.45 again
  int at_high = 0;
  for (size_t i = 1; i < s.size(); ++i) {
    if (s[i] > 0.42f && s[i - 1] < 0.42f) tries.push_back(int(i));
    if (i > 200) at_high += s[i] > 0.42f;
  }
  ASSERT_GE(tries.size(), 3u);
  EXPECT_LE(tries.size(), 6u);
  for (size_t k = 2; k < tries.size(); ++k) EXPECT_GE(tries[k] - tries[k - 1], tries[k - 1] - tries[k - 2]) << k;
  EXPECT_LT(double(at_high) / double(s.size()), 0.03);
  EXPECT_FLOAT_EQ(s.back(), 0.4f);
}

TEST(ResolutionGovernor, ScalesAreQuantisedAndStayBetweenFloorAndCeiling) {
  GovernorSettings set;
  set.floor = 0.33f;
  set.ceiling = 0.9f;
  ResolutionGovernor g(set);
  // Light, then a load that swells to 40 times as heavy and goes again, then light.
  int i = 0;
  const std::vector<float> s = drive(g, 12000, [&](float sc) {
    const int k = i++ - 4000;
    const double load = k >= 0 && k < 4000 ? 0.5 + 20.0 * std::sin(3.14159265 * k / 4000.0) : 0.5;
    return (5.0 + 20.0 * load * double(sc) * double(sc)) * kMs;
  });
  std::set<float> seen(s.begin(), s.end());
  for (float v : seen) {
    const bool on_grid = std::fabs(v / 0.05f - std::round(v / 0.05f)) < 1e-3f;
    EXPECT_TRUE(on_grid || v == 0.33f || v == 0.9f) << v;
    EXPECT_GE(v, 0.33f);
    EXPECT_LE(v, 0.9f);
  }
  EXPECT_TRUE(seen.count(0.33f));   // the heaviest load took it to the floor
  EXPECT_GE(seen.size(), 6u);       // through the levels between
  EXPECT_LT(g.changes(), 60);       // in steps, not every frame
  EXPECT_FLOAT_EQ(s.back(), 0.9f);  // back at the ceiling once the load is gone

  // A floor above the ceiling leaves nothing to choose.
  set.floor = 0.6f;
  set.ceiling = 0.5f;
  ResolutionGovernor fixed(set);
  drive(fixed, 300, [](float) { return 500 * kMs; });
  EXPECT_FLOAT_EQ(fixed.scale(), 0.5f);
  EXPECT_EQ(fixed.changes(), 0);
}

}  // namespace
}  // namespace evo
