// Live swimming paced by the wall clock: the creature on stage, straight or following a path.
#include "app/live_creature.h"

#include <gtest/gtest.h>

#include "brain/path.h"
#include "brain/torso.h"
#include "genome/expand.h"
#include "sim/sim_fixtures.h"

namespace evo {
namespace {

TEST(LiveCreature, StepsAsManyFixedStepsAsTheWallClockAsks) {
  LiveCreature live(test_fish(), 1);
  EXPECT_FALSE(live.following());
  EXPECT_EQ(live.advance(0.5, 1.0, 1000), 50);   // dt = 0.01 s
  EXPECT_EQ(live.advance(0.004, 1.0, 1000), 0);  // less than a step: carried over
  EXPECT_EQ(live.advance(0.006, 1.0, 1000), 1);
  EXPECT_EQ(live.advance(0.1, 2.0, 1000), 20);  // double speed
  EXPECT_NEAR(live.sim_time(), 0.71, 1e-9);
  // A stall does not make the next frames catch up: the excess beyond the budget is dropped.
  EXPECT_EQ(live.advance(10.0, 1.0, 40), 40);
  EXPECT_LE(live.advance(0.0, 1.0, 40), 1);
  EXPECT_EQ(live.restarts(), 0);
}

TEST(LiveCreature, StraightSwimmingMatchesASwimmerDrivenTheSameWay) {
  const BodyPlan plan = test_fish();
  LiveCreature live(plan, 2);
  live.advance(1.0, 1.0, 1000);
  Swimmer s(plan);
  for (int i = 0; i < 100; ++i) {
    s.drive_controllers();
    s.step();
  }
  EXPECT_EQ(live.centre_of_mass(), s.centre_of_mass());  // bit for bit
  RenderScene scene;
  live.fill(scene, true);
  EXPECT_EQ(scene.capsules.size(), plan.parts.size());
  EXPECT_FALSE(scene.has_target);
}

TEST(LiveCreature, FollowingShowsThePathAndATargetAheadAndRestartsAtTheEnd) {
  const Path path = make_path({{0, 0, 0}, {1.0, 0, 0}}, "test");
  LiveCreature live(test_fish(), path, std::nullopt, 4);
  ASSERT_TRUE(live.following());
  RenderScene scene;
  live.fill(scene, false);
  ASSERT_EQ(scene.path.points.size(), 2u);
  EXPECT_TRUE(scene.has_target);
  EXPECT_GT(scene.target.x, 0.0f);               // ahead along the path
  EXPECT_NEAR(live.path_distance(), 0.0, 0.05);  // placed on the start
  // A 1 m path is done within 60 s of swimming; then it starts over.
  for (int i = 0; i < 600 && live.restarts() == 0; ++i) live.advance(0.1, 1.0, 1000);
  EXPECT_GE(live.restarts(), 1);
  EXPECT_LT(live.sim_time(), 60.0);
}

}  // namespace
}  // namespace evo
