#include "brain/follow_fitness.h"

#include <gtest/gtest.h>
#include <cmath>

#include "brain/tracker.h"

namespace evo {
namespace {

// k4: forward speed discounted by the distance in body lengths, up to 1 BL; backwards speed
// is not discounted (it already costs k2 v_t).
TEST(FollowFitness, SpeedDiscountedByDistanceInBodyLengths) {
  FollowFitnessParams k;
  k.k4 = 2.0;
  const double bl = 2.0;
  const double paper = instantaneous_fitness(FollowFitnessParams{}, 0.5, 1.5, 0.25);
  EXPECT_DOUBLE_EQ(instantaneous_fitness(k, 0.5, 1.5, 0.25, {bl, 1.0}), paper + 2.0 * 1.5 * 0.25);
  // From 1 BL off the speed is worth nothing: k2 v_t - k4 v_t = 0 with k4 = k2.
  EXPECT_NEAR(instantaneous_fitness(k, 2.0, 1.5, 0.0, {bl, 1.0}), 0.1 * 2.0, 1e-12);
  EXPECT_NEAR(instantaneous_fitness(k, 6.0, 1.5, 0.0, {bl, 1.0}), 0.1 * 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(instantaneous_fitness(k, 1.0, -1.0, 0.0, {bl, 1.0}), 0.1 * 1.0 + 2.0);
  FollowFitnessMeter m(k, {bl, 1.0});
  for (int i = 0; i < 100; ++i) m.add(1.0, 1.0, 0.0, 0.01);  // 1 s half a BL off at 1 m/s
  EXPECT_NEAR(m.integral(), 0.1 - 2.0 + 2.0 * 0.5, 1e-12);
  // k4 = 0 is the paper's S, whatever the body length.
  EXPECT_EQ(instantaneous_fitness(FollowFitnessParams{}, 0.7, 0.3, 0.2, {5.0, 3.0}),
            instantaneous_fitness(FollowFitnessParams{}, 0.7, 0.3, 0.2));
}

// Relative: d in BL, v_t as a share of the straight speed V, a_T in V²/BL. A body twice as
// long and three times as fast, doing the same thing in its own units, scores the same.
TEST(FollowFitness, RelativeTermsAreInTheBodysOwnUnits) {
  FollowFitnessParams k;
  k.relative = true;
  k.k4 = 1.5;
  const FitnessScale small{0.5, 0.4}, big{1.0, 1.2};
  // small: 0.25 m off = 0.5 BL, 0.2 m/s = half its speed, a_T 0.16 m/s² = 0.5 V²/BL.
  const double s = instantaneous_fitness(k, 0.25, 0.2, 0.16, small);
  EXPECT_NEAR(s, 0.1 * 0.5 - 2.0 * 0.5 - 1.0 * 0.5 + 1.5 * 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(instantaneous_fitness(k, 0.5, 0.6, 0.72, big), s, 1e-12);
  // In metres the two differ: the big body's speed term is three times the small one's.
  k.relative = false;
  EXPECT_GT(std::fabs(instantaneous_fitness(k, 0.5, 0.6, 0.72, big) - instantaneous_fitness(k, 0.25, 0.2, 0.16, small)),
            0.5);
}

// The floor: a body that barely moves is measured against kMinReferenceSpeedBl BL/s.
TEST(FollowFitness, TheReferenceSpeedIsFlooredForABodyThatBarelyMoves) {
  EXPECT_DOUBLE_EQ(fitness_scale(2.0, 0.0).speed, kMinReferenceSpeedBl * 2.0);
  EXPECT_DOUBLE_EQ(fitness_scale(2.0, 3.0).speed, 3.0);
  EXPECT_DOUBLE_EQ(fitness_scale(2.0, 3.0).body_length, 2.0);
}

TEST(FollowFitness, TermsAndGroups) {
  const FollowFitnessParams k;
  EXPECT_DOUBLE_EQ(instantaneous_fitness(k, 2.0, 1.5, 0.5), 0.1 * 2.0 - 2.0 * 1.5 - 1.0 * 0.5);
  FollowFitnessMeter m(k);
  for (int i = 0; i < 100; ++i) m.add(1.0, 1.0, 0.0, 0.01);  // 1 s at 1 m from the path, 1 m/s along it
  EXPECT_NEAR(m.integral(), -1.9, 1e-12);
  EXPECT_NEAR(m.mean(), -1.9, 1e-12);
  EXPECT_NEAR(m.score(FollowGroup::Normal, 1.0), -1.9, 1e-12);
  EXPECT_NEAR(m.score(FollowGroup::Normal, 4.0), -7.6, 1e-12);  // reached the end early: scaled to T
  // Failed after 1 s of a 4 s run: P + mean S + K (1 - 1/4); failing later scores better.
  EXPECT_NEAR(m.score(FollowGroup::HeadingFailure, 4.0), 1e4 - 1.9 + 100.0 * 0.75, 1e-9);
  EXPECT_NEAR(m.score(FollowGroup::HeadingFailure, 1.0), 1e4 - 1.9, 1e-9);
  FollowFitnessMeter later(k);
  for (int i = 0; i < 200; ++i) later.add(1.0, 1.0, 0.0, 0.01);  // the same swim, failing at 2 s
  EXPECT_LT(later.score(FollowGroup::HeadingFailure, 4.0), m.score(FollowGroup::HeadingFailure, 4.0));
  EXPECT_NEAR(m.score(FollowGroup::BlowUp, 4.0), 1e5 - 1.9, 1e-9);
  // An exploding last step cannot lift a blow-up out of its group.
  FollowFitnessMeter b(k);
  b.add(0.0, 0.0, 1e9, 0.01);
  EXPECT_DOUBLE_EQ(b.score(FollowGroup::BlowUp, 1.0), 1e5 - kFailureMeanClamp);
  EXPECT_GT(b.score(FollowGroup::BlowUp, 1.0), m.score(FollowGroup::HeadingFailure, 1.0));
}

TEST(FollowFitness, CheckTimeGrowsWithNormalSurvivors) {
  EXPECT_DOUBLE_EQ(next_check_time(15.0, 0.25, 0, 200), 3.75);
  EXPECT_DOUBLE_EQ(next_check_time(15.0, 0.25, 100, 200), 15.0 * (0.75 * 0.5 + 0.25));
  EXPECT_DOUBLE_EQ(next_check_time(15.0, 0.25, 200, 200), 15.0);
}

TEST(PathTracker, ScriptedTrajectoryGivesTheTerms) {
  // Swimming at 2 m/s parallel to a straight path, 0.5 m beside it, for 3 s.
  const Path p = make_path({{0, 0, 0}, {0, 0, 50}});
  PathTracker tr(p, {1.0, 1.0, 1.0}, {0.5, 0, 0}, {0, 0, 2});
  FollowFitnessMeter m;
  const double dt = 0.01;
  for (int i = 1; i <= 300; ++i) {
    tr.update({0.5, 0, 2.0 * i * dt}, {0, 0, 2}, dt);
    EXPECT_NEAR(tr.closest().distance, 0.5, 1e-12);
    EXPECT_NEAR(tr.along_speed(), 2.0, 1e-12);
    EXPECT_NEAR(tr.target_acceleration(), 0.0, 1e-12);
    EXPECT_NEAR(tr.target().point.arc, 2.0 * i * dt + 2.0, 1e-9);  // v · 1 s ahead
    m.add(tr.closest().distance, tr.along_speed(), tr.target_acceleration(), dt);
  }
  EXPECT_NEAR(m.integral(), (0.1 * 0.5 - 2.0 * 2.0) * 3.0, 1e-9);
  EXPECT_NEAR(tr.progress(), 6.0 / 50.0, 1e-9);
  // Accelerating straight at the target: a_T is the acceleration.
  PathTracker a(p, {1.0, 1.0, 1.0}, {0, 0, 0}, {0, 0, 0});
  a.update({0, 0, 0.0001}, {0, 0, 0.03}, dt);
  EXPECT_NEAR(a.target_acceleration(), 3.0, 1e-12);
  // Moving away from the path: the velocity along it is what counts.
  PathTracker s(p, {1.0, 1.0, 1.0}, {0, 0, 1}, {0, 0, 0});
  s.update({0.01, 0, 1}, {1, 0, -1}, dt);
  EXPECT_NEAR(s.along_speed(), -1.0, 1e-12);
}

TEST(PathTracker, StaysOnItsPassAndSeesTheEnd) {
  // A square that ends right where the creature starts: the whole path's closest point is
  // the end, but a creature starts at the beginning.
  const Path sq = make_path({{0, 0, 0}, {0, 0, 10}, {10, 0, 10}, {10, 0, 0}, {0.3, 0, 0}});
  ASSERT_GT(closest_point(sq, {0.3, 0, 0}).arc, 39.0);
  PathTracker tr(sq, {1.0, 1.0, 1.0}, {0.3, 0, 0}, {0, 0, 0});
  EXPECT_EQ(tr.closest().arc, 0.0);
  EXPECT_FALSE(tr.reached_end());
  for (int i = 1; i <= 5; ++i) tr.update({0.3, 0, i * 0.5}, {0, 0, 1}, 0.5);
  EXPECT_NEAR(tr.closest().arc, 2.5, 1e-12);
  const Path line = make_path({{0, 0, 0}, {0, 0, 3}});
  PathTracker e(line, {1.0, 1.0, 1.0}, {0, 0, 0}, {0, 0, 1});
  e.update({0, 0, 2.9}, {0, 0, 1}, 1.0);
  EXPECT_FALSE(e.reached_end());
  e.update({0.1, 0, 3.1}, {0, 0, 1}, 1.0);
  EXPECT_TRUE(e.reached_end());
  EXPECT_DOUBLE_EQ(e.progress(), 1.0);
}

}  // namespace
}  // namespace evo
