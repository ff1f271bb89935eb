#include "brain/path_run.h"

#include <gtest/gtest.h>

#include "brain/train_files.h"
#include "brain_fixtures.h"

namespace evo {
namespace {

TEST(SpeedAlongPath, IsTheArcReachedPerSecondPerBodyLength) {
  FollowResult r;
  r.progress = 0.5;
  r.seconds = 10.0;
  EXPECT_DOUBLE_EQ(speed_along_path_bl(r, 40.0, 2.0), 1.0);  // 20 m in 10 s is 2 m/s: 1 BL/s
  r.seconds = 0.0;
  EXPECT_EQ(speed_along_path_bl(r, 40.0, 2.0), 0.0);  // no time simulated: no speed
}

TEST(FollowSecondsLimit, IsThreeTimesTheGaitTimeWithin20And600Seconds) {
  EXPECT_DOUBLE_EQ(follow_seconds_limit(40.0, 0.5), 240.0);
  EXPECT_DOUBLE_EQ(follow_seconds_limit(1.0, 0.5), 20.0);
  EXPECT_DOUBLE_EQ(follow_seconds_limit(400.0, 0.5), 600.0);
  EXPECT_DOUBLE_EQ(follow_seconds_limit(10.0, 0.0), 600.0);  // a creature that does not move: the cap
}

TEST(RunPath, IsRunFollowOnTheCourseWithTheSpeedAlongIt) {
  const Creature c = load_creature(test::asset("creatures/darter-follow.creature.json"));
  const BodyPlan plan = expand(c.genome);
  const Path path = test::preset("straight");
  FollowParams params;
  params.sim = creature_sim(c);
  const CreatureProbe probe = probe_creature(plan, params.sim);
  const Network net = network_from_record(c.brains.at(0), plan.dof(), "darter-follow", 0);
  const PathRun run = run_path(plan, probe, path, &net, params, 30.0);
  FollowRunOptions o;
  o.seconds = 30.0;
  const FollowResult direct = run_follow(make_course(plan, probe, path), &net, params, o);
  EXPECT_EQ(run.result.mean_distance, direct.mean_distance);  // the same run, bit for bit
  EXPECT_EQ(run.result.progress, direct.progress);
  EXPECT_EQ(run.seconds_limit, 30.0);
  EXPECT_EQ(run.body_length, body_length(plan));
  EXPECT_DOUBLE_EQ(run.path_length, path.length());
  EXPECT_DOUBLE_EQ(run.speed_bl_per_s, direct.progress * path.length() / direct.seconds / body_length(plan));
  // It swims the straight 40 m at four fifths of its 0.32 BL/s gait (tests/brain/follow_test).
  EXPECT_GT(run.speed_bl_per_s, 0.15);
  EXPECT_LT(run.speed_bl_per_s, 0.4);
  // Without a budget: follow_seconds_limit of the probed gait speed.
  EXPECT_DOUBLE_EQ(run_path(plan, probe, make_path({{0, 0, 0}, {0, 0, 1}}), nullptr, params).seconds_limit,
                   follow_seconds_limit(1.0, probe.speed));
}

}  // namespace
}  // namespace evo
