// The background-run core on its own, with a worker that simulates nothing: the test holds
// each evaluation behind a gate, so it knows where the worker is when it pauses or stops.
// Run under ThreadSanitizer (make test-tsan: "Background").
#include "core/background_run.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <semaphore>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace evo {
namespace {

using namespace std::chrono_literals;

struct Snapshot {
  int generation = -1;
  std::vector<int> values;  // every value is the generation: a torn snapshot would mix them
};

template <class Pred>
bool wait_for(Pred p) {
  const auto end = std::chrono::steady_clock::now() + 60s;
  while (!p()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// A host as EvolutionRun and TrainingRun are: `generations` of `per_generation` evaluations,
// each let through by the test (gate), a snapshot published after each generation.
class GatedRun {
 public:
  GatedRun(int generations, size_t per_generation) : generations_(generations), per_generation_(per_generation) {}
  ~GatedRun() {
    gate.release(1000);  // whatever it waits for, it gets: then it can see the stop
    run.join();
  }

  void start() {
    run.start([this] {
      try {
        for (int g = 0; g < generations_; ++g) {
          if (!run.proceed()) break;
          for (size_t i = 0; i < per_generation_; ++i) {
            gate.acquire();
            run.evaluated(i + 1, per_generation_);
            passed.fetch_add(1);
          }
          auto s = std::make_shared<Snapshot>();
          s->generation = g;
          s->values.assign(size_t(g % 17) + 1, g);
          run.publish(std::move(s), g);
        }
        run.end(run.stop_requested() ? RunStatus::Stopped : RunStatus::Finished);
      } catch (const RunCancelled&) {
        run.end(RunStatus::Stopped);
      }
    });
  }

  BackgroundRun<Snapshot> run;
  std::counting_semaphore<4096> gate{0};
  std::atomic<int> passed{0};  // evaluations the worker got past

 private:
  int generations_;
  size_t per_generation_;
};

TEST(BackgroundRun, APauseHoldsTheWorkerWithinOneEvaluationAndResumeGoesOn) {
  GatedRun r(3, 4);
  EXPECT_EQ(r.run.status(), RunStatus::Idle);
  EXPECT_FALSE(r.run.snapshot());
  r.start();
  EXPECT_EQ(r.run.status(), RunStatus::Running);
  r.gate.release(5);  // generation 0 and one evaluation of generation 1
  ASSERT_TRUE(wait_for([&] { return r.passed.load() == 5; }));
  ASSERT_TRUE(r.run.snapshot());
  EXPECT_EQ(r.run.snapshot()->generation, 0);
  EXPECT_EQ(r.run.progress().generation, 1);
  EXPECT_EQ(r.run.progress().evaluated, 1u);

  r.run.pause();
  EXPECT_EQ(r.run.status(), RunStatus::Paused);
  r.gate.release(1);  // the evaluation under way finishes, and the worker is held in it
  ASSERT_TRUE(wait_for([&] { return r.run.progress().evaluated == 2; }));
  const double ran = r.run.progress().running_seconds;
  EXPECT_GT(ran, 0.0);
  r.gate.release(6);  // the rest of the run, which must wait for the resume
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(r.passed.load(), 5);
  EXPECT_EQ(r.run.progress().evaluated, 2u);
  EXPECT_EQ(r.run.snapshot()->generation, 0);
  EXPECT_EQ(r.run.progress().running_seconds, ran);  // the run clock stops while paused

  r.run.resume();
  r.run.wait();
  EXPECT_EQ(r.run.status(), RunStatus::Finished);
  EXPECT_EQ(r.passed.load(), 12);
  EXPECT_EQ(r.run.snapshot()->generation, 2);
  const RunProgress p = r.run.progress();
  EXPECT_EQ(p.generation, 3);
  EXPECT_EQ(p.evaluated, 0u);
  EXPECT_EQ(remaining_seconds(p, 3), 0.0);
  EXPECT_GE(p.running_seconds, ran);
}

TEST(BackgroundRun, StopAbandonsTheEvaluationsUnderWayAndKeepsTheLastSnapshot) {
  GatedRun r(100, 4);
  r.start();
  r.gate.release(6);
  ASSERT_TRUE(wait_for([&] { return r.passed.load() == 6; }));
  r.run.stop();
  r.gate.release(1);  // the next evaluation ends and sees the stop
  r.run.wait();
  EXPECT_EQ(r.run.status(), RunStatus::Stopped);
  EXPECT_EQ(r.passed.load(), 6);  // generation 1 abandoned
  EXPECT_EQ(r.run.snapshot()->generation, 0);
  r.run.stop();  // idempotent
  EXPECT_EQ(r.run.status(), RunStatus::Stopped);
}

TEST(BackgroundRun, StopEndsAPausedRunWhereverItIsHeld) {
  {
    // Held inside an evaluation.
    GatedRun r(100, 4);
    r.start();
    r.gate.release(1);
    ASSERT_TRUE(wait_for([&] { return r.passed.load() == 1; }));
    r.run.pause();
    r.gate.release(1);
    ASSERT_TRUE(wait_for([&] { return r.run.progress().evaluated == 2; }));
    r.run.stop();
    r.run.wait();
    EXPECT_EQ(r.run.status(), RunStatus::Stopped);
    EXPECT_EQ(r.passed.load(), 1);
    EXPECT_FALSE(r.run.snapshot());
  }
  {
    // Paused before it started: held before its first generation.
    GatedRun r(100, 4);
    r.run.pause();
    r.start();
    EXPECT_EQ(r.run.status(), RunStatus::Paused);
    EXPECT_EQ(r.run.progress().running_seconds, 0.0);
    r.run.stop();
    r.run.wait();
    EXPECT_EQ(r.run.status(), RunStatus::Stopped);
    EXPECT_EQ(r.passed.load(), 0);
  }
}

TEST(BackgroundRun, StoppedBeforeItStartsItNeverRuns) {
  GatedRun r(3, 1);
  r.run.stop();
  EXPECT_EQ(r.run.status(), RunStatus::Stopped);
  EXPECT_TRUE(r.run.ended());
  r.run.wait();  // returns at once
  r.start();     // too late: no worker
  r.gate.release(3);
  r.run.join();
  EXPECT_EQ(r.run.status(), RunStatus::Stopped);
  EXPECT_EQ(r.passed.load(), 0);
}

TEST(BackgroundRun, SnapshotsAreHandedOverWholeAndStayValidWhileTheWorkerPublishes) {
  const int generations = 400;
  GatedRun r(generations, 1);
  r.start();
  r.gate.release(generations);
  std::shared_ptr<const Snapshot> kept;
  int last = -1;
  while (r.run.status() == RunStatus::Running) {
    const std::shared_ptr<const Snapshot> s = r.run.snapshot();
    if (!s) continue;
    ASSERT_GE(s->generation, last);  // never goes back
    last = s->generation;
    ASSERT_EQ(s->values.size(), size_t(s->generation % 17) + 1);
    for (int v : s->values) ASSERT_EQ(v, s->generation);
    if (!kept) kept = s;
  }
  r.run.wait();
  EXPECT_EQ(r.run.status(), RunStatus::Finished);
  EXPECT_EQ(r.run.snapshot()->generation, generations - 1);
  // A snapshot the reader held on to is unchanged by all that was published since.
  if (kept) {
    for (int v : kept->values) EXPECT_EQ(v, kept->generation);
  }
}

TEST(BackgroundRun, ARunCarriedOnCountsFromItsFirstGenerationAndAFailureSaysWhy) {
  BackgroundRun<Snapshot> run(nullptr, 6);
  RunProgress p = run.progress();
  EXPECT_EQ(p.generation, 6);
  EXPECT_EQ(p.first_generation, 6);
  run.start([&] {
    run.evaluated(3, 8);
    run.completed(6);
    run.end(RunStatus::Failed, "run.json: population: too small");
  });
  run.wait();
  p = run.progress();
  EXPECT_EQ(p.status, RunStatus::Failed);
  EXPECT_EQ(p.error, "run.json: population: too small");
  EXPECT_EQ(p.generation, 7);
  EXPECT_EQ(p.evaluated, 0u);
  EXPECT_EQ(p.first_generation, 6);
  EXPECT_STREQ(run_status_name(p.status), "failed");
}

TEST(RunProgress, TimeLeftIsThePaceSoFarTimesWhatRemains) {
  RunProgress p;
  p.status = RunStatus::Running;
  p.running_seconds = 30.0;
  p.generation = 2;  // two done, the third half made
  p.evaluated = 50;
  p.to_evaluate = 100;
  EXPECT_DOUBLE_EQ(remaining_seconds(p, 10), 7.5 * 30.0 / 2.5);
  // Resumed after generation 6: the six were not made at this run's pace.
  p.first_generation = 6;
  p.generation = 8;
  p.evaluated = 0;
  EXPECT_DOUBLE_EQ(remaining_seconds(p, 10), 2.0 * 30.0 / 2.0);
  p.generation = 6;  // nothing made yet: unknown
  EXPECT_LT(remaining_seconds(p, 10), 0.0);
  p.status = RunStatus::Finished;
  EXPECT_EQ(remaining_seconds(p, 10), 0.0);
}

}  // namespace
}  // namespace evo
