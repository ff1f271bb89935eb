#include "evolve/evolution.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "evolve/checkpoint.h"
#include "evolve_fixtures.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scratch_dir.h"

namespace evo {
namespace {

EvolutionState run(const EvolutionSettings& s, int threads) {
  ThreadEvaluator ev(threads);
  EvolutionState st = start_evolution(s);
  while (!st.finished()) run_generation(st, ev);
  return st;
}

// Servo physics in the cross-flow water: the values recorded before muscle physics existed,
// unchanged by it (old files and checkpoints evolve exactly as they did).
constexpr uint64_t kServoPopulationHash = 9031537297351062200ull;
constexpr uint64_t kServoBestBits = 4602372957345342927ull;  // best fitness 0.48302125784865...
// Muscle physics in the drag-only water: the values recorded before the reactive water existed,
// unchanged by it.
constexpr uint64_t kWaterPopulationHash = 3812561633844568101ull;
constexpr uint64_t kWaterBestBits = 4598964197441606966ull;
// Muscle physics in the default water, reactive.
constexpr uint64_t kRecordedPopulationHash = 7635308513860430004ull;
constexpr uint64_t kRecordedBestBits = 4608217142558737112ull;  // best fitness 1.22975482821146...

uint64_t bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(Determinism, SameResultOnOneTwoAndThreeThreads) {
  const EvolutionSettings s = small_settings(12, 3, 150);
  const EvolutionState one = run(s, 1);
  const EvolutionState two = run(s, 2);
  const EvolutionState three = run(s, 3);
  EXPECT_EQ(population_hash(one.population), population_hash(two.population));
  EXPECT_EQ(population_hash(one.population), population_hash(three.population));
  ASSERT_EQ(one.history.size(), 3u);
  for (size_t g = 0; g < 3; ++g) {
    EXPECT_EQ(bits(one.history[g].best), bits(three.history[g].best));
    EXPECT_EQ(bits(one.history[g].mean), bits(two.history[g].mean));
  }
  // Another seed is another run.
  EvolutionSettings other = s;
  other.seed = s.seed + 1;
  other.generations = 1;
  EvolutionSettings first = s;
  first.generations = 1;
  EXPECT_NE(population_hash(run(other, 2).population), population_hash(run(first, 2).population));
}

// A recorded run: the same seed must give these bits on every build and machine (the
// physics, the operators and the random streams all feed it). When a change alters them on
// purpose, run this test, record the new values and say why in the commit.
TEST(Determinism, AFixedSeedGivesTheRecordedPopulation) {
  const EvolutionState st = run(small_settings(12, 3, 150), 2);
  EXPECT_EQ(population_hash(st.population), kRecordedPopulationHash);
  EXPECT_EQ(bits(st.history.back().best), kRecordedBestBits) << st.history.back().best;
  EvolutionSettings water = small_settings(12, 3, 150);
  water.trial.sim.drag_model = DragModel::Water;
  const EvolutionState drag_only = run(water, 2);
  EXPECT_EQ(population_hash(drag_only.population), kWaterPopulationHash);
  EXPECT_EQ(bits(drag_only.history.back().best), kWaterBestBits) << drag_only.history.back().best;
  EvolutionSettings servo = small_settings(12, 3, 150);
  servo.trial.sim.physics = Physics::Servo;
  servo.trial.sim.drag_model = DragModel::CrossFlow;
  const EvolutionState old = run(servo, 2);
  EXPECT_EQ(population_hash(old.population), kServoPopulationHash);
  EXPECT_EQ(bits(old.history.back().best), kServoBestBits) << old.history.back().best;
}

// The cost budget (0.3) in the default water: a recorded run too; the budget changes it.
constexpr uint64_t kBudgetPopulationHash = 8635245226646899174ull;

TEST(Determinism, ACostBudgetRunIsTheSameOnOneAndTwoThreadsAndRecorded) {
  EvolutionSettings s = small_settings(12, 3, 150);
  s.trial.params.max_cost_of_transport = 0.3;
  const EvolutionState one = run(s, 1), two = run(s, 2);
  EXPECT_EQ(population_hash(one.population), population_hash(two.population));
  EXPECT_EQ(population_hash(two.population), kBudgetPopulationHash);
  EXPECT_NE(population_hash(two.population), kRecordedPopulationHash);
  // Every score is the paper's f times the factor, <= the free swim's.
  for (const Individual& ind : two.population) {
    SwimTrial free = s.trial;
    free.params.max_cost_of_transport = 0.0;
    if (ind.score.cut_off || ind.score.blew_up) continue;
    EXPECT_LE(ind.score.fitness, swim_trial(expand(ind.genome), free).fitness);
  }
  // Saved in the checkpoint bit for bit; a run resumed from it ends as the unbroken one.
  EvolutionSettings two_gens = s;
  two_gens.generations = 2;
  EvolutionState part = run(two_gens, 2);
  const std::string text = checkpoint_to_json_text(part);
  EXPECT_NE(text.find("\"max_cost_of_transport\": 0.3"), std::string::npos);
  EvolutionState resumed = checkpoint_from_json_text(text, "cp.json");
  EXPECT_EQ(bits(resumed.settings.trial.params.max_cost_of_transport), bits(0.3));
  resumed.settings.generations = 3;
  ThreadEvaluator ev(1);
  while (!resumed.finished()) run_generation(resumed, ev);
  EXPECT_EQ(population_hash(resumed.population), population_hash(two.population));
  // A checkpoint of servo physics with a budget is refused, as the settings are.
  nlohmann::json servo = nlohmann::json::parse(text);
  servo["settings"]["sim"]["physics"] = "servo";
  try {
    checkpoint_from_json_text(servo.dump(), "cp.json");
    ADD_FAILURE() << "a servo checkpoint with a cost budget was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_cost_of_transport: needs muscle physics"), std::string::npos) << e.what();
  }
}

// The steering term: the same on one and two threads, its settings saved in the checkpoint,
// and a resumed run ends as the unbroken one. Every score is at most the run without it.
TEST(Determinism, ASteeringRunIsTheSameOnOneAndTwoThreadsAndResumes) {
  EvolutionSettings s = small_settings(10, 3, 150);
  s.trial.steer.radius_bl = 2.0;
  s.trial.steer.samples = 2;
  s.trial.steer.seconds = 3.0;
  s.trial.steer.settle_seconds = 1.0;
  ASSERT_EQ(validate_settings(s), "");
  const EvolutionState one = run(s, 1), two = run(s, 2);
  EXPECT_EQ(population_hash(one.population), population_hash(two.population));
  EXPECT_NE(population_hash(two.population), population_hash(run(small_settings(10, 3, 150), 2).population));
  for (const Individual& ind : two.population) {
    SwimTrial plain = s.trial;
    plain.steer.radius_bl = 0.0;
    if (!ind.score.completed()) continue;
    EXPECT_LE(ind.score.fitness, swim_trial(expand(ind.genome), plain).fitness);
  }
  EvolutionSettings two_gens = s;
  two_gens.generations = 2;
  const std::string text = checkpoint_to_json_text(run(two_gens, 2));
  EvolutionState resumed = checkpoint_from_json_text(text, "cp.json");
  EXPECT_EQ(resumed.settings.trial.steer.radius_bl, 2.0);
  EXPECT_EQ(resumed.settings.trial.steer.samples, 2);
  EXPECT_EQ(resumed.settings.trial.steer.seconds, 3.0);
  EXPECT_EQ(resumed.settings.trial.steer.settle_seconds, 1.0);
  resumed.settings.generations = 3;
  ThreadEvaluator ev(1);
  while (!resumed.finished()) run_generation(resumed, ev);
  EXPECT_EQ(population_hash(resumed.population), population_hash(two.population));
  // Out of range: a one-line reason naming the field.
  EvolutionSettings bad = s;
  bad.trial.steer.radius_bl = -1.0;
  EXPECT_EQ(validate_settings(bad).rfind("steer.radius_bl:", 0), 0u);
  bad = s;
  bad.trial.steer.samples = 0;
  EXPECT_EQ(validate_settings(bad).rfind("steer.samples:", 0), 0u);
  bad = s;
  bad.trial.steer.seconds = 1.5;  // leaves one sample after the settle time
  EXPECT_EQ(validate_settings(bad).rfind("steer.seconds:", 0), 0u);
  bad = s;
  bad.trial.steer.power = 0.0;
  EXPECT_EQ(validate_settings(bad).rfind("steer.power:", 0), 0u);
  // A power other than the default goes through the checkpoint.
  EvolutionSettings linear = two_gens;
  linear.trial.steer.power = 1.0;
  const EvolutionState back = checkpoint_from_json_text(checkpoint_to_json_text(run(linear, 1)), "cp.json");
  EXPECT_EQ(back.settings.trial.steer.power, 1.0);
  EXPECT_EQ(resumed.settings.trial.steer.power, 0.5);  // absent: the default
}

TEST(Evolution, StatsAndTheCutOffRule) {
  EvolutionSettings s = small_settings(16, 3, 200);
  const EvolutionState st = run(s, 2);
  ASSERT_EQ(st.history.size(), 3u);
  // No cut-off in generation 0: there is no previous generation to compare with.
  EXPECT_EQ(st.history[0].cutoffs, 0);
  EXPECT_EQ(st.history[0].evaluations, 16);
  for (const GenerationStats& g : st.history) {
    EXPECT_GE(g.best, g.mean);
    EXPECT_GE(g.mean, g.min);
    EXPECT_GE(g.min, 0.0);
    EXPECT_GT(g.evals_per_s, 0.0);
    EXPECT_GT(g.seconds, 0.0);
  }
  // Unchanged elites keep their score and are not run again.
  EXPECT_LE(st.history[1].evaluations, 16 - elite_count(16, 0.2));
  // The best never gets worse: elites are kept with their scores.
  EXPECT_GE(st.history[1].best, st.history[0].best);
  EXPECT_GE(st.history[2].best, st.history[1].best);
  // Cut-off individuals really stopped at a quarter of the trial, below the threshold.
  EvolutionState two = start_evolution(s);
  ThreadEvaluator ev(2);
  run_generation(two, ev);
  const double threshold = cutoff_threshold(two.population, 0.2);
  EXPECT_GT(threshold, 0.0);
  run_generation(two, ev);
  for (const Individual& i : two.population)
    if (i.score.cut_off) {
      EXPECT_EQ(i.score.steps, 50);
      EXPECT_LT(i.fitness(), threshold);
    } else if (!i.score.blew_up) {
      EXPECT_EQ(i.score.steps, 200);
    }
}

// Each generation reports how fast its best swims, as `evoquarium swim` would measure it.
TEST(Evolution, EachGenerationSaysHowFastItsBestSwims) {
  EvolutionSettings s = small_settings(16, 4, 150);
  s.trial.sim.physics = Physics::Servo;
  s.trial.sim.drag_model = DragModel::OpenEnds;  // measured in the run's water
  ThreadEvaluator ev(2);
  EvolutionState st = start_evolution(s);
  while (!st.finished()) {
    run_generation(st, ev);
    const Individual& best = st.population[size_t(rank_population(st.population)[0])];
    const SwimReport r = measure_swim(expand(best.genome), kSpeedReportSeconds, s.trial.sim);
    EXPECT_EQ(bits(st.history.back().best_bl_per_s), bits(r.speed_bl_per_s)) << "generation " << st.generation;
    EXPECT_GT(r.speed_bl_per_s, 0.0);
  }
}

TEST(Determinism, ResumedRunEqualsUnbrokenRun) {
  const EvolutionSettings s = small_settings(12, 4, 150);
  const EvolutionState straight = run(s, 2);

  test::ScratchDir dir("resume");
  {
    EvolutionSettings first = s;
    ThreadEvaluator ev(2);
    EvolutionState st = start_evolution(first);
    for (int g = 0; g < 2; ++g) {
      run_generation(st, ev);
      write_generation_files(dir.str(), st);
    }
  }  // "stopped" after generation 1
  EvolutionState resumed = load_checkpoint(dir.str() + "/checkpoint.json");
  EXPECT_EQ(resumed.generation, 1);
  ThreadEvaluator ev(1);  // another thread count too
  while (!resumed.finished()) run_generation(resumed, ev);
  EXPECT_EQ(resumed.generation, 3);
  EXPECT_EQ(population_hash(resumed.population), population_hash(straight.population));
  EXPECT_EQ(bits(resumed.history.back().best), bits(straight.history.back().best));
  // Same genomes, one by one (the hash covers them too; this names the first difference).
  ASSERT_EQ(resumed.population.size(), straight.population.size());
  for (size_t i = 0; i < straight.population.size(); ++i) {
    Creature a, b;
    a.genome = resumed.population[i].genome;
    b.genome = straight.population[i].genome;
    EXPECT_EQ(creature_to_json_text(a), creature_to_json_text(b)) << "slot " << i;
    EXPECT_EQ(bits(resumed.population[i].fitness()), bits(straight.population[i].fitness())) << "slot " << i;
  }
}

TEST(Evolution, CheckpointRoundTripsExactly) {
  EvolutionSettings s = small_settings(12, 2, 100);
  s.phase_offsets = true;
  s.trial.sim.stepper = Stepper::QuickStep;
  s.trial.sim.physics = Physics::Servo;
  s.trial.sim.drag_model = DragModel::OpenEnds;
  s.trial.params.in_body_lengths = true;
  EvolutionState st = run(s, 2);
  st.population[3].pinned = true;
  st.population[5].removed = true;
  const std::string text = checkpoint_to_json_text(st);
  const EvolutionState back = checkpoint_from_json_text(text, "cp.json");
  EXPECT_EQ(checkpoint_to_json_text(back), text);
  EXPECT_EQ(population_hash(back.population), population_hash(st.population));
  EXPECT_TRUE(back.population[3].pinned);
  EXPECT_TRUE(back.population[5].removed);
  EXPECT_EQ(back.settings.trial.sim.stepper, Stepper::QuickStep);
  EXPECT_EQ(back.settings.trial.sim.drag_model, DragModel::OpenEnds);
  EXPECT_EQ(back.settings.trial.sim.physics, Physics::Servo);
  EXPECT_TRUE(back.settings.trial.params.in_body_lengths);
  // Checkpoints from before the choices ran servo physics in the cross-flow model, with the
  // paper's fitness in metres.
  std::string old = text;
  for (const std::string field :
       {"\"physics\": \"servo\",", "\"drag\": \"open-ends\",", "\"max_joint_speed\": 15.0,"}) {
    const size_t at = old.rfind(field);  // in the settings, after the creature documents
    ASSERT_NE(at, std::string::npos) << field;
    old.erase(at, field.size());
  }
  const SimConfig was = checkpoint_from_json_text(old, "old.json").settings.trial.sim;
  EXPECT_EQ(was.physics, Physics::Servo);
  EXPECT_EQ(was.drag_model, DragModel::CrossFlow);
  EXPECT_EQ(was.max_joint_speed, 15.0);
  nlohmann::json paper = nlohmann::json::parse(text);
  ASSERT_EQ(paper["settings"].erase("fitness_in_body_lengths"), 1u);
  EXPECT_FALSE(checkpoint_from_json_text(paper.dump(), "old.json").settings.trial.params.in_body_lengths);
  // No cost budget: none written (older checkpoints keep their bytes) and none read.
  EXPECT_EQ(text.find("max_cost_of_transport"), std::string::npos);
  EXPECT_EQ(back.settings.trial.params.max_cost_of_transport, 0.0);
  EXPECT_TRUE(back.settings.phase_offsets);
  EXPECT_EQ(back.settings.seed, s.seed);
  EXPECT_EQ(back.history.size(), 2u);
  // The cut-off check value (what a later generation replays, score_reuse.h) survives too.
  for (size_t i = 0; i < st.population.size(); ++i) {
    const double a = st.population[i].score.check_fitness, b = back.population[i].score.check_fitness;
    EXPECT_EQ(std::isnan(a), std::isnan(b)) << "slot " << i;
    if (!std::isnan(a)) {
      EXPECT_EQ(bits(a), bits(b)) << "slot " << i;
    }
  }
  EXPECT_EQ(back.history[1].reused, st.history[1].reused);
  // Older checkpoints have no check values: read as unknown, which only costs a reuse.
  std::string before_reuse = text;
  for (size_t line; (line = before_reuse.find("\"check_fitness\"")) != std::string::npos;)
    before_reuse.erase(line, before_reuse.find('\n', line) + 1 - line);
  for (const Individual& ind : checkpoint_from_json_text(before_reuse, "old.json").population)
    EXPECT_TRUE(std::isnan(ind.score.check_fitness));
}

void expect_error(const std::string& text, const std::string& want) {
  try {
    checkpoint_from_json_text(text, "cp.json");
    ADD_FAILURE() << "no error for " << want;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(want), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("cp.json: ", 0), 0u) << m;
  }
}

TEST(Evolution, BadCheckpointsGiveOneLineErrors) {
  const EvolutionState st = run(small_settings(12, 1, 50), 2);
  const std::string good = checkpoint_to_json_text(st);
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  // The settings come after the population's creature documents, which name the water too.
  auto replace_in_settings = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.rfind(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  expect_error("{ not json", "cp.json: syntax error at line 1, column 4");
  expect_error("[1, 2]", "cp.json: must be an object, not an array");
  expect_error(replace("\"evoquarium-evolution-checkpoint\"", "\"other\""),
               "cp.json: format: \"other\" is not \"evoquarium-evolution-checkpoint\"");
  expect_error(replace_in_settings("\"version\": 1", "\"version\": 7"), "cp.json: version: 7 is not supported");
  expect_error(replace("\"population\": 12", "\"population\": 1"), "settings.population: 1 is outside");
  // (keys are written sorted, settings' fields at an indent of 2)
  expect_error(replace("\n  \"steps\": 50", "\n  \"steps\": \"many\""),
               "settings.steps: must be a whole number, not a string");
  expect_error(replace("\"id\": 0", "\"id\": -4"), "population[0].id: must be a non-negative whole number, not -4");
  expect_error(replace("\"stepper\": \"step\"", "\"stepper\": \"rk4\""), "settings.sim.stepper");
  expect_error(replace_in_settings("\"drag\": \"reactive\"", "\"drag\": \"syrup\""),
               "settings.sim.drag: \"syrup\" is not");
  expect_error(replace_in_settings("\"physics\": \"muscle\"", "\"physics\": \"steam\""),
               "settings.sim.physics: \"steam\" is not");
  expect_error(replace("\"generation\": 0,", "\"generation\": 5,"), "generation: 5 is outside");
  expect_error(replace("\"pinned\": false", "\"pinned\": 3"),
               "population[0].pinned: must be true or false, not a number");
  expect_error(replace("\"origin\": \"random\"", "\"origin\": \"magic\""),
               "population[0].origin: \"magic\" is not \"random\", \"elite\"");
  expect_error(replace("\"nodes\"", "\"nodez\""), "population[0].creature");
}

TEST(Evolution, GenerationFilesHaveTheHeaderAndOneRowPerGeneration) {
  const EvolutionState st = run(small_settings(12, 3, 80), 2);
  test::ScratchDir dir("files");
  write_generation_files(dir.str(), st);
  write_population_files(dir.str(), st, 3);
  std::istringstream csv(read_file(dir.str() + "/generations.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "generation,best,mean,min,blowups,cutoffs,evals_per_s,seconds,evaluations,reused,best_bl_per_s");
  int rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(line.rfind(std::to_string(rows) + ",", 0), 0u) << line;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 10);
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  const Creature best = load_creature(dir.str() + "/best.creature.json");
  EXPECT_EQ(best.fitness, st.history.back().best);
  EXPECT_EQ(load_creature(dir.str() + "/population/000.creature.json").fitness, best.fitness);
  EXPECT_GE(best.fitness, load_creature(dir.str() + "/population/001.creature.json").fitness);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "population/002.creature.json"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "population/003.creature.json"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "checkpoint.json"));
}

TEST(Evolution, SettingsAreValidated) {
  EvolutionSettings s;
  EXPECT_EQ(validate_settings(s), "");
  s.population = 1;
  EXPECT_EQ(validate_settings(s).rfind("population:", 0), 0u);
  s = {};
  s.trial.params.max_cost_of_transport = 0.3;
  EXPECT_EQ(validate_settings(s), "");
  for (double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    s.trial.params.max_cost_of_transport = bad;
    EXPECT_EQ(validate_settings(s).rfind("max_cost_of_transport:", 0), 0u) << bad;
  }
  // Servo motors report no work: a budget there would be ignored, so it is refused.
  s = {};
  s.trial.sim.physics = Physics::Servo;
  EXPECT_EQ(validate_settings(s), "");
  s.trial.params.max_cost_of_transport = 0.3;
  EXPECT_EQ(validate_settings(s), "max_cost_of_transport: needs muscle physics (servo motors report no work)");
  s = {};
  s.selection.reproduction = 0.8;
  s.selection.crossover = 0.3;
  EXPECT_EQ(validate_settings(s).rfind("reproduction:", 0), 0u);
}

}  // namespace
}  // namespace evo
