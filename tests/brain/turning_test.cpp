#include "brain/turning.h"

#include <gtest/gtest.h>
#include <cmath>

#include "brain_fixtures.h"
#include "core/thread_pool.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

// The darter's two motors are a reflected pair (mirrored across the horizontal plane), and a
// bend is added without the mirror sign (brain/network.h), so a bend b on one motor is the
// mirror image of -b on the other: the same speed and turn, the climb reversed.
TEST(Turning, MirroredBendsTurnAlikeAndClimbOppositeOnAMirroredPair) {
  const BodyPlan plan = test::darter_plan();
  ASSERT_EQ(plan.dof(), 2);
  std::vector<double> a(7, 0.0), b(7, 0.0);
  a[5] = 0.5;   // bend of motor 0
  b[6] = -0.5;  // bend of motor 1
  const TurnSample ta = measure_turn(plan, test::darter_sim(), a), tb = measure_turn(plan, test::darter_sim(), b);
  EXPECT_GT(ta.speed_bl_per_s, 0.05);
  EXPECT_NEAR(ta.speed_bl_per_s, tb.speed_bl_per_s, 1e-3 * ta.speed_bl_per_s);
  EXPECT_NEAR(ta.yaw_deg_per_s, tb.yaw_deg_per_s, 1e-3 * std::fabs(ta.yaw_deg_per_s) + 1e-6);
  EXPECT_GT(std::fabs(ta.climb_deg), 5.0);  // this bend climbs or dives
  EXPECT_NEAR(ta.climb_deg, -tb.climb_deg, 1e-3 * std::fabs(ta.climb_deg));
  EXPECT_NEAR(ta.radius_bl, ta.speed_bl_per_s / (std::fabs(ta.yaw_deg_per_s) * 3.14159265358979323846 / 180.0),
              1e-9 * ta.radius_bl);
}

// A report: its straight sample is the stage-1 gait, the kept turns count and turn their way,
// and the same seed gives the same report with or without a pool.
TEST(Turning, TheReportKeepsTheTightestCountedTurnEachWayAndIsTheSameOnAPool) {
  const BodyPlan plan = test::darter_plan();
  const TurningReport serial = measure_turning(plan, test::darter_sim(), 6, 3);
  ThreadPool pool(2);
  const TurningReport pooled = measure_turning(plan, test::darter_sim(), 6, 3, &pool);
  EXPECT_EQ(serial.samples, 6);
  EXPECT_EQ(serial.straight.outputs, std::vector<double>(7, 0.0));
  EXPECT_GT(serial.straight.speed_bl_per_s, 0.2);  // the darter swims 0.32 BL/s
  EXPECT_EQ(serial.left.outputs, pooled.left.outputs);
  EXPECT_EQ(serial.right.outputs, pooled.right.outputs);
  EXPECT_EQ(serial.left.radius_bl, pooled.left.radius_bl);
  for (const TurnSample* t : {&serial.left, &serial.right}) {
    if (std::isinf(t->radius_bl)) continue;  // none counted that way
    EXPECT_TRUE(t->counts());
  }
  if (!std::isinf(serial.left.radius_bl)) {
    EXPECT_GT(serial.left.yaw_deg_per_s, 0.0);
  }
  if (!std::isinf(serial.right.radius_bl)) {
    EXPECT_LT(serial.right.yaw_deg_per_s, 0.0);
  }
  EXPECT_FALSE(std::isinf(serial.left.radius_bl) && std::isinf(serial.right.radius_bl));
}

// The sandbox's first creature turns quickly both ways at speed: skipper's rudder (docs/stage1.md,
// A rudder) turns it at 42 deg/s each way at 1.2 BL/s (`evoquarium turns --samples 120`), as
// quickly as swift, the fast follower's body (55-61). sculler, bred with the steering term but
// no rudder, turns as tightly as 2.5 BL but no quicker than 20 deg/s; clapper, bred without the
// term, hardly turns one way (31 and 5.9 BL).
TEST(Turning, TheFeaturedSwimmerTurnsQuicklyBothWaysWhereTheClappersWithoutARudderDoNot) {
  auto report = [](const char* name) {
    const Creature c = load_creature(std::string(EVQ_SOURCE_DIR) + "/assets/creatures/" + name + ".creature.json");
    ThreadPool pool(2);
    return measure_turning(expand(c.genome), creature_sim(c), 120, 1, &pool);
  };
  const TurningReport skipper = report("skipper"), sculler = report("sculler"), clapper = report("clapper"),
                      swift = report("swift");
  EXPECT_GT(skipper.quickest_left.yaw_deg_per_s, 40.0);
  EXPECT_LT(skipper.quickest_right.yaw_deg_per_s, -40.0);
  EXPECT_GE(std::min(skipper.quickest_left.speed_bl_per_s, skipper.quickest_right.speed_bl_per_s), 1.0);
  EXPECT_LT(sculler.left.radius_bl, 2.5);
  EXPECT_LT(sculler.right.radius_bl, 2.5);
  EXPECT_LT(std::max(std::fabs(sculler.quickest_left.yaw_deg_per_s), std::fabs(sculler.quickest_right.yaw_deg_per_s)),
            20.0);
  EXPECT_GT(std::max(clapper.left.radius_bl, clapper.right.radius_bl), 5.0);
  EXPECT_GT(std::min(swift.quickest_left.yaw_deg_per_s, -swift.quickest_right.yaw_deg_per_s), 40.0);
  // The quickest is never slower, and never tighter, than the tightest of the same side.
  for (const TurningReport* r : {&skipper, &sculler, &swift, &clapper}) {
    EXPECT_GE(std::fabs(r->quickest_left.yaw_deg_per_s), std::fabs(r->left.yaw_deg_per_s));
    EXPECT_GE(std::fabs(r->quickest_right.yaw_deg_per_s), std::fabs(r->right.yaw_deg_per_s));
    EXPECT_GE(r->quickest_left.radius_bl, r->left.radius_bl);
    EXPECT_GE(r->quickest_right.radius_bl, r->right.radius_bl);
  }
}

}  // namespace
}  // namespace evo
