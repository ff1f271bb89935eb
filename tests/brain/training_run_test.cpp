// Stage 2 on a background thread (the sandbox's host): the same files as `evoquarium train`'s
// loop, the brain it saves, and a stopped run carried on from its folder ending bit for bit as
// an unbroken one. Run under ThreadSanitizer (make test-tsan: "TrainingRun").
#include "brain/training_run.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "brain/torso.h"
#include "brain/train_files.h"
#include "brain/train_run.h"
#include "brain_fixtures.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "scratch_dir.h"

namespace evo {
namespace {

using namespace std::chrono_literals;

// The darter with a brain called "follow": a new brain of that name replaces it.
Creature trained_darter() { return load_creature(test::asset("creatures/darter-follow.creature.json")); }

Path straight() { return make_path({{0, 0, 0}, {3, 0, 0}}, "test", "straight-3m"); }

TrainSettings tiny(int population, int generations, int steps) {
  TrainSettings s;
  s.population = population;
  s.generations = generations;
  s.steps = steps;
  return s;
}

// The command line's run (brain/train_run.h) of `s` for `c` on `path` into `dir`, in the
// foreground, on one thread.
void foreground_run(const TrainSettings& s, const Creature& c, const Path& path, const std::string& dir) {
  const BodyPlan plan = expand(c.genome);
  const FollowCourse course = make_course(plan, probe_creature(plan, creature_sim(c)), path);
  TrainSettings in_water = s;
  in_water.follow.sim = creature_sim(c);
  TrainState st = start_training(in_water, course.dof);
  TrainRunOptions o;
  o.out_dir = dir;
  o.trained_on = path.name;
  o.threads = 1;
  o.show_progress = false;
  run_training(st, course, c, o);
}

void expect_same_files(const std::string& a, const std::string& b) {
  for (const char* f : {"checkpoint.json", "generations.csv", "best.creature.json"})
    EXPECT_EQ(read_file(a + "/" + f), read_file(b + "/" + f)) << f;
}

template <class Pred>
bool wait_for(Pred p) {
  const auto end = std::chrono::steady_clock::now() + 120s;
  while (!p()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Choosing the brain to save at the end counts through the host's hook too (every elite on
// every validation path), and a stop there ends the run with the last generation's best.
TEST(TrainingRun, TheChoiceOfTheBrainToSaveCountsThroughTheHookAndAStopEndsIt) {
  const Creature c = trained_darter();
  const BodyPlan plan = expand(c.genome);
  const FollowCourse course = make_course(plan, probe_creature(plan, creature_sim(c)), straight());
  TrainSettings s = tiny(10, 1, 150);
  s.follow.sim = creature_sim(c);
  s.curriculum.paths = 1;
  s.curriculum.length_bl = 3.0;
  s.validation_paths = 3;
  std::vector<std::pair<size_t, size_t>> counts;
  TrainRunOptions o;
  o.threads = 1;
  o.show_progress = false;
  o.on_evaluated = [&](size_t done, size_t total) { counts.emplace_back(done, total); };
  TrainState st = start_training(s, course.dof);
  run_training(st, course, c, o);
  ASSERT_GE(st.champion, 0);
  ASSERT_GE(counts.size(), 6u);
  for (size_t i = 0; i < 6; ++i)  // the choice's: 3 paths x 2 elites, after the generation's 10
    EXPECT_EQ(counts[counts.size() - 6 + i], std::make_pair(i + 1, size_t(6)));

  TrainState stopped = start_training(s, course.dof);
  o.on_evaluated = [](size_t, size_t total) {
    if (total == 6) throw RunCancelled{};
  };
  EXPECT_THROW(run_training(stopped, course, c, o), RunCancelled);
  EXPECT_TRUE(stopped.finished());
  EXPECT_EQ(stopped.champion, -1);
  EXPECT_EQ(stopped.saved().weights, stopped.best().weights);
}

TEST(TrainingRun, WritesTheCommandLinesFilesAndPublishesTheBrainItSaves) {
  const test::ScratchDir background("tr_bg"), foreground("tr_fg");
  const Creature darter = trained_darter();
  ASSERT_EQ(darter.brains.size(), 1u);
  const TrainSettings s = tiny(6, 3, 200);
  TrainingJob job = new_training_job(s, darter, straight());
  job.out_dir = background.str();
  job.threads = 2;
  EXPECT_EQ(job.trained_on, "straight-3m");
  TrainingRun run(std::move(job));
  EXPECT_EQ(run.status(), RunStatus::Idle);
  run.start();
  // Read while it runs, for TSan to see the reader and the workers race.
  while (run.status() == RunStatus::Running) {
    if (auto snap = run.snapshot()) {
      EXPECT_EQ(snap->history.size(), size_t(snap->generation + 1));
    }
    (void)run.progress();
  }
  run.wait();
  ASSERT_EQ(run.status(), RunStatus::Finished) << run.progress().error;
  foreground_run(s, darter, straight(), foreground.str());
  expect_same_files(background.str(), foreground.str());

  const auto snap = run.snapshot();
  ASSERT_TRUE(snap);
  EXPECT_EQ(snap->generation, 2);
  EXPECT_EQ(snap->history.size(), 3u);
  EXPECT_EQ(snap->brain.weights.size(), NetworkShape({snap->dof, snap->hidden}).weight_count());
  // The brain published is the one saved, under the name given, in place of the old one.
  const Creature saved = load_creature(background.file("best.creature.json"));
  ASSERT_EQ(saved.brains.size(), 1u);
  EXPECT_EQ(saved.brains[0].name, "follow");
  EXPECT_EQ(saved.brains[0].trained_on, "straight-3m");
  EXPECT_EQ(saved.brains[0].weights, snap->brain.weights);
  EXPECT_NE(saved.brains[0].weights, darter.brains[0].weights);
  EXPECT_EQ(snap->brain.fitness, snap->best_result.fitness);
  EXPECT_EQ(run.final_state().generation, 2);
}

TEST(TrainingRun, AStoppedRunCarriedOnFromItsFolderEndsAsAnUnbrokenRun) {
  const test::ScratchDir stopped("tr_stopped"), unbroken("tr_unbroken");
  const Creature darter = trained_darter();
  const TrainSettings s = tiny(6, 4, 200);
  TrainingJob job = new_training_job(s, darter, straight());
  job.out_dir = stopped.str();
  job.threads = 2;
  int done = 0;
  {
    TrainingRun run(std::move(job));
    run.start();
    ASSERT_TRUE(wait_for([&] { return run.snapshot() != nullptr; }));
    run.pause();
    EXPECT_EQ(run.status(), RunStatus::Paused);
    run.stop();
    run.wait();
    EXPECT_EQ(run.status(), RunStatus::Stopped);
    const TrainState st = run.final_state();
    done = st.generation + 1;
    ASSERT_LT(done, 4);  // else there is nothing to carry on
    EXPECT_EQ(st.generation, run.snapshot()->generation);
    // The files are the last completed generation's.
    EXPECT_EQ(load_train_checkpoint(stopped.file("checkpoint.json"), nullptr).generation, st.generation);
  }

  TrainingJob more = continue_training_job(stopped.str(), 4, straight());
  EXPECT_EQ(more.state.generation + 1, done);
  EXPECT_EQ(more.brain_name, "follow");
  EXPECT_EQ(more.trained_on, "straight-3m");
  EXPECT_EQ(more.out_dir, stopped.str());
  more.threads = 1;
  TrainingRun run(std::move(more));
  EXPECT_EQ(run.progress().first_generation, done);
  run.start();
  run.wait();
  ASSERT_EQ(run.status(), RunStatus::Finished) << run.progress().error;
  EXPECT_EQ(run.snapshot()->generation, 3);

  foreground_run(s, darter, straight(), unbroken.str());
  expect_same_files(stopped.str(), unbroken.str());
  EXPECT_EQ(brain_population_hash(run.final_state().population),
            brain_population_hash(load_train_checkpoint(unbroken.file("checkpoint.json"), nullptr).population));
}

TEST(TrainingRun, CarryingOnRefusesAFinishedRunAnotherPathAndAFolderWithoutTheRun) {
  const test::ScratchDir dir("tr_refuse");
  const Creature darter = trained_darter();
  foreground_run(tiny(4, 1, 100), darter, straight(), dir.str());
  const Path other = make_path({{0, 0, 0}, {2, 1, 0}}, "test", "other");

  try {
    continue_training_job(dir.str(), 1, straight());
    FAIL() << "a finished run carried on";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.json: generation: 1 generations already done"), std::string::npos)
        << e.what();
  }
  {
    // On another path than it was trained on: a one-line error naming the checkpoint.
    TrainingRun run(continue_training_job(dir.str(), 2, other));
    run.start();
    run.wait();
    EXPECT_EQ(run.status(), RunStatus::Failed);
    EXPECT_NE(run.progress().error.find("checkpoint.json: course_hash: "), std::string::npos) << run.progress().error;
  }
  {
    // The path saved with the run wins over the one given.
    save_path(dir.file(kTrainingPathFile), straight());
    TrainingRun run(continue_training_job(dir.str(), 2, other));
    run.start();
    run.wait();
    EXPECT_EQ(run.status(), RunStatus::Finished) << run.progress().error;
    EXPECT_EQ(run.final_state().generation, 1);
  }
  EXPECT_THROW(continue_training_job(dir.file("no-such-run"), 2, straight()), InputError);
  // A best.creature.json that holds none of the run's brains: which brain to train is unknown.
  save_creature(dir.file("best.creature.json"), darter);
  try {
    continue_training_job(dir.str(), 3, straight());
    FAIL() << "carried on without its brain";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("best.creature.json: brains: "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evo
