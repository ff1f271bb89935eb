#include "brain/trainer.h"

#include <gtest/gtest.h>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "brain/brain_evaluator.h"
#include "brain/course.h"
#include "brain/train_files.h"
#include "brain/train_run.h"
#include "brain_fixtures.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "evolve/evolve_fixtures.h"
#include "scratch_dir.h"
#include "sim/ode_context.h"

namespace evo {
namespace {

TEST(BrainOperators, CrossoverTakesEveryGeneFromOneParentWithUpToFourCuts) {
  const std::vector<double> a(40, 0.0), b(40, 1.0);
  for (int max_points : {1, 4}) {
    for (uint64_t seed = 0; seed < 50; ++seed) {
      Rng rng(seed);
      const std::vector<double> c = crossover_weights(a, b, rng, max_points);
      int switches = 0;
      for (size_t i = 0; i < c.size(); ++i) {
        ASSERT_TRUE(c[i] == 0.0 || c[i] == 1.0);
        if (i && c[i] != c[i - 1]) ++switches;
      }
      EXPECT_EQ(c[0], 0.0);  // starts with the first parent
      EXPECT_GE(switches, 1);
      EXPECT_LE(switches, max_points);
    }
  }
}

TEST(BrainOperators, MutationRate) {
  Rng rng(3);
  std::vector<double> w(100, 0.5);
  mutate_weights(w, rng, 0.0, 1.0);
  EXPECT_EQ(w, std::vector<double>(100, 0.5));
  mutate_weights(w, rng, 1.0, 1.0);
  for (double x : w) EXPECT_NE(x, 0.5);
}

TEST(BrainOperators, GenerationsFromSeededStreams) {
  TrainSettings s;
  s.population = 10;
  const auto pop = initial_brains(s, 7);
  EXPECT_EQ(pop[0].weights, std::vector<double>(7, 0.0));  // the stage-1 gait
  EXPECT_EQ(pop[3].weights, initial_brains(s, 7)[3].weights);
  EXPECT_NE(pop[3].weights, pop[4].weights);
  std::vector<BrainIndividual> scored = pop;
  for (int i = 0; i < 10; ++i) scored[size_t(i)].result.fitness = double((i * 7) % 10);  // best: slot 0, then 3
  const auto next = next_brain_generation(scored, s, 1);
  ASSERT_EQ(next.size(), 10u);
  EXPECT_EQ(next[0].weights, scored[0].weights);  // elites copied unchanged, best first
  EXPECT_EQ(next[1].weights, scored[3].weights);
  EXPECT_EQ(next[5].weights, next_brain_generation(scored, s, 1)[5].weights);
  EXPECT_NE(next[5].weights, next_brain_generation(scored, s, 2)[5].weights);
}

TEST(Trainer, CheckTimeFollowsTheFormulaRateLimitedBothWays) {
  const double T = 20.0, a = 0.25;
  // Everyone survived a 5 s check: the formula says T, the step allows 5 + 0.05 T = 6 s.
  EXPECT_DOUBLE_EQ(grown_check_time(5.0, T, a, 200, 200), 6.0);
  // Half survived a 10 s check: the formula says 20 (0.75/2 + 0.25) = 12.5, capped at 11.
  EXPECT_DOUBLE_EQ(grown_check_time(10.0, T, a, 100, 200), 11.0);
  // Within one step of the formula: the formula.
  EXPECT_DOUBLE_EQ(grown_check_time(12.0, T, a, 100, 200), 12.5);
  // Few survived: the formula, 20 (0.75 * 10/200 + 0.25) = 5.75, is below t_c, which steps
  // down by at most 0.05 T.
  EXPECT_DOUBLE_EQ(grown_check_time(12.0, T, a, 10, 200), 11.0);
  EXPECT_DOUBLE_EQ(grown_check_time(6.0, T, a, 10, 200), 5.75);
  EXPECT_DOUBLE_EQ(grown_check_time(a * T, T, a, 0, 200), a * T);  // never below α T
  EXPECT_DOUBLE_EQ(grown_check_time(T, T, a, 200, 200), T);
  // From α T to T in (1 - α) / kMaxCheckTimeGrowth = 15 generations of full survival.
  double tc = a * T;
  for (int g = 0; g < 15; ++g) tc = grown_check_time(tc, T, a, 200, 200);
  EXPECT_NEAR(tc, T, 1e-9);
}

TrainSettings tiny(int population, int generations, int steps) {
  TrainSettings s;
  s.population = population;
  s.generations = generations;
  s.steps = steps;
  s.seed = 11;
  return s;
}

void run_generations(TrainState& st, const FollowCourse& c, int threads) {
  ThreadPool pool(threads, [] { ensure_ode_thread(); });
  while (!st.finished()) run_training_generation(st, c, pool);
}

TEST(Trainer, DeterministicForAnyThreadCountAndResumable) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"));
  TrainState one = start_training(tiny(8, 3, 300), course.dof);
  run_generations(one, course, 1);
  TrainState two = start_training(tiny(8, 3, 300), course.dof);
  run_generations(two, course, 2);
  const uint64_t h = course_hash(course);
  EXPECT_EQ(train_checkpoint_to_json_text(one, h), train_checkpoint_to_json_text(two, h));
  EXPECT_EQ(train_generations_csv(one.history), train_generations_csv(two.history));

  // Stop after two generations, save, load, finish: the same bits as the unbroken run.
  TrainState part = start_training(tiny(8, 2, 300), course.dof);
  run_generations(part, course, 2);
  uint64_t saved = 0;
  TrainState resumed = train_checkpoint_from_json_text(train_checkpoint_to_json_text(part, h), "c.json", &saved);
  EXPECT_EQ(saved, h);
  EXPECT_EQ(train_checkpoint_to_json_text(resumed, h), train_checkpoint_to_json_text(part, h));
  resumed.settings.generations = 3;
  run_generations(resumed, course, 1);
  EXPECT_EQ(train_checkpoint_to_json_text(resumed, h), train_checkpoint_to_json_text(one, h));
}

// With generated paths and bend outputs: every generation trains on its own paths, the same
// for all its individuals, from the seed alone, so threads and a resume change nothing.
TEST(Trainer, ACurriculumRunIsDeterministicForAnyThreadCountAndResumable) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"));
  TrainSettings s = tiny(6, 3, 250);
  s.curriculum.paths = 2;
  s.curriculum.length_bl = 4.0;
  s.curriculum.loose_heading_failure_bl = 4.0;
  s.follow.fitness.relative = true;
  s.layout = BrainLayout::Bend;
  const auto g1 = generation_courses(s, course, 1), g2 = generation_courses(s, course, 2);
  ASSERT_EQ(g1.size(), 2u);
  EXPECT_NE(g1[0].path.points, g2[0].path.points);
  EXPECT_NE(g1[0].path.points, g1[1].path.points);
  EXPECT_NEAR(g1[0].path.length(), 4.0 * course.body_length, 1e-6);
  EXPECT_EQ(g1[0].plan.parts[0].start, course_on_path(course, g1[0].path).plan.parts[0].start);

  TrainState one = start_training(s, course.dof);
  run_generations(one, course, 1);
  TrainState two = start_training(s, course.dof);
  run_generations(two, course, 2);
  const uint64_t h = course_hash(course);
  EXPECT_EQ(train_checkpoint_to_json_text(one, h), train_checkpoint_to_json_text(two, h));
  EXPECT_EQ(one.population[0].weights.size(), NetworkShape({course.dof, course.dof, BrainLayout::Bend}).weight_count());
  // Elites run again on each generation's paths: every individual on both paths.
  for (const TrainGenerationStats& g : one.history) EXPECT_EQ(g.evaluations, 12);

  TrainSettings shorter = s;
  shorter.generations = 2;
  TrainState part = start_training(shorter, course.dof);
  run_generations(part, course, 2);
  TrainState resumed = train_checkpoint_from_json_text(train_checkpoint_to_json_text(part, h), "c.json", nullptr);
  EXPECT_EQ(resumed.settings.curriculum.paths, 2);
  EXPECT_EQ(resumed.settings.layout, BrainLayout::Bend);
  EXPECT_EQ(resumed.settings.curriculum.loose_heading_failure_bl, 4.0);
  EXPECT_TRUE(resumed.settings.follow.fitness.relative);
  resumed.settings.generations = 3;
  run_generations(resumed, course, 1);
  EXPECT_EQ(train_checkpoint_to_json_text(resumed, h), train_checkpoint_to_json_text(one, h));
  EXPECT_EQ(best_brain_record(one, "b", "").layout, "bend");
}

// The heading-failure ramp (brain/curriculum.h): generation 0 is judged at the loose
// distance. At 0.05 BL every run fails; loosened to 100 BL none does, on the same paths.
TEST(Trainer, TheFirstGenerationIsJudgedAtTheLooseHeadingFailureDistance) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"));
  TrainSettings s = tiny(6, 3, 300);
  s.alpha = 1.0;  // failures checked all along
  s.curriculum.paths = 2;
  s.curriculum.length_bl = 4.0;
  s.follow.heading_failure_bl = 0.05;
  TrainState tight = start_training(s, course.dof);
  run_generations(tight, course, 1);
  EXPECT_EQ(tight.history[0].heading_failures, 6);
  s.curriculum.loose_heading_failure_bl = 100.0;
  TrainState loose = start_training(s, course.dof);
  run_generations(loose, course, 1);
  EXPECT_EQ(loose.history[0].heading_failures, 0);
  EXPECT_EQ(loose.history[0].normal, 6);
}

// The saved brain of a curriculum run: the elite that follows best the validation paths,
// set kValidationSet of the course's generator, which neither training nor the benchmark
// (set 0) nor --restarts (set 1) uses; each elite's figures are those `course` gives it on
// those paths; chosen the same on any thread count; the paper's form and 0 validation paths
// keep best().
TEST(Trainer, ACurriculumRunSavesTheEliteThatFollowsTheValidationPathsBest) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"));
  TrainSettings s = tiny(10, 1, 200);
  s.curriculum.paths = 1;
  s.curriculum.length_bl = 3.0;
  s.validation_paths = 3;
  const auto v = validation_paths(s, course.body_length);
  ASSERT_EQ(v.size(), 3u);
  const std::vector<CoursePath> set = generated_course(3, kValidationSet);
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(v[i].points, scale_to_body(set[i].path, course.body_length, "v").points);
    for (int other : {0, 1})
      EXPECT_NE(v[i].points, scale_to_body(generated_course(3, other)[i].path, course.body_length, "o").points);
  }
  TrainState st = start_training(s, course.dof);
  run_generations(st, course, 2);
  EXPECT_EQ(st.champion, -1);
  ThreadPool one(1, [] { ensure_ode_thread(); }), two(2, [] { ensure_ode_thread(); });
  choose_champion(st, course, one);
  const int champion = st.champion;
  const ValidationSummary chosen = st.champion_summary;
  ASSERT_GE(champion, 0);
  EXPECT_EQ(chosen.course.paths, 3);
  // Through an evaluator, with progress: every elite on every path, counted up to the total.
  ThreadBrainEvaluator evaluator(two);
  std::vector<size_t> done;
  choose_champion(st, course, evaluator, [&](size_t d, size_t total) {
    EXPECT_EQ(total, 6u);  // 3 paths x 2 elites
    done.push_back(d);
  });
  ASSERT_EQ(done.size(), 6u);
  for (size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], i + 1);
  EXPECT_EQ(st.champion, champion);
  EXPECT_EQ(st.champion_summary.course.median_distance_bl, chosen.course.median_distance_bl);
  // An elite (the best 2 of 10) whose figures are the course's, and no elite validated better.
  const std::vector<int> ranked = rank_brains(st.population);
  EXPECT_TRUE(champion == ranked[0] || champion == ranked[1]);
  FollowParams rules;
  rules.sim = s.follow.sim;
  for (int e : {ranked[0], ranked[1]}) {
    const Network net({course.dof, st.hidden, s.layout}, st.population[size_t(e)].weights);
    const std::vector<CourseRun> runs = run_course(test::darter_plan(), rules, &net, set);
    ValidationSummary mine;
    mine.course = summarise_course(runs);
    for (const CourseRun& r : runs)
      mine.strays +=
          r.run.result.max_distance > kValidationStrayBl * r.run.body_length || r.run.result.heading_failure();
    EXPECT_FALSE(validates_better(mine, chosen)) << e;
    if (e == champion) {
      EXPECT_EQ(mine.strays, chosen.strays);
      EXPECT_EQ(mine.course.heading_failures, chosen.course.heading_failures);
      EXPECT_DOUBLE_EQ(mine.course.median_distance_bl, chosen.course.median_distance_bl);
      EXPECT_DOUBLE_EQ(mine.course.worst_distance_bl, chosen.course.worst_distance_bl);
      EXPECT_DOUBLE_EQ(mine.course.median_speed_bl_per_s, chosen.course.median_speed_bl_per_s);
    }
  }
  EXPECT_EQ(best_brain_record(st, "b", "").weights, st.population[size_t(champion)].weights);

  st.settings.validation_paths = 0;
  choose_champion(st, course, one);
  EXPECT_EQ(st.champion, -1);
  TrainState paper = start_training(tiny(4, 1, 50), course.dof);
  run_generations(paper, course, 1);
  choose_champion(paper, course, one);
  EXPECT_EQ(paper.champion, -1);
}

// choose_champion's order: strays first (the commoner sign of a brain that loses paths), then
// failures, blow-ups and the median distance; a tie is not better.
TEST(Trainer, FewerStraysValidateBetterThanACloserMedian) {
  ValidationSummary a, b;
  a.strays = 1, a.course.heading_failures = 1, a.course.median_distance_bl = 0.40;
  b.strays = 4, b.course.heading_failures = 0, b.course.median_distance_bl = 0.25;
  EXPECT_TRUE(validates_better(a, b));
  EXPECT_FALSE(validates_better(b, a));
  b.strays = 1;
  EXPECT_TRUE(validates_better(b, a));  // as many strays, fewer failures
  b.course.heading_failures = 1, b.course.blow_ups = 1;
  EXPECT_TRUE(validates_better(a, b));
  b.course.blow_ups = 0;
  EXPECT_TRUE(validates_better(b, a));  // closer
  b.course.median_distance_bl = a.course.median_distance_bl;
  EXPECT_FALSE(validates_better(a, b));
  EXPECT_FALSE(validates_better(b, a));
}

// A checkpoint from before the curriculum (version 2, no curriculum, layout or k4 settings)
// still resumes, as the paper's form.
TEST(Trainer, AVersionTwoCheckpointLoadsAsThePapersForm) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"));
  TrainState st = start_training(tiny(4, 2, 50), course.dof);
  run_generations(st, course, 1);
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(train_checkpoint_to_json_text(st, 7));
  doc["version"] = 2;
  for (const char* key : {"k4", "curriculum_paths", "curriculum_length_bl", "curriculum_ramp", "layout"})
    ASSERT_EQ(doc["settings"].erase(key), 1u) << key;
  const TrainState old = train_checkpoint_from_json_text(doc.dump(), "old.json", nullptr);
  EXPECT_FALSE(old.settings.curriculum.active());
  EXPECT_EQ(old.settings.layout, BrainLayout::Paper);
  EXPECT_EQ(old.settings.follow.fitness.k4, 0.0);
  EXPECT_EQ(train_checkpoint_to_json_text(old, 7), train_checkpoint_to_json_text(st, 7));
}

TEST(Trainer, ResultsOnSeveralPathsAverageAndTheWorstGroupCounts) {
  FollowResult a, b;
  a.fitness = -10.0;
  a.mean_distance = 0.2;
  a.max_distance = 0.5;
  a.progress = 1.0;
  a.reached_end = true;
  b.fitness = 1.0e4;
  b.group = FollowGroup::HeadingFailure;
  b.mean_distance = 0.6;
  b.max_distance = 3.0;
  b.progress = 0.5;
  const FollowResult c = combine_results({a, b});
  EXPECT_DOUBLE_EQ(c.fitness, 0.5 * (1.0e4 - 10.0));
  EXPECT_EQ(c.group, FollowGroup::HeadingFailure);
  EXPECT_DOUBLE_EQ(c.mean_distance, 0.4);
  EXPECT_DOUBLE_EQ(c.max_distance, 3.0);
  EXPECT_DOUBLE_EQ(c.progress, 0.75);
  EXPECT_FALSE(c.reached_end);
}

// A recorded run: the same seed must give these bits on every build and machine, at any
// thread count (the physics, the target rule, the network, the operators and the random
// streams all feed it). When a change alters them on purpose, run this test, record the new
// values and say why in the commit.
constexpr uint64_t kRecordedBrainsHash = 14965158889608868693ull;
constexpr uint64_t kRecordedBestBits = 13838828390676173223ull;  // best fitness -3.6743652659954...

// The darter in the servo physics its file names: these values were recorded before muscle
// physics existed, so they also show that stage 2 of old creatures is unchanged by it.
TEST(Determinism, AFixedSeedGivesTheRecordedBrains) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"), test::darter_sim());
  for (int threads : {1, 2}) {
    TrainSettings settings = tiny(8, 3, 300);
    settings.follow.sim = test::darter_sim();
    TrainState st = start_training(settings, course.dof);
    run_generations(st, course, threads);
    uint64_t best_bits;
    std::memcpy(&best_bits, &st.history.back().best, sizeof best_bits);
    EXPECT_EQ(brain_population_hash(st.population), kRecordedBrainsHash) << threads << " threads";
    EXPECT_EQ(best_bits, kRecordedBestBits) << threads << " threads, best " << st.history.back().best;
  }
}

TEST(Trainer, RunFilesAndSeveralBrainsOnOneBody) {
  const FollowCourse course = make_course(test::darter_plan(), test::preset("train-wave"));
  test::ScratchDir dir("train");
  TrainState st = start_training(tiny(6, 2, 200), course.dof);
  Creature base = load_creature(test::asset("creatures/darter-follow.creature.json"));
  TrainRunOptions o;
  o.out_dir = dir.str();
  o.brain_name = "wave";
  o.trained_on = "train-wave.path.json";
  o.show_progress = false;
  run_training(st, course, base, o);
  const Creature out = load_creature(dir.str() + "/best.creature.json");
  ASSERT_EQ(out.brains.size(), 2u);  // "follow" kept, "wave" added
  EXPECT_EQ(out.brains[0].name, "follow");
  EXPECT_EQ(out.brains[1].name, "wave");
  EXPECT_EQ(out.brains[1].weights, st.best().weights);
  EXPECT_EQ(out.brains[1].trained_on, "train-wave.path.json");
  const std::string csv = read_file(dir.str() + "/generations.csv");
  EXPECT_EQ(csv.rfind(std::string(kTrainCsvHeader) + "\n0,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  // Replacing a brain of the same name keeps its place.
  BrainRecord again = out.brains[1];
  again.name = "follow";
  EXPECT_EQ(creature_with_brain(out, again).brains.size(), 2u);
  EXPECT_EQ(creature_with_brain(out, again).brains[0].weights, again.weights);
}

TEST(Trainer, BadCheckpointsNameTheField) {
  auto error = [](const std::string& text) {
    try {
      train_checkpoint_from_json_text(text, "c.json", nullptr);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("{}"), "c.json: format: missing");
  EXPECT_EQ(error(R"({"format": "x"})"), R"(c.json: format: "x" is not "evoquarium-brain-checkpoint")");
  EXPECT_EQ(error(R"({"format": "evoquarium-brain-checkpoint", "version": 1})"),
            "c.json: version: 1 is not supported (this program reads versions 2 to 3)");
  const FollowCourse course = make_course(test::darter_plan(), test::preset("straight"));
  TrainState st = start_training(tiny(4, 1, 50), course.dof);
  run_generations(st, course, 1);
  std::string text = train_checkpoint_to_json_text(st, 1);
  const size_t at = text.find("\"population\":4");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"population\":1");
  EXPECT_EQ(error(text), "c.json: settings.population: 1 is outside [2, 100000]");
}

TEST(Trainer, ATinyBudgetBeatsAnUntrainedBrainOnUnseenPathsForEverySeed) {
  // Trained on the straight preset, tested on a path it never saw. The untrained gait's beat is
  // not quite symmetric, so it drifts off even a straight line (2 BL after 37 s) and the lane
  // change (after 31 s); a tiny budget does not learn to turn (that takes a minute, see
  // docs/stage2.md, Defaults), but it learns to correct the drift, which carries it further along
  // the lane change before it strays. Training runs must outlast the drift (45 s), or there is
  // nothing to learn. Every seed must show it, in the stage-2 fitness on the unseen path (lower is
  // better; both still fail, and a failure that comes later scores better) and in the share of the
  // path reached.
  const BodyPlan plan = test::darter_plan();
  const CreatureProbe probe = probe_creature(plan, test::darter_sim());
  const FollowCourse train = make_course(plan, probe, test::preset("straight"));
  const int generations = 6;  // about 7 s in Release and under ASan alike
  FollowRunOptions o;
  o.seconds = 40.0;
  std::vector<FollowCourse> unseen;
  std::vector<FollowResult> before;
  for (const char* name : {"lane-change"}) {
    unseen.push_back(make_course(plan, probe, test::preset(name)));
    before.push_back(run_follow(unseen.back(), nullptr, test::darter_params(), o));
    ASSERT_TRUE(before.back().heading_failure()) << name;  // the gait alone strays
  }
  for (uint64_t seed : {1, 2, 3}) {
    TrainSettings s = tiny(24, generations, 4500);
    s.seed = seed;
    s.follow.sim = test::darter_sim();
    TrainState st = start_training(s, train.dof);
    run_generations(st, train, 0);
    const Network trained({train.dof, st.hidden}, st.best().weights);
    for (size_t k = 0; k < unseen.size(); ++k) {
      const FollowResult after = run_follow(unseen[k], &trained, test::darter_params(), o);
      std::printf("seed %d path %zu: fitness %.2f -> %.2f, progress %.3f -> %.3f, seconds %.1f -> %.1f\n", int(seed), k,
                  before[k].fitness, after.fitness, before[k].progress, after.progress, before[k].seconds,
                  after.seconds);
      // Measured (seeds 1-3, 6 generations): progress 0.327 -> 0.379-0.409.
      EXPECT_LT(after.fitness, before[k].fitness) << "seed " << seed << ", path " << k;
      EXPECT_GT(after.progress, before[k].progress + 0.03) << "seed " << seed << ", path " << k;
    }
  }
}

}  // namespace
}  // namespace evo
