// Background speed measurement for the Population table: once an id, each in its own water.
#include "app/speed_meter.h"

#include <gtest/gtest.h>
#include <chrono>
#include <thread>

#include "genome/expand.h"
#include "sim/sim_fixtures.h"

namespace evo {
namespace {

// A chain of `links` copies of one capsule: the smallest body the meter can measure.
Genome chain(int links) {
  Genome g;
  g.nodes.resize(1);
  g.nodes[0].recursion_limit = links;
  g.edges.push_back(EdgeGene{});
  return g;
}

TEST(SpeedMeter, MeasuresInTheBackgroundOnceAnId) {
  SpeedMeter meter({}, 2.0);
  const Genome g = chain(3);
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
  Genome g = chain(4);
  g.nodes[0].motor[0].curve.points = {1.0, -1.0};  // a full-range beat: a chain that swims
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

TEST(SpeedMeter, DropWaitingKeepsOnlyUrgentRequestsAndADroppedIdCanBeAskedAgain) {
  SpeedMeter meter({}, 2.0);
  const Genome g = chain(3);
  for (uint64_t id = 1; id <= 40; ++id) meter.request(id, g, Physics::Servo, DragModel::CrossFlow);
  meter.request(100, g, Physics::Servo, DragModel::CrossFlow, true);
  meter.drop_waiting();
  // At most the urgent one waits (the worker may have taken it already).
  EXPECT_LE(meter.queued(), 1u);
  meter.drain();
  EXPECT_TRUE(meter.get(100).has_value());
  EXPECT_FALSE(meter.get(40).has_value());  // the last queued: dropped before its turn
  // A dropped id is not left marked as waiting: asked again, it is measured.
  meter.request(40, g, Physics::Servo, DragModel::CrossFlow);
  meter.drain();
  EXPECT_TRUE(meter.get(40).has_value());
}

}  // namespace
}  // namespace evo
