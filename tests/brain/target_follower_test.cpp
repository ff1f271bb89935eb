#include "brain/target_follower.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "brain/target_jumps.h"
#include "brain/train_files.h"
#include "brain_fixtures.h"

namespace evo {
namespace {

struct Follower {
  Creature creature = load_creature(test::asset("creatures/darter-follow.creature.json"));
  BodyPlan plan = expand(creature.genome);
  FollowParams params = [this] {
    FollowParams p;
    p.sim = creature_sim(creature);
    return p;
  }();
  CreatureProbe probe = probe_creature(plan, params.sim);
  Network net = network_from_record(creature.brains.at(0), plan.dof(), "darter-follow", 0);
};

// Steps until the second cycle has started; returns the T the network should have been fed
// (torso frame, body lengths), from the state the cycle started in.
glm::dvec3 run_to_second_cycle(TargetFollower& f) {
  const PathFollower& pf = f.follower();
  for (;;) {
    const glm::dvec3 sp = f.steer_point(), com = pf.tracker().com();
    const glm::dmat3 to_local = glm::transpose(pf.swimmer().part(pf.course().torso).rotation);
    EXPECT_TRUE(f.step());
    if (pf.cycles() == 2) return to_local * (sp - com) / f.body_length();
  }
}

TEST(TargetFollower, MovingTheTargetChangesWhatTheNetworkSees) {
  const Follower d;
  const double bl = d.probe.body_length;
  TargetFollower ahead(d.plan, d.probe, &d.net, d.params, {0, 0, 0}, {0, 0, 1});
  TargetFollower aside(d.plan, d.probe, &d.net, d.params, {0, 0, 0}, {0, 0, 1});
  ahead.set_target({0, 0, 5 * bl});
  aside.set_target({5 * bl, 0, 0});
  const glm::dvec3 t_ahead = run_to_second_cycle(ahead), t_aside = run_to_second_cycle(aside);
  const std::vector<double>& a = ahead.follower().inputs();
  const std::vector<double>& b = aside.follower().inputs();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[size_t(i)], b[size_t(i)]);             // the same swim so far: the same velocity
    EXPECT_NEAR(a[size_t(3 + i)], t_ahead[i], 1e-12);  // T: the steer point, in the torso frame
    EXPECT_NEAR(b[size_t(3 + i)], t_aside[i], 1e-12);
  }
  EXPECT_GT(glm::length(t_ahead - t_aside), 1.0);
  // Far targets are fed one look-ahead away: 1 BL at the darter's 0.3 BL/s.
  EXPECT_NEAR(glm::length(t_ahead), 1.0, 1e-9);
  EXPECT_NEAR(glm::length(t_aside), 1.0, 1e-9);
  // Raw: the target itself, about 5 BL away.
  TargetFollower raw(d.plan, d.probe, &d.net, d.params, {0, 0, 0}, {0, 0, 1}, TargetSteering{true});
  raw.set_target({5 * bl, 0, 0});
  const glm::dvec3 t_raw = run_to_second_cycle(raw);
  EXPECT_NEAR(raw.follower().inputs()[3], t_raw.x, 1e-12);
  EXPECT_NEAR(glm::length(t_raw), 5.0, 0.5);
}

TEST(TargetFollower, FeedingAPathFollowerItsOwnTargetChangesNothing) {
  // The hook feeds T exactly as the path does: steering to the path's own heading target every
  // step is the path run, bit for bit.
  const Follower d;
  const FollowCourse course = make_course(d.plan, d.probe, test::preset("s-curve"));
  PathFollower plain(course, &d.net, d.params), hooked(course, &d.net, d.params);
  for (int i = 0; i < 2000; ++i) {
    hooked.steer_to(hooked.target().point.point);
    ASSERT_TRUE(plain.step());
    ASSERT_TRUE(hooked.step());
  }
  EXPECT_EQ(plain.swimmer().centre_of_mass(), hooked.swimmer().centre_of_mass());
  EXPECT_EQ(plain.inputs(), hooked.inputs());
}

TEST(TargetJumps, AreDeterministicAndMeasureEachJump) {
  const Follower d;
  TargetJumpOptions o;
  o.jumps = 3;
  o.interval = 5.0;
  const TargetJumpResult a = run_target_jumps(d.plan, d.probe, &d.net, d.params, o);
  const TargetJumpResult b = run_target_jumps(d.plan, d.probe, &d.net, d.params, o);
  ASSERT_EQ(a.closest_bl.size(), 3u);
  EXPECT_EQ(a.closest_bl, b.closest_bl);
  for (double c : a.closest_bl) {
    EXPECT_LE(c, o.distance_bl + 1e-9);
    EXPECT_GT(c, 0.0);
  }
  EXPECT_FALSE(a.blew_up);
  // A target a body length away is reached at once.
  o.jumps = 1;
  o.distance_bl = 0.9;
  const TargetJumpResult near = run_target_jumps(d.plan, d.probe, &d.net, d.params, o);
  EXPECT_EQ(near.reached, 1);
  EXPECT_EQ(near.reach_seconds[0], d.params.sim.dt);
}

// The test on the bundled followers' brains for points: a target jumping to a new point
// 5 BL away every 10 s, reached within 1 BL at least 9 times in 10, anywhere around it and on
// its level (`evoquarium targets --creature assets/creatures/NAME.creature.json [--horizontal]`:
// skipper-follow and swift-follow 10 of 10 both ways; their path brains 6 and 7).
TEST(TargetJumps, TheBundledFollowersTargetBrainsReachNineJumpingTargetsInTen) {
  for (const char* name : {"skipper-follow", "swift-follow"}) {
    const Creature c = load_creature(test::asset(std::string("creatures/") + name + ".creature.json"));
    const BodyPlan plan = expand(c.genome);
    const int b = find_brain(c, kTargetBrainName);
    ASSERT_GE(b, 0) << name;
    const Network net = network_from_record(c.brains[size_t(b)], plan.dof(), name, b);
    FollowParams params;
    params.sim = creature_sim(c);
    const CreatureProbe probe = probe_creature(plan, params.sim);
    for (bool horizontal : {false, true}) {
      TargetJumpOptions o;
      o.horizontal = horizontal;
      const TargetJumpResult r = run_target_jumps(plan, probe, &net, params, o);
      EXPECT_FALSE(r.blew_up) << name;
      EXPECT_GE(r.reached, 9) << name << (horizontal ? " horizontal" : " anywhere");
    }
  }
}

}  // namespace
}  // namespace evo
