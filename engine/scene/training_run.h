#pragma once
// Stage-2 training on a background thread, for the sandbox (the stage-2 counterpart of
// evolve/evolution_run.h): the GUI starts it, reads immutable snapshots after each generation,
// pauses, resumes or stops it, and never waits for it.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "brain/path.h"
#include "brain/trainer.h"
#include "evolve/evolution_run.h"
#include "sim/body_plan.h"

namespace evo {

struct TrainingSnapshot {
  int generation = -1;                      // last completed generation
  int generations = 0;
  int dof = 0, hidden = 0;
  std::vector<double> best_weights;         // of the last completed generation
  FollowResult best_result;
  std::vector<TrainGenerationStats> history;
  double body_length = 1.0;
};

class TrainingRun {
 public:
  // `plan` in its rest pose; the course (probe and placement) is made on the worker.
  TrainingRun(const TrainSettings& settings, const BodyPlan& plan, const Path& path, int threads = 1);
  ~TrainingRun();  // stops and joins
  TrainingRun(const TrainingRun&) = delete;
  TrainingRun& operator=(const TrainingRun&) = delete;

  void start();
  void pause();
  void resume();
  void stop();   // abandons the generation under way; the last snapshot stays
  void wait();

  std::shared_ptr<const TrainingSnapshot> snapshot() const;
  RunStatus status() const;
  RunProgress progress() const;

 private:
  struct Cancelled {};
  void worker();
  void on_evaluated(size_t done, size_t total);

  TrainSettings settings_;
  BodyPlan plan_;
  Path path_;
  int threads_;
  std::thread thread_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::shared_ptr<const TrainingSnapshot> snapshot_;
  TimedStatus status_;
  bool started_ = false, pause_requested_ = false, stop_requested_ = false;
  int generation_ = 0;
  size_t evaluated_ = 0, to_evaluate_ = 0;
  std::string error_;
};

}  // namespace evo
