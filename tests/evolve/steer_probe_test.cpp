#include "evolve/steer_probe.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "evolve/swim_fitness.h"
#include "sim/sim_fixtures.h"
#include "sim/swimmer.h"

namespace evo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Samples 0.5 s apart on a circle of radius r (m) swum at v m/s, starting along +z and bending
// towards +x (left, facing +z with +y up), climbing at `climb` m/s.
std::vector<glm::dvec3> circle(double r, double v, int n, double climb = 0.0, double side = 1.0) {
  std::vector<glm::dvec3> p;
  for (int i = 0; i < n; ++i) {
    const double t = 0.5 * i, a = v * t / r;
    p.push_back({side * r * (1.0 - std::cos(a)), climb * t, r * std::sin(a)});
  }
  return p;
}

TEST(TurnTrack, ACircleIsReadAsItsRadiusAndSense) {
  // Radius 3 m for a 1.5 m body: 2 BL; 1.2 m/s = 0.8 BL/s. The chords shorten the path by
  // sin(x)/x of a 0.2-rad step (0.2 %).
  const TurnTrack left = turn_track(circle(3.0, 1.2, 12), 0.5, 1.5);
  EXPECT_NEAR(left.speed_bl_per_s, 0.8, 0.8 * 0.003);
  EXPECT_NEAR(left.yaw_deg_per_s, 1.2 / 3.0 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(left.radius_bl, 2.0, 2.0 * 0.003);
  EXPECT_NEAR(left.climb_deg, 0.0, 1e-12);
  EXPECT_TRUE(left.counts());
  const TurnTrack right = turn_track(circle(3.0, 1.2, 12, 0.0, -1.0), 0.5, 1.5);
  EXPECT_NEAR(right.yaw_deg_per_s, -left.yaw_deg_per_s, 1e-9);
  EXPECT_NEAR(right.radius_bl, left.radius_bl, 1e-12);
  // A straight line does not turn: radius infinity.
  std::vector<glm::dvec3> line;
  for (int i = 0; i < 8; ++i) line.push_back({0.0, 0.0, 0.5 * i});
  EXPECT_EQ(turn_track(line, 0.5, 1.0).radius_bl, std::numeric_limits<double>::infinity());
  // Too slow, or climbing steeply (a helix climbing at 1.2 m/s over a quarter turn), does not count.
  EXPECT_FALSE(turn_track(circle(3.0, 0.2, 12), 0.5, 1.5).counts());  // 0.13 BL/s
  const TurnTrack helix = turn_track(circle(3.0, 1.2, 12, 1.2), 0.5, 1.5);
  EXPECT_GT(helix.climb_deg, kMaxTurnClimbDeg);
  EXPECT_FALSE(helix.counts());
  EXPECT_EQ(turn_track(circle(3.0, 1.2, 2), 0.5, 1.5).speed_bl_per_s, 0.0);  // two samples: no heading change
}

TEST(SteerProbe, ATurnScoresItsTightnessTimesItsSpeedAndTheFactorTheRootOfTheWorseSide) {
  SteerTrial aim;
  aim.radius_bl = 2.0;
  aim.speed_bl = 1.0;
  TurnTrack t;
  t.radius_bl = 2.0;
  t.speed_bl_per_s = 1.5;
  EXPECT_EQ(turn_score(t, aim), 1.0);  // at the aim, faster: no bonus
  t.radius_bl = 0.5;
  EXPECT_EQ(turn_score(t, aim), 1.0);  // tighter: no bonus
  t.radius_bl = 8.0;
  EXPECT_DOUBLE_EQ(turn_score(t, aim), 0.25);
  t.speed_bl_per_s = 0.4;
  EXPECT_DOUBLE_EQ(turn_score(t, aim), 0.1);
  SteerScore s;
  s.left = 1.0;
  s.right = 0.25;
  EXPECT_DOUBLE_EQ(steer_factor(s, aim), 0.5);  // the worse side
  s.right = 0.0;                                // no counted turn that way: the floor
  EXPECT_DOUBLE_EQ(steer_factor(s, aim), std::sqrt(2.0 / kSteerCapBl));
  s.right = 0.25;
  aim.power = 1.0;  // a turn half as good halves the fitness
  EXPECT_DOUBLE_EQ(steer_factor(s, aim), 0.25);
  aim.power = 2.0;
  EXPECT_DOUBLE_EQ(steer_factor(s, aim), 0.0625);
  s.right = 0.0;
  EXPECT_DOUBLE_EQ(steer_factor(s, aim), 0.02 * 0.02);  // the floor, to the power too
  aim.radius_bl = 0.0;
  EXPECT_EQ(steer_factor(s, aim), 1.0);  // off
  s.left_bl = 3.0;
  s.right_bl = 7.0;
  EXPECT_EQ(s.worse_bl(), 7.0);
}

TEST(SteerProbe, CommandsComeInPairsWithOppositeBends) {
  for (int i = 0; i < 6; i += 2) {
    const SteerCommand a = paired_steer_command(5, kSteerCommandSeed, i);
    const SteerCommand b = paired_steer_command(5, kSteerCommandSeed, i + 1);
    const SteerCommand drawn = steer_command(5, kSteerCommandSeed, i / 2);
    EXPECT_EQ(a.amplitude, drawn.amplitude);
    EXPECT_EQ(a.bend, drawn.bend);
    EXPECT_EQ(b.amplitude, a.amplitude);
    int bent = 0;
    for (size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(b.bend[k], -a.bend[k]);
      EXPECT_LE(std::fabs(a.bend[k]), 0.9);
      bent += a.bend[k] != 0.0;
    }
    EXPECT_GT(bent + (i / 2 % 2 ? 1 : 0), 0) << "a command that bends nothing and scales nothing";
  }
  // Odd draws scale the amplitudes into 0.3-1.3, even draws keep them.
  for (double a : steer_command(5, kSteerCommandSeed, 1).amplitude) EXPECT_TRUE(a >= -0.7 && a <= 0.3);
  for (double a : steer_command(5, kSteerCommandSeed, 0).amplitude) EXPECT_EQ(a, 0.0);
}

// A held command of scale 1 and bend 0 is the paper's drive, bit for bit; a bend adds
// range · 2π/D · b to every target.
TEST(SteerProbe, TheNeutralCommandIsThePapersDrive) {
  const BodyPlan fish = test_fish();
  Swimmer paper(fish), held(fish);
  const std::vector<double> one(size_t(fish.dof()), 1.0), zero(size_t(fish.dof()), 0.0);
  for (int i = 0; i < 300; ++i) {
    paper.drive_controllers();
    held.drive_controllers(one.data(), zero.data());
    ASSERT_TRUE(paper.step());
    ASSERT_TRUE(held.step());
  }
  const glm::dvec3 a = paper.centre_of_mass(), b = held.centre_of_mass();
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

// With the term on, a swim that runs to the end scores its stage-1 fitness times the factor of
// its probe, measured from its own straight swim's direction; a cut-off run is
// not probed.
TEST(SteerProbe, TheTermMultipliesACompletedSwimsFitness) {
  const BodyPlan fish = test_fish();
  SwimTrial trial;
  trial.steps = 400;
  const SwimScore free = swim_trial(fish, trial);
  Swimmer sw(fish, trial.sim);
  const glm::dvec3 start = sw.centre_of_mass();
  for (int i = 0; i < trial.steps; ++i) {
    sw.drive_controllers();
    ASSERT_TRUE(sw.step());
  }
  trial.steer.radius_bl = 2.0;
  trial.steer.samples = 4;
  const SteerScore probe = steer_probe(fish, trial.sim, sw.centre_of_mass() - start, trial.steer);
  const double factor = steer_factor(probe, trial.steer);
  EXPECT_LT(factor, 1.0);
  EXPECT_EQ(swim_trial(fish, trial).fitness, free.fitness * factor);
  trial.cutoff_threshold = 2.0 * free.check_fitness;
  const SwimScore cut = swim_trial(fish, trial);
  EXPECT_TRUE(cut.cut_off);
  EXPECT_EQ(cut.fitness, free.check_fitness);
}

}  // namespace
}  // namespace evo
