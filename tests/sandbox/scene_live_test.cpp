// Live swimming paced by the wall clock and background speed measurement: the non-GL
// machinery behind the sandbox's tank and panels (stage 2's background run: tests/brain).
#include <gtest/gtest.h>
#include <chrono>
#include <thread>

#include "brain/path.h"
#include "brain/torso.h"
#include "genome/expand.h"
#include "scene/live_creature.h"
#include "scene/speed_meter.h"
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

TEST(SpeedMeter, MeasuresInTheBackgroundOnceAnId) {
  SpeedMeter meter({}, 2.0);
  Genome g;
  g.nodes.resize(1);
  g.nodes[0].recursion_limit = 3;
  g.edges.push_back(EdgeGene{});
  meter.request(7, g, Physics::Servo, DragModel::CrossFlow);
  meter.request(7, g, Physics::Servo, DragModel::CrossFlow);  // already queued: ignored
  meter.drain();
  const std::optional<SwimReport> r = meter.get(7);
  ASSERT_TRUE(r.has_value());
  EXPECT_GT(r->body_length_m, 0.0);
  EXPECT_FALSE(meter.get(8).has_value());
  EXPECT_EQ(meter.queued(), 0u);
  // The same measurement as `evoquarium swim`.
  const SwimReport p = measure_swim(expand(g), 2.0);
  EXPECT_EQ(r->speed_m_per_s, p.speed_m_per_s);
  EXPECT_EQ(r->speed_bl_per_s, p.speed_bl_per_s);
}

TEST(SpeedMeter, EachRequestSwimsInItsOwnWaterAndForgetStartsAfresh) {
  SpeedMeter meter({}, 2.0);
  Genome g;
  g.nodes.resize(1);
  g.nodes[0].recursion_limit = 4;
  g.nodes[0].motor[0].curve.points = {1.0, -1.0};  // a full-range beat: a chain that swims
  g.edges.push_back(EdgeGene{});
  meter.request(1, g, Physics::Muscle, DragModel::Water);
  meter.request(2, g, Physics::Servo, DragModel::OpenEnds);
  meter.drain();
  SimConfig open;
  open.physics = Physics::Servo;
  open.drag_model = DragModel::OpenEnds;
  ASSERT_TRUE(meter.get(1) && meter.get(2));
  SimConfig water;
  water.drag_model = DragModel::Water;
  EXPECT_EQ(meter.get(1)->speed_m_per_s, measure_swim(expand(g), 2.0, water).speed_m_per_s);
  EXPECT_EQ(meter.get(2)->speed_m_per_s, measure_swim(expand(g), 2.0, open).speed_m_per_s);
  EXPECT_NE(meter.get(1)->speed_m_per_s, meter.get(2)->speed_m_per_s);
  // A new run reuses ids for other creatures: forget() drops the old results, and id 1 is
  // measured again, now in the servo-era open-ends water.
  meter.forget();
  EXPECT_FALSE(meter.get(1).has_value());
  meter.request(1, g, Physics::Servo, DragModel::OpenEnds);
  meter.drain();
  ASSERT_TRUE(meter.get(1).has_value());
  EXPECT_EQ(meter.get(1)->speed_m_per_s, measure_swim(expand(g), 2.0, open).speed_m_per_s);
}

}  // namespace
}  // namespace evo
