#include "evolve/evolution_run.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "evolve/checkpoint.h"
#include "evolve/evolve_run.h"
#include "evolve_fixtures.h"
#include "scratch_dir.h"

namespace evo {
namespace {

using namespace std::chrono_literals;

// A snapshot is whole: one generation, its ranks a permutation of the kept individuals.
void expect_consistent(const EvolutionSnapshot& s, int n) {
  if (s.generation < 0) {
    EXPECT_TRUE(s.population.empty());
    return;
  }
  ASSERT_EQ(s.population.size(), size_t(n));
  ASSERT_EQ(s.rank.size(), size_t(n));
  EXPECT_EQ(s.history.size(), size_t(s.generation + 1));
  EXPECT_EQ(s.history.back().generation, s.generation);
  std::set<int> ranks;
  for (size_t i = 0; i < s.population.size(); ++i) {
    EXPECT_TRUE(s.population[i].evaluated);
    if (s.population[i].removed) {
      EXPECT_EQ(s.rank[i], -1);
    } else {
      ranks.insert(s.rank[i]);
      for (size_t j = 0; j < s.population.size(); ++j)
        if (!s.population[j].removed && s.rank[j] < s.rank[i]) {
          EXPECT_GE(s.population[j].fitness(), s.population[i].fitness());
        }
    }
  }
  EXPECT_EQ(ranks.size(), size_t(n - std::count_if(s.population.begin(), s.population.end(),
                                                   [](const Individual& i) { return i.removed; })));
  if (!ranks.empty()) {
    EXPECT_EQ(*ranks.begin(), 0);
    EXPECT_EQ(*ranks.rbegin(), int(ranks.size()) - 1);
  }
}

template <class Pred>
bool wait_for(Pred p, std::chrono::milliseconds limit = 60000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!p()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

TEST(BackgroundEvolution, SnapshotsPauseResumeKeepAndRemove) {
  const int n = 12;
  EvolutionRun run(small_settings(n, 6, 120), 2);
  EXPECT_EQ(run.status(), RunStatus::Idle);
  run.start();
  // Read snapshots while it runs (the reader here, the worker and the pool threads race
  // freely for TSan to see).
  ASSERT_TRUE(wait_for([&] {
    auto s = run.snapshot();
    expect_consistent(*s, n);
    (void)run.progress();
    return s->generation >= 1;
  }));

  run.pause();
  EXPECT_EQ(run.status(), RunStatus::Paused);
  // Held: after in-flight evaluations finish, nothing more completes.
  std::this_thread::sleep_for(300ms);
  const int held = run.snapshot()->generation;
  ASSERT_LE(held, 3);  // so the removal below has a generation left to take effect
  const size_t held_evals = run.progress().evaluated;
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(run.snapshot()->generation, held);
  EXPECT_EQ(run.progress().evaluated, held_evals);

  // Keep the worst, discard the best, of the generation on screen.
  auto s = run.snapshot();
  expect_consistent(*s, n);
  uint64_t worst = 0, best = 0;
  for (size_t i = 0; i < s->population.size(); ++i) {
    if (s->rank[i] == 0) best = s->population[i].id;
    if (s->rank[i] == n - 1) worst = s->population[i].id;
  }
  EXPECT_TRUE(run.keep(worst));
  EXPECT_TRUE(run.remove(best));
  EXPECT_FALSE(run.remove(0xdeadbeefull));  // no such individual
  // The requests show at once.
  auto shown = run.snapshot();
  for (const Individual& i : shown->population) {
    if (i.id == worst) {
      EXPECT_TRUE(i.pinned);
    }
    if (i.id == best) {
      EXPECT_TRUE(i.removed);
    }
  }
  expect_consistent(*shown, n);

  run.resume();
  EXPECT_EQ(run.status(), RunStatus::Running);
  run.wait();
  EXPECT_EQ(run.status(), RunStatus::Finished);
  const auto last = run.snapshot();
  EXPECT_EQ(last->generation, 5);
  expect_consistent(*last, n);
  bool kept = false;
  for (const Individual& i : last->population) {
    EXPECT_NE(i.id, best);  // discarded: replaced at the next generation
    if (i.id == worst) kept = i.pinned;
  }
  EXPECT_TRUE(kept);  // pinned: survives every generation
  const EvolutionState st = run.final_state();
  EXPECT_EQ(st.generation, 5);
  EXPECT_EQ(population_hash(st.population), population_hash(last->population));
}

TEST(BackgroundEvolution, StopAbandonsTheGenerationUnderWay) {
  test::ScratchDir dir("bg");
  EvolutionRun run(small_settings(12, 1000, 120), 2, dir.str());
  run.start();
  ASSERT_TRUE(wait_for([&] { return run.snapshot()->generation >= 0; }));
  run.stop();
  run.wait();
  EXPECT_EQ(run.status(), RunStatus::Stopped);
  const EvolutionState st = run.final_state();
  EXPECT_LT(st.generation, 999);
  EXPECT_EQ(st.generation, run.snapshot()->generation);
  // The checkpoint on disk is the last completed generation: resuming continues from it.
  const EvolutionState saved = load_checkpoint(dir.str() + "/checkpoint.json");
  EXPECT_EQ(saved.generation, st.generation);
  EXPECT_EQ(population_hash(saved.population), population_hash(st.population));
}

TEST(BackgroundEvolution, AKeepJustBeforeAStopIsInTheFinalStateAndTheSavedRun) {
  test::ScratchDir dir("bg_keep");
  EvolutionRun run(small_settings(12, 1000, 120), 2, dir.str());
  run.start();
  ASSERT_TRUE(wait_for([&] { return run.snapshot()->generation >= 0; }));
  const auto snap = run.snapshot();
  const uint64_t id =
      snap->population[size_t(std::find(snap->rank.begin(), snap->rank.end(), 11) - snap->rank.begin())].id;
  ASSERT_TRUE(run.keep(id));  // the worst, so no elite copy carries the pin by chance
  run.stop();
  run.wait();
  auto pinned = [&](const EvolutionState& st) {
    return std::any_of(st.population.begin(), st.population.end(),
                       [&](const Individual& i) { return i.id == id && i.pinned; });
  };
  const EvolutionState st = run.final_state();
  EXPECT_TRUE(pinned(st));
  const EvolutionState saved = load_checkpoint(dir.str() + "/checkpoint.json");
  EXPECT_TRUE(pinned(saved));
  EXPECT_EQ(saved.generation, st.generation);
}

TEST(BackgroundEvolution, SnapshotsNameTheRunsWater) {
  EvolutionSettings s = small_settings(12, 1, 60);
  s.trial.sim.drag_model = DragModel::OpenEnds;
  EvolutionRun run(s, 2);
  EXPECT_EQ(run.snapshot()->drag, DragModel::OpenEnds);  // before the first generation too
  run.start();
  run.wait();
  EXPECT_EQ(run.snapshot()->generation, 0);
  EXPECT_EQ(run.snapshot()->drag, DragModel::OpenEnds);
}

TEST(BackgroundEvolution, StopWhilePausedAndBeforeStart) {
  {
    EvolutionRun run(small_settings(12, 50, 120), 2);
    run.start();
    run.pause();
    run.stop();
    run.wait();
    EXPECT_EQ(run.status(), RunStatus::Stopped);
  }
  {
    EvolutionRun run(small_settings(12, 2, 50), 1);
    run.stop();
    run.wait();
    EXPECT_EQ(run.status(), RunStatus::Stopped);
    run.start();  // too late: nothing runs
    EXPECT_EQ(run.status(), RunStatus::Stopped);
  }
  // Destroyed while running: the destructor stops and joins.
  EvolutionRun run(small_settings(12, 50, 120), 2);
  run.start();
  std::this_thread::sleep_for(20ms);
}

TEST(BackgroundEvolution, APauseStopsTheRunClockAndAResumedRunCountsFromItsStart) {
  EvolutionRun run(small_settings(12, 1000, 120), 1);
  run.start();
  ASSERT_TRUE(wait_for([&] { return run.snapshot()->generation >= 0; }));
  run.pause();
  const RunProgress a = run.progress();
  EXPECT_GT(a.running_seconds, 0.0);
  EXPECT_EQ(a.first_generation, 0);
  std::this_thread::sleep_for(30ms);
  EXPECT_EQ(run.progress().running_seconds, a.running_seconds);
  run.resume();
  run.stop();
  run.wait();

  EvolutionState st = run.final_state();
  const int done = st.generation + 1;
  EvolutionRun resumed(std::move(st), 1);
  EXPECT_EQ(resumed.progress().first_generation, done);
  EXPECT_EQ(resumed.progress().running_seconds, 0.0);  // not started
}

TEST(BackgroundEvolution, SameResultAsTheForegroundLoop) {
  const EvolutionSettings s = small_settings(12, 3, 100);
  EvolutionRun run(s, 2);
  run.start();
  run.wait();
  ThreadEvaluator ev(1);
  EvolutionState st = start_evolution(s);
  while (!st.finished()) run_generation(st, ev);
  EXPECT_EQ(population_hash(run.final_state().population), population_hash(st.population));
}

// The sandbox's run and `evoquarium evolve` run one loop (evolve/evolve_run.h): the same
// files for the same settings, but for the wall-clock fields of the statistics.
TEST(BackgroundEvolution, WritesTheFilesOfTheCommandLinesLoop) {
  test::ScratchDir background("bg_files"), foreground("fg_files");
  const EvolutionSettings s = small_settings(12, 3, 100);
  EvolutionRun run(s, 2, background.str());
  run.start();
  run.wait();
  ASSERT_EQ(run.status(), RunStatus::Finished);
  EvolutionState st = start_evolution(s);
  ThreadEvaluator ev(1);
  EvolveRunOptions o;
  o.out_dir = foreground.str();
  o.show_progress = false;
  int saved = 0;
  o.on_saved = [&](const EvolutionState& now) { EXPECT_EQ(now.generation, saved++); };
  run_evolution(st, ev, o);
  EXPECT_EQ(saved, 3);
  EXPECT_EQ(read_file(background.file("best.creature.json")), read_file(foreground.file("best.creature.json")));
  const EvolutionState a = load_checkpoint(background.file("checkpoint.json"));
  const EvolutionState b = load_checkpoint(foreground.file("checkpoint.json"));
  EXPECT_EQ(a.generation, 2);
  EXPECT_EQ(b.generation, 2);
  EXPECT_EQ(population_hash(a.population), population_hash(b.population));
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t g = 0; g < a.history.size(); ++g) {
    EXPECT_EQ(a.history[g].best, b.history[g].best);
    EXPECT_EQ(a.history[g].evaluations, b.history[g].evaluations);
  }
  // A host's proceed() saying no ends the run before the next generation.
  EvolutionState held = start_evolution(s);
  EvolveRunOptions stop_after_one;
  stop_after_one.show_progress = false;
  stop_after_one.proceed = [&] { return held.generation < 0; };
  run_evolution(held, ev, stop_after_one);
  EXPECT_EQ(held.generation, 0);
}

}  // namespace
}  // namespace evo
