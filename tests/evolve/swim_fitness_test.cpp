#include "evolve/swim_fitness.h"

#include <cmath>

#include <gtest/gtest.h>

#include "evolve/evolution.h"
#include "genome/expand.h"
#include "sim/sim_fixtures.h"

namespace evo {
namespace {

TEST(SwimFitness, HandComputedClosedTrajectory) {
  // Steps of length 5, 12 and 13 that return to the start: path 30, net displacement 0.
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {3, 4, 0}, {3, 4, 12}, {0, 0, 0}};
  EXPECT_DOUBLE_EQ(swim_fitness(p), 0.5 * 30.0 + 1.0 * 0.0);
}

TEST(SwimFitness, HandComputedOpenTrajectory) {
  // Path 1 + 1 + 2 = 4; end (1, 1, 2) - start (0, 0, 0) has length sqrt(6).
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 2}};
  EXPECT_DOUBLE_EQ(swim_fitness(p), 0.5 * 4.0 + std::sqrt(6.0));
  EXPECT_DOUBLE_EQ(swim_fitness(p, {2.0, 3.0}), 2.0 * 4.0 + 3.0 * std::sqrt(6.0));
  // A straight swim of the same path length scores more: the k_b term rewards straightness.
  const std::vector<glm::dvec3> straight = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {4, 0, 0}};
  EXPECT_DOUBLE_EQ(swim_fitness(straight), 0.5 * 4.0 + 4.0);
  EXPECT_DOUBLE_EQ(swim_fitness({{1, 2, 3}}), 0.0);
}

TEST(SwimFitness, MeterMatchesTheFormulaOnATrial) {
  const BodyPlan fish = test_fish();
  SwimTrial trial;
  trial.steps = 200;
  const SwimScore s = swim_trial(fish, trial);
  // The same trajectory, recorded by hand.
  Swimmer sw(fish, trial.sim);
  std::vector<glm::dvec3> p = {sw.centre_of_mass()};
  for (int i = 0; i < trial.steps; ++i) {
    sw.drive_controllers();
    ASSERT_TRUE(sw.step());
    p.push_back(sw.centre_of_mass());
  }
  EXPECT_FALSE(s.blew_up);
  EXPECT_FALSE(s.cut_off);
  EXPECT_EQ(s.steps, 200);
  EXPECT_NEAR(s.fitness, swim_fitness(p), 1e-12 * (1.0 + s.fitness));
  EXPECT_GT(s.fitness, 0.01);  // the fish moves
}

TEST(SwimFitness, BlowUpScoresZeroAndStopsAtOnce) {
  SwimTrial trial;
  trial.steps = 300;
  // Any motion faster than 1 µm/s counts as a blow-up: the first stroke trips it.
  trial.sim.max_speed = 1e-6;
  const SwimScore s = swim_trial(test_fish(), trial);
  EXPECT_TRUE(s.blew_up);
  EXPECT_FALSE(s.cut_off);
  EXPECT_EQ(s.fitness, 0.0);
  EXPECT_LT(s.steps, 5);
  EXPECT_GE(s.steps, 1);
}

TEST(SwimFitness, CutOffAtQuarterTimeKeepsTheScoreSoFar) {
  SwimTrial trial;
  trial.steps = 200;
  EXPECT_EQ(cutoff_step(trial), 50);
  SwimTrial quarter = trial;
  quarter.steps = 50;
  const SwimScore partial = swim_trial(test_fish(), quarter);

  // Threshold above what the fish reaches by step 50: stopped there, with that score.
  trial.cutoff_threshold = partial.fitness * 1.0001;
  const SwimScore cut = swim_trial(test_fish(), trial);
  EXPECT_TRUE(cut.cut_off);
  EXPECT_FALSE(cut.blew_up);
  EXPECT_EQ(cut.steps, 50);
  EXPECT_EQ(cut.fitness, partial.fitness);

  // Just below: it swims on to the end.
  trial.cutoff_threshold = partial.fitness * 0.9999;
  const SwimScore kept = swim_trial(test_fish(), trial);
  EXPECT_FALSE(kept.cut_off);
  EXPECT_EQ(kept.steps, 200);
  EXPECT_GT(kept.fitness, partial.fitness);

  // No threshold: same full run.
  trial.cutoff_threshold = 0.0;
  EXPECT_EQ(swim_trial(test_fish(), trial).fitness, kept.fitness);
}

Individual scored(double f, bool blew_up = false, bool cut_off = false) {
  Individual i;
  i.evaluated = true;
  i.score.fitness = f;
  i.score.blew_up = blew_up;
  i.score.cut_off = cut_off;
  return i;
}

TEST(SwimFitness, CutOffThresholdIgnoresFailedIndividuals) {
  // Lowest that completed is 2.0: a blow-up's 0 and a cut-off's partial 0.1 do not count.
  std::vector<Individual> prev = {scored(3.0), scored(0.0, true), scored(2.0), scored(0.1, false, true), scored(5.0)};
  EXPECT_DOUBLE_EQ(cutoff_threshold(prev, 0.2), 0.4);
  // Nobody completed: no cut-off.
  std::vector<Individual> failed = {scored(0.0, true), scored(0.3, false, true)};
  EXPECT_EQ(cutoff_threshold(failed, 0.2), 0.0);
  EXPECT_EQ(cutoff_threshold({}, 0.2), 0.0);
}

TEST(SwimFitness, MeasureSwimReportsSpeedInBodyLengths) {
  const BodyPlan fish = test_fish();
  const SwimReport r = measure_swim(fish, 2.0);
  EXPECT_FALSE(r.blew_up);
  EXPECT_NEAR(r.seconds, 2.0, 1e-9);
  EXPECT_GT(r.distance_m, 0.0);
  EXPECT_LE(r.distance_m, r.path_m + 1e-12);
  EXPECT_DOUBLE_EQ(r.speed_m_per_s, r.distance_m / r.seconds);
  EXPECT_DOUBLE_EQ(r.body_length_m, body_length(fish));
  EXPECT_DOUBLE_EQ(r.speed_bl_per_s, r.speed_m_per_s / r.body_length_m);
  EXPECT_DOUBLE_EQ(r.fitness, 0.5 * r.path_m + r.distance_m);
}

// The body-length fitness is the paper's f over the same swim, divided by the body length.
TEST(SwimFitness, InBodyLengthsIsThePapersFitnessDividedByTheBodyLength) {
  const BodyPlan fish = test_fish();
  SwimTrial trial;
  trial.steps = 300;
  const SwimScore metres = swim_trial(fish, trial);
  trial.params.in_body_lengths = true;
  const SwimScore lengths = swim_trial(fish, trial);
  const double bl = body_length(fish);
  EXPECT_GT(metres.fitness, 1.0);
  EXPECT_DOUBLE_EQ(lengths.fitness, metres.fitness / bl);
  EXPECT_DOUBLE_EQ(lengths.check_fitness, metres.check_fitness / bl);
  // The cut-off compares the fitness in its own unit: a threshold between the two stops one.
  trial.cutoff_threshold = 0.5 * (lengths.check_fitness + metres.check_fitness);
  EXPECT_TRUE(swim_trial(fish, trial).cut_off);
  trial.params.in_body_lengths = false;
  EXPECT_FALSE(swim_trial(fish, trial).cut_off);
  SwimFitnessParams p;
  p.in_body_lengths = true;
  const SwimReport r = measure_swim(fish, 3.0, {}, p);
  EXPECT_DOUBLE_EQ(r.fitness, (0.5 * r.path_m + r.distance_m) / r.body_length_m);
}

// A recursive tail: a root and four copies of one node, all hinges about the same axis.
Genome recursive_eel(double copy_phase) {
  Genome g;
  g.period = 0.3;
  g.phase_offsets = true;
  NodeGene n;
  n.length = 0.2;
  n.radius = 0.1;
  n.joint_range = {0.5, 0.5};
  n.motor[0].curve.count = 2;
  n.motor[0].curve.points = {1.0, -1.0, 0.0, 0.0, 0.0, 0.0};
  NodeGene tail = n;
  tail.recursion_limit = 4;
  tail.copy_phase = copy_phase;
  g.nodes = {n, tail};
  EdgeGene e;
  e.from = 0;
  e.to = 1;
  e.attach = 1.0;
  EdgeGene self = e;
  self.from = 1;
  g.edges = {e, self};
  return g;
}

// Why the wave gene exists (docs/genome.md): copies of one node beat in step, a standing wave
// that pushes the water back and forth, while a wave running down the tail pushes it backwards.
TEST(SwimFitness, ARecursiveTailCarryingAWaveSwimsFarFasterThanOneBeatingInStep) {
  for (DragModel water : {DragModel::Water, DragModel::Reactive}) {
    SimConfig sim;
    sim.drag_model = water;
    const SwimReport in_step = measure_swim(expand(recursive_eel(0.0)), 10.0, sim);
    const SwimReport wave = measure_swim(expand(recursive_eel(0.8)), 10.0, sim);  // a fifth of a period a copy
    ASSERT_FALSE(in_step.blew_up);
    ASSERT_FALSE(wave.blew_up);
    // Measured: drag-only water 0.005 BL/s in step, 0.50 with the wave; reactive 0.12 in step (a
    // flapping tip sheds the wake too) and 1.20 with the wave.
    EXPECT_GT(wave.speed_bl_per_s, 0.4) << drag_model_name(water);
    EXPECT_GT(wave.speed_bl_per_s, 8.0 * in_step.speed_bl_per_s) << drag_model_name(water);
  }
}

}  // namespace
}  // namespace evo
