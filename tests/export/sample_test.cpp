#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "assets.h"
#include "brain/torso.h"
#include "export/sample.h"
#include "export_fixtures.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::exporter {
namespace {

double pose_gap(const PartPose& a, const PartPose& b) {
  return glm::length(a.translation - b.translation) + (1.0 - std::abs(glm::dot(a.rotation, b.rotation)));
}

TEST(SwimTiming, WholeStepsAndKeysPerPeriod) {
  for (double period : {0.3, 0.6, 0.8, 0.875, 1.2})
    for (double fps : {10.0, 24.0, 30.0, 60.0, 240.0}) {
      double dt = 0;
      int stride = 0, keys = 0;
      swim_timing(period, fps, 0.01, &dt, &stride, &keys);
      EXPECT_NEAR(dt * stride * keys, period, 1e-12) << period << " " << fps;
      EXPECT_LE(dt, 0.01 + 1e-15);
      EXPECT_GT(dt, 0.008) << "no needless refinement";
      EXPECT_GE(keys, 4);
      // The key rate is the wanted one (at least 4 keys, at most one per step) up to the
      // rounding of whole steps per key.
      const double wanted = std::min(std::max(fps, 4.0 / period), std::ceil(period / 0.01 - 1e-9) / period);
      const double ratio = keys / period / wanted;
      EXPECT_GE(ratio, 0.66) << period << " " << fps;
      EXPECT_LE(ratio, 1.51) << period << " " << fps;
    }
}

class SwimSampleTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plan_ = new BodyPlan(expand(test::finned_genome()));
    sample_ = new SwimSample(sample_swim(*plan_));
  }
  static void TearDownTestSuite() {
    delete sample_;
    delete plan_;
  }
  static BodyPlan* plan_;
  static SwimSample* sample_;
};
BodyPlan* SwimSampleTest::plan_ = nullptr;
SwimSample* SwimSampleTest::sample_ = nullptr;

TEST_F(SwimSampleTest, OnePeriodThatLoops) {
  const Clip& c = sample_->clip;
  EXPECT_EQ(c.name, "swim");
  EXPECT_EQ(c.times.front(), 0.0);
  EXPECT_EQ(sample_->cycles, 1);
  EXPECT_EQ(c.times.back(), plan_->period);
  double dt = 0;
  int stride = 0, keys = 0;
  swim_timing(plan_->period, 30.0, 0.01, &dt, &stride, &keys);
  EXPECT_EQ(int(c.times.size()), keys + 1);
  EXPECT_EQ(sample_->stride, stride);
  EXPECT_EQ(sample_->config.dt, dt);
  ASSERT_EQ(c.poses.size(), c.times.size());
  for (size_t i = 0; i < plan_->parts.size(); ++i) {
    EXPECT_EQ(c.poses.back()[i].translation, c.poses.front()[i].translation);
    EXPECT_EQ(c.poses.back()[i].rotation, c.poses.front()[i].rotation);
  }
  // The settled gait closes on itself: what the last key hides is small.
  EXPECT_LT(sample_->loop_error_m, 0.01);
  EXPECT_LT(sample_->loop_error_rad, 0.05);
  EXPECT_EQ(sample_->torso, probe_creature(*plan_).torso);
}

TEST_F(SwimSampleTest, KeysAreTheSimulationsPosesInTheCreaturesFrame) {
  Swimmer sim(*plan_, sample_->config);
  const Clip& c = sample_->clip;
  int step = 0;
  for (size_t k = 0; k + 1 < c.times.size(); ++k) {
    const int target = sample_->first_step + int(k) * sample_->stride;
    for (; step < target; ++step) {
      sim.drive_controllers();
      ASSERT_TRUE(sim.step());
    }
    EXPECT_NEAR(sim.time() - double(sample_->first_step) * sample_->config.dt, c.times[k], 1e-9);
    const std::vector<PartPose> world = part_poses(sim);
    for (size_t i = 0; i < world.size(); ++i)
      EXPECT_LT(pose_gap(c.to_clip[k] * world[i], c.poses[k][i]), 1e-12) << "key " << k << " part " << i;
    // Relative poses do not depend on the frame: exactly the simulation's.
    for (size_t i = 1; i < world.size(); ++i) {
      const int p = plan_->parts[i].parent;
      EXPECT_LT(pose_gap(world[size_t(p)].inverse() * world[i], c.poses[k][size_t(p)].inverse() * c.poses[k][i]),
                1e-12);
    }
  }
}

TEST_F(SwimSampleTest, NoRootDriftAndSwimsAlongPlusZ) {
  const Clip& c = sample_->clip;
  const size_t keys = c.times.size() - 1;
  // Mean centre of mass over the cycle at the origin.
  glm::dvec3 mean(0.0);
  double mass = 0.0;
  for (size_t k = 0; k < keys; ++k)
    for (size_t i = 0; i < plan_->parts.size(); ++i) {
      const PartPlan& p = plan_->parts[i];
      const double m = capsule_mass(p.radius, p.length);
      mean += m * (c.poses[k][i].translation + c.poses[k][i].rotation * glm::dvec3(0, 0, 0.5 * p.length));
      mass += m;
    }
  EXPECT_LT(glm::length(mean / mass), 1e-9);

  // The simulation's net displacement over the cycle, turned into the clip's frame, is +Z.
  Swimmer sim(*plan_, sample_->config);
  glm::dvec3 com0(0.0);
  for (int s = 0; s <= sample_->first_step + int(keys) * sample_->stride; ++s) {
    if (s == sample_->first_step) com0 = sim.centre_of_mass();
    if (s == sample_->first_step + int(keys) * sample_->stride) break;
    sim.drive_controllers();
    ASSERT_TRUE(sim.step());
  }
  const glm::dvec3 travel = sim.centre_of_mass() - com0;
  ASSERT_GT(glm::length(travel), 0.01) << "the finned body must swim";
  const glm::dvec3 dir = c.to_clip[0].rotation * glm::normalize(travel);
  EXPECT_NEAR(dir.z, 1.0, 1e-9);
  // And the clip frame keeps the creature in place: the same displacement is undone by the end.
  const glm::dvec3 undone = c.to_clip[keys].apply(sim.centre_of_mass()) - c.to_clip[0].apply(com0);
  EXPECT_LT(glm::length(undone), 0.01);
}

TEST_F(SwimSampleTest, Deterministic) {
  const SwimSample again = sample_swim(*plan_);
  ASSERT_EQ(again.clip.poses.size(), sample_->clip.poses.size());
  for (size_t k = 0; k < again.clip.poses.size(); ++k)
    for (size_t i = 0; i < plan_->parts.size(); ++i) {
      EXPECT_EQ(again.clip.poses[k][i].translation, sample_->clip.poses[k][i].translation);
      EXPECT_EQ(again.clip.poses[k][i].rotation, sample_->clip.poses[k][i].rotation);
    }
}

TEST(SwimCycles, ShortestLoopThatClosesAsWellAsTheBest) {
  EXPECT_EQ(choose_swim_cycles({0, 1e-6, 1e-6, 1e-6, 1e-6}), 1);
  EXPECT_EQ(choose_swim_cycles({0, 0.3, 1e-6, 0.3, 1e-6}), 2);
  EXPECT_EQ(choose_swim_cycles({0, 0.01, 0.004, 0.001, 0.0009}), 3);
  EXPECT_EQ(choose_swim_cycles({0, 0.2, 0.3, 0.25, 0.4}), 1);  // nothing closes: the best, shortest
}

// The darter (tests/assets.h) sampled in the physics and water it was bred in, as `export` does.
SwimSampling darter_sampling() {
  const Creature darter = test::darter_creature();
  SwimSampling opt;
  opt.physics = darter.physics;
  opt.drag = darter.drag;
  return opt;
}

TEST(SwimCycles, EvolvedGaitClosesInOnePeriod) {
  const BodyPlan plan = test::darter_plan();
  const SwimSample s = sample_swim(plan, darter_sampling());
  EXPECT_EQ(s.cycles, 1);
  EXPECT_EQ(s.clip.times.back(), plan.period);
  EXPECT_LT(s.loop_error_m, 1e-3);
  EXPECT_LT(s.loop_error_rad, 1e-3);
  for (int m = 1; m <= kMaxSwimCycles; ++m) EXPECT_LT(s.gap_m[size_t(m)], 1e-3);
}

TEST(SwimCycles, LoopOverSeveralPeriods) {
  const BodyPlan plan = expand(test::finned_genome());
  SwimSampling opt;
  opt.cycles = 2;
  const SwimSample s = sample_swim(plan, opt);
  EXPECT_EQ(s.cycles, 2);
  EXPECT_EQ(s.clip.times.back(), 2.0 * plan.period);
  const size_t last = s.clip.times.size() - 1;
  EXPECT_EQ(int(last), 2 * int(std::lround(plan.period / s.config.dt)) / s.stride);
  EXPECT_EQ(s.clip.poses[last][2].translation, s.clip.poses[0][2].translation);
  EXPECT_EQ(s.loop_error_m, s.gap_m[2]);
  // Its keys are still the simulation's states, in the clip's frame.
  Swimmer sim(plan, s.config);
  for (int i = 0; i < s.first_step + int(last - 1) * s.stride; ++i) {
    sim.drive_controllers();
    ASSERT_TRUE(sim.step());
  }
  const std::vector<PartPose> world = part_poses(sim);
  for (size_t i = 0; i < world.size(); ++i)
    EXPECT_LT(pose_gap(s.clip.to_clip[last - 1] * world[i], s.clip.poses[last - 1][i]), 1e-12);
}

// A gait that repeats keeps the first start after settling; the loop error is that start's.
TEST(SwimStart, ARepeatingGaitLoopsFromTheFirstSettledKey) {
  const BodyPlan plan = test::darter_plan();
  const SwimSampling opt = darter_sampling();
  const SwimSample s = sample_swim(plan, opt);
  EXPECT_EQ(s.first_step, opt.settle_periods * s.stride * (int(s.clip.times.size()) - 1));
}

// The bundled open-ends champion never quite repeats (motors saturated against the water):
// from the first settled key its loop missed by 410 mm and 53 degrees. Among the starts of 12
// periods one closes about eight times better; the rest of the miss is spread over the loop.
TEST(SwimStart, AnIrregularGaitLoopsFromItsBestClosingStart) {
  const Creature streak = load_creature(std::string(EVQ_SOURCE_DIR) + "/tests/evolve/data/streak.creature.json");
  const BodyPlan plan = expand(streak.genome);
  SwimSampling first;
  first.physics = streak.physics;
  first.drag = streak.drag;
  first.search_periods = 0;
  const SwimSample from_first = sample_swim(plan, first);
  SwimSampling best = first;
  best.search_periods = 12;
  const SwimSample s = sample_swim(plan, best);
  EXPECT_GT(from_first.loop_error_m, 0.3);
  EXPECT_LT(s.loop_error_m, 0.15 * from_first.loop_error_m);
  EXPECT_LT(s.loop_error_rad, 0.15 * from_first.loop_error_rad);
  EXPECT_LT(s.loop_error_m, 0.02 * body_length(plan));
  EXPECT_GT(s.first_step, from_first.first_step);
  EXPECT_LT(s.first_step, from_first.first_step + 12 * s.stride * (int(s.clip.times.size()) - 1) * s.cycles);
  // Key 0 is the simulation's state at first_step, exactly (the spread starts from nothing).
  Swimmer sim(plan, s.config);
  for (int i = 0; i < s.first_step; ++i) {
    sim.drive_controllers();
    ASSERT_TRUE(sim.step());
  }
  const std::vector<PartPose> world = part_poses(sim);
  for (size_t i = 0; i < world.size(); ++i)
    EXPECT_LT(pose_gap(s.clip.to_clip[0] * world[i], s.clip.poses[0][i]), 1e-12) << "part " << i;
  // No jump where the loop wraps: the last step is no bigger than the loop's other steps.
  auto step_size = [&](size_t k) {  // largest pivot move from key k to key k + 1
    double d = 0.0;
    for (size_t i = 0; i < plan.parts.size(); ++i)
      d = std::max(d, glm::length(s.clip.poses[k + 1][i].translation - s.clip.poses[k][i].translation));
    return d;
  };
  const size_t last = s.clip.times.size() - 1;
  double largest_inside = 0.0;
  for (size_t k = 0; k + 1 < last; ++k) largest_inside = std::max(largest_inside, step_size(k));
  EXPECT_LE(step_size(last - 1), 1.05 * largest_inside);
}

// A two-part chain whose child ends the loop turned 0.4 rad further about its hinge than it
// began: spread, the child turns by s * 0.4 rad more at loop fraction s, about its own pivot,
// and the last key equals the first.
TEST(SpreadLoopGap, TurnsEachJointByItsShareOfTheMissAboutItsPivot) {
  BodyPlan plan;
  plan.parts.resize(2);
  plan.parts[0].length = 1.0;
  plan.parts[1].parent = 0;
  plan.parts[1].length = 0.5;
  Clip clip;
  const glm::dvec3 x(1, 0, 0);
  const int keys = 8;
  for (int k = 0; k <= keys; ++k) {
    const double a = 0.3 * std::sin(2.0 * M_PI * k / keys) + 0.4 * k / keys;  // drifts 0.4 rad
    const PartPose root{glm::angleAxis(0.1 * k, glm::dvec3(0, 1, 0)), glm::dvec3(0.0, 0.0, 0.01 * k)};
    const PartPose child = root * PartPose{glm::angleAxis(a, x), glm::dvec3(0, 0, 1.0)};
    clip.times.push_back(0.1 * k);
    clip.poses.push_back({root, child});
  }
  // The root ends turned 0.8 rad and 8 cm on: that is its miss, spread the same way.
  const Clip before = clip;
  spread_loop_gap(plan, &clip);
  for (int k = 0; k <= keys; ++k) {
    const double s = double(k) / keys;
    const PartPose& root = clip.poses[size_t(k)][0];
    const PartPose& child = clip.poses[size_t(k)][1];
    // The child's pivot stays at the end of the root's axis.
    EXPECT_LT(glm::length(child.translation - root.apply(glm::dvec3(0, 0, 1.0))), 1e-12) << k;
    // Its hinge angle: the sampled one less s times the 0.4 rad drift.
    const PartPose rel = root.inverse() * child;
    const double want = 0.3 * std::sin(2.0 * M_PI * k / keys) + 0.4 * k / keys - 0.4 * s;
    EXPECT_NEAR(glm::angle(rel.rotation) * glm::sign(glm::axis(rel.rotation).x + 1e-300), want, 1e-9) << k;
    // The root: its sampled pose less s times its own drift.
    const PartPose want_root = before.poses[size_t(k)][0] *
                               PartPose{glm::angleAxis(-0.8 * s, glm::dvec3(0, 1, 0)),
                                        glm::angleAxis(-0.8, glm::dvec3(0, 1, 0)) * glm::dvec3(0.0, 0.0, -0.08) * s};
    EXPECT_LT(pose_gap(root, want_root), 1e-9) << k;
  }
  EXPECT_LT(pose_gap(clip.poses[keys][0], clip.poses[0][0]), 1e-12);
  EXPECT_LT(pose_gap(clip.poses[keys][1], clip.poses[0][1]), 1e-12);
}

}  // namespace
}  // namespace evo::exporter
