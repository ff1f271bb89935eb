#include "brain/follow.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "brain/train_files.h"
#include "brain_fixtures.h"
#include "genome/expand.h"
#include "sim/controller.h"

namespace evo {
namespace {

TEST(PathFollower, AZeroBrainSwimsExactlyTheStageOneGait) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("straight"));
  const Network zero({course.dof, 3}, std::vector<double>(NetworkShape{course.dof, 3}.weight_count(), 0.0));
  PathFollower follower(course, &zero, {});
  Swimmer stage1(course.plan);
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(follower.step());
    stage1.drive_controllers();
    ASSERT_TRUE(stage1.step());
  }
  EXPECT_NEAR(glm::length(follower.swimmer().centre_of_mass() - stage1.centre_of_mass()), 0.0, 1e-9);
  EXPECT_EQ(follower.cycles(), 1 + int(3.0 / course.plan.period - 1e-9));
}

// A bend-layout brain whose only non-zero weight is the bias of motor 0's bend output: the
// motor's target is the stage-1 drive plus b · r · 2π/D, b = σ(bias), and the joint settles
// bent towards that side.
TEST(PathFollower, ABendOutputAddsAConstantPushToItsMotorsTarget) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("straight"), test::darter_sim());
  const NetworkShape shape{course.dof, 2, BrainLayout::Bend};
  std::vector<double> w(shape.weight_count(), 0.0);
  const size_t w2 = size_t(shape.hidden * shape.inputs());
  const int bend0 = 2 * course.dof + 1;
  w[w2 + size_t(bend0 * (shape.hidden + 1) + shape.hidden)] = 2.0;  // output bend0's bias weight
  const Network bent(shape, w);
  const Network zero(shape, std::vector<double>(shape.weight_count(), 0.0));
  PathFollower a(course, &bent, test::darter_params()), b(course, &zero, test::darter_params());
  const double push =
      bipolar_sigmoid(2.0) * course.plan.parts[1].range[0] * 2.0 * 3.14159265358979323846 / course.plan.period;
  double mean_angle_a = 0.0, mean_angle_b = 0.0;
  for (int i = 0; i < 400; ++i) {
    ASSERT_TRUE(a.step());
    ASSERT_TRUE(b.step());
    {  // open loop: the same stroke but for the push (the outputs never change here)
      EXPECT_NEAR(a.motor_targets()[0] - b.motor_targets()[0], push, 1e-9) << i;
      for (int k = 1; k < course.dof; ++k) EXPECT_EQ(a.motor_targets()[size_t(k)], b.motor_targets()[size_t(k)]);
    }
    if (i >= 200) {
      mean_angle_a += a.swimmer().joint_angles()[0] / 200.0;
      mean_angle_b += b.swimmer().joint_angles()[0] / 200.0;
    }
  }
  EXPECT_GT(mean_angle_a - mean_angle_b, 0.2 * course.plan.parts[1].range[0]);
}

// skipper's rudder (docs/stage1.md, A rudder) has a flat controller: the gait never moves it.
// With the only non-zero weight the bias of its bend output (b = σ(1) = 0.46), the rudder
// layout holds the rudder at b · r while the preview layout's push, integrated on a joint
// nothing else drives, carries it to its stop. The gait's joints get the same drive in both.
TEST(PathFollower, ARudderBrainHoldsAFlatJointAtItsBendWhereAPushCarriesItToTheStop) {
  const Creature skipper = load_creature(test::asset("creatures/skipper.creature.json"));
  FollowParams params;
  params.sim = creature_sim(skipper);
  const FollowCourse course = make_course(expand(skipper.genome), test::preset("straight"), params.sim);
  std::vector<int> flat;
  double range = 0.0;
  for (size_t i = 1, k = 0; i < course.plan.parts.size(); ++i)
    for (int d = 0; d < dof_count(course.plan.parts[i].joint); ++d, ++k)
      if (is_flat(course.plan.parts[i].motor[size_t(d)].curve)) {
        flat.push_back(int(k));
        range = course.plan.parts[i].range[size_t(d)];
      }
  ASSERT_EQ(flat.size(), 1u);
  const size_t rudder = size_t(flat[0]);
  const NetworkShape held{course.dof, 2, BrainLayout::Rudder}, pushed{course.dof, 2, BrainLayout::Preview};
  ASSERT_EQ(held.weight_count(), pushed.weight_count());
  std::vector<double> w(held.weight_count(), 0.0);
  const size_t w2 = size_t(held.hidden * held.inputs());
  const size_t bend = size_t(2 * course.dof + 1) + rudder;
  w[w2 + bend * size_t(held.hidden + 1) + size_t(held.hidden)] = 1.0;  // the rudder bend's bias
  const Network a(held, w), b(pushed, w);
  PathFollower hold(course, &a, params), push(course, &b, params);
  const double angle = bipolar_sigmoid(1.0) * range;
  double mean_hold = 0.0, mean_push = 0.0, worst_hold = 0.0;
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(hold.step());
    ASSERT_TRUE(push.step());
    if (i == 0) {
      for (size_t k = 0; k < size_t(course.dof); ++k) {
        if (k == rudder) continue;
        EXPECT_EQ(hold.motor_targets()[k], push.motor_targets()[k]) << k;
      }
    }
    if (i >= 100) {
      const double h = hold.swimmer().joint_angles()[rudder];
      mean_hold += h / 200.0;
      mean_push += push.swimmer().joint_angles()[rudder] / 200.0;
      worst_hold = std::max(worst_hold, std::abs(h - angle));
    }
  }
  EXPECT_NEAR(mean_hold, angle, 0.05 * range);
  EXPECT_LT(worst_hold, 0.15 * range);
  EXPECT_GT(mean_push, 0.9 * range);
}

// The preview layout feeds, after T - c, the point kPreviewArcBl further along the path than T,
// in the torso's frame and body lengths; on the s-curve it bends away from T's direction. A
// zero brain of that layout still swims exactly the stage-1 gait.
TEST(PathFollower, APreviewBrainSeesThePointTwoBodyLengthsBeyondTheTarget) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("s-curve"), test::darter_sim());
  const NetworkShape shape{course.dof, 2, BrainLayout::Preview};
  const Network zero(shape, std::vector<double>(shape.weight_count(), 0.0));
  PathFollower f(course, &zero, test::darter_params());
  Swimmer stage1(course.plan, test::darter_sim());
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const int cycles = f.cycles();
    const HeadingTarget target = f.target();
    const glm::dvec3 com = f.tracker().com();
    const glm::dmat3 to_local = glm::transpose(f.swimmer().part(course.torso).rotation);
    ASSERT_TRUE(f.step());
    stage1.drive_controllers();
    ASSERT_TRUE(stage1.step());
    if (f.cycles() == cycles) continue;  // the network ran at the start of this step
    const double bl = course.body_length;
    const glm::dvec3 p = to_local * (point_at_arc(course.path, target.point.arc + kPreviewArcBl * bl).point - com) / bl;
    const glm::dvec3 t = to_local * (target.point.point - com) / bl;
    const std::vector<double>& x = f.inputs();
    ASSERT_EQ(x.size(), size_t(shape.inputs()));
    EXPECT_NEAR(x[3], t.x, 1e-9);
    EXPECT_NEAR(x[6], p.x, 1e-9);
    EXPECT_NEAR(x[7], p.y, 1e-9);
    EXPECT_NEAR(x[8], p.z, 1e-9);
    EXPECT_GT(glm::length(p - t), 1.0);  // two body lengths of arc beyond T
    ++checked;
  }
  EXPECT_GE(checked, 10);
  EXPECT_NEAR(glm::length(f.swimmer().centre_of_mass() - stage1.centre_of_mass()), 0.0, 1e-9);
}

TEST(PathFollower, StartsOnThePathHeadingAlongIt) {
  const Path path = test::preset("s-curve");
  const FollowCourse course = make_course(test::darter_plan(), path, test::darter_sim());
  PathFollower f(course, nullptr, test::darter_params());
  EXPECT_NEAR(f.closest().distance, 0.0, 1e-9);
  for (int i = 0; i < 200; ++i) f.step();
  EXPECT_GT(f.closest().arc, 0.5);  // it swam forwards along the first segment
}

TEST(RunFollow, HeadingFailuresOnlyWhileCheckedAndTheEndStopsTheRun) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("straight"), test::darter_sim());
  FollowRunOptions o;
  // The stage-1 gait drifts off a straight line: the darter (1.68 m, 0.53 m/s) is 2 BL off
  // after 36.9 s (measured), so 50 s leaves room both for the failure and for straying further.
  o.seconds = 50.0;
  const FollowResult failed = run_follow(course, nullptr, test::darter_params(), o);
  EXPECT_TRUE(failed.heading_failure());
  EXPECT_LT(failed.seconds, 50.0);
  EXPECT_GT(failed.fitness, FollowFitnessParams{}.heading_penalty - kFailureMeanClamp);
  EXPECT_NEAR(failed.max_distance, 2.0 * course.body_length, 0.05 * course.body_length);
  o.check_time = 0.0;
  const FollowResult unchecked = run_follow(course, nullptr, test::darter_params(), o);
  EXPECT_EQ(unchecked.group, FollowGroup::Normal);
  EXPECT_FALSE(failed.strayed);
  EXPECT_TRUE(unchecked.strayed);  // it left the path unchecked: TrainGenerationStats::stayed
  EXPECT_GT(unchecked.max_distance, 2.0 * course.body_length);
  EXPECT_NEAR(unchecked.seconds, 50.0, 1e-6);
  EXPECT_LT(unchecked.fitness, 0.0);
  // The bundled trained brain reaches the end of the straight path and stops there.
  const Creature trained = load_creature(test::asset("creatures/darter-follow.creature.json"));
  const Network net = network_from_record(trained.brains.at(0), course.dof, "darter-follow", 0);
  // It swims the 40 m in 93 s (measured): 0.43 m/s, four fifths of the gait's 0.53 m/s.
  // 240 s leaves a margin for the run; finishing in under 120 s is the claim.
  o.seconds = 240.0;
  o.check_time = 1e300;
  const FollowResult done = run_follow(course, &net, test::darter_params(), o);
  EXPECT_TRUE(done.reached_end);
  EXPECT_EQ(done.group, FollowGroup::Normal);
  EXPECT_DOUBLE_EQ(done.progress, 1.0);
  EXPECT_LT(done.seconds, 120.0);
  EXPECT_LT(done.mean_distance, 0.5 * course.body_length);
}

// The pace failure: the stage-1 darter swims the straight at its own speed V, so a pace of
// V/2 never catches it, and a pace of 2V catches it once the pace line is kPaceSlackBl ahead:
// 2V t = V t + 1.5 BL, t = 1.5 BL / V (4.6 s for the darter; it fails at 4.55 s); between the two is the rule.
TEST(RunFollow, ARunFallingBehindThePaceFailsAndOneKeepingItDoesNot) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("straight"), test::darter_sim());
  ASSERT_GT(course.straight_speed, 0.0);
  FollowRunOptions o;
  o.seconds = 20.0;
  FollowParams p = test::darter_params();
  p.heading_failure_bl = 100.0;  // only the pace can fail it
  p.min_pace = 0.5;
  const FollowResult keeps = run_follow(course, nullptr, p, o);
  EXPECT_EQ(keeps.group, FollowGroup::Normal);
  EXPECT_NEAR(keeps.seconds, 20.0, 1e-6);
  p.min_pace = 2.0;
  const FollowResult behind = run_follow(course, nullptr, p, o);
  EXPECT_TRUE(behind.heading_failure());
  const double expected = kPaceSlackBl * course.body_length / course.straight_speed;
  EXPECT_NEAR(behind.seconds, expected, 0.1 * expected);  // V is the probe's mean, the stroke is not steady
}

}  // namespace
}  // namespace evo
