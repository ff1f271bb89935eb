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

TEST(SwimFitness, TheCostBudgetFactorIsMinOfOneAndTheBudgetOverTheCost) {
  // 10 kg swum 5 m: C m g d = 0.3 x 10 x 9.81 x 5 = 147.15 J is the budget's work.
  EXPECT_EQ(cost_budget_factor(0.3, 100.0, 10.0, 5.0), 1.0);          // CoT 0.204, under budget
  EXPECT_EQ(cost_budget_factor(0.3, 147.15, 10.0, 5.0), 1.0);         // at it
  EXPECT_DOUBLE_EQ(cost_budget_factor(0.3, 294.3, 10.0, 5.0), 0.5);   // CoT 0.6
  EXPECT_DOUBLE_EQ(cost_budget_factor(0.3, 1471.5, 10.0, 5.0), 0.1);  // CoT 3
  EXPECT_EQ(cost_budget_factor(0.0, 1e9, 10.0, 5.0), 1.0);            // off
  EXPECT_EQ(cost_budget_factor(0.3, 0.0, 10.0, 0.0), 1.0);            // no work done
  EXPECT_EQ(cost_budget_factor(0.3, 50.0, 10.0, 0.0), 0.0);           // work done without getting anywhere
}

// The budget multiplies the fitness by min(1, C / CoT) of the swim so far, at the check step
// as at the end, with CoT as measure_swim reports it.
TEST(SwimFitness, ACostBudgetScalesTheFitnessByTheBudgetOverTheCost) {
  const BodyPlan fish = test_fish();
  SwimTrial trial;
  trial.steps = 300;
  const SwimScore free = swim_trial(fish, trial);
  // The same swim by hand: its cost of transport at the check step and at the end.
  Swimmer sw(fish, trial.sim);
  const glm::dvec3 start = sw.centre_of_mass();
  auto cot = [&] {
    return sw.positive_work() / (sw.total_mass() * kGravity * glm::length(sw.centre_of_mass() - start));
  };
  double cot_check = 0.0;
  for (int i = 0; i < trial.steps; ++i) {
    sw.drive_controllers();
    ASSERT_TRUE(sw.step());
    if (i + 1 == cutoff_step(trial)) cot_check = cot();
  }
  const double cot_end = cot();
  ASSERT_GT(cot_end, 0.01);
  ASSERT_GT(cot_check, 0.01);

  trial.params.max_cost_of_transport = 0.5 * cot_end;
  const SwimScore half = swim_trial(fish, trial);
  EXPECT_FALSE(half.cut_off);
  EXPECT_NEAR(half.fitness, 0.5 * free.fitness, 1e-12 * free.fitness);
  EXPECT_NEAR(half.check_fitness, free.check_fitness * std::min(1.0, 0.5 * cot_end / cot_check),
              1e-12 * free.check_fitness);
  // Under budget all along: the paper's fitness, bit for bit.
  trial.params.max_cost_of_transport = 1.01 * std::max(cot_end, cot_check);
  const SwimScore under = swim_trial(fish, trial);
  EXPECT_EQ(under.fitness, free.fitness);
  EXPECT_EQ(under.check_fitness, free.check_fitness);
  // The cut-off compares the fitness so far under the budget: a threshold between the two
  // check values stops only the run over budget.
  trial.params.max_cost_of_transport = 0.25 * cot_check;
  const SwimScore over = swim_trial(fish, trial);
  EXPECT_NEAR(over.check_fitness, 0.25 * free.check_fitness, 1e-12 * free.check_fitness);
  trial.cutoff_threshold = 0.5 * free.check_fitness;
  const SwimScore cut = swim_trial(fish, trial);
  EXPECT_TRUE(cut.cut_off);
  EXPECT_EQ(cut.fitness, over.check_fitness);
  trial.params.max_cost_of_transport = 0.0;
  EXPECT_FALSE(swim_trial(fish, trial).cut_off);
  // measure_swim's fitness is the same formula, on the cost it reports.
  SwimFitnessParams p;
  p.max_cost_of_transport = 0.1;
  const SwimReport r = measure_swim(fish, 3.0, {}, p);
  ASSERT_TRUE(r.has_work);
  ASSERT_GT(r.cost_of_transport, 0.1);
  EXPECT_NEAR(r.fitness, (0.5 * r.path_m + r.distance_m) * 0.1 / r.cost_of_transport, 1e-12 * r.fitness);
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
