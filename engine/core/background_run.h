#pragma once
// The core of a run on a background thread, shared by the sandbox's hosts of both stages
// (evolve/evolution_run.h, brain/training_run.h): the worker thread, its status and run
// clock, pause / resume / stop, the progress of the generation under way, and the hand-off of
// immutable snapshots from the worker to the reader. One core, so the two stages cannot
// drift apart in how they pause, stop or report (docs/decisions.md, Run hosts).
//
// The reader (the GUI) calls start, pause, resume, stop, status, progress, snapshot; the
// worker calls proceed between generations, evaluated after each evaluation, publish after
// each generation and end once. Every shared field is guarded by the core's mutex; the
// worker's own state is the host's and is read only after end().
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/run_clock.h"

namespace evo {

enum class RunStatus : uint8_t { Idle, Running, Paused, Stopped, Finished, Failed };
const char* run_status_name(RunStatus s);

// Progress inside the generation under way (changes with every evaluation).
struct RunProgress {
  RunStatus status = RunStatus::Idle;
  int generation = 0;  // the generation being made
  size_t evaluated = 0, to_evaluate = 0;
  std::string error;  // set when status is Failed
  // For the time left: seconds spent running (pauses excluded), and the generations already
  // done when the run started (a resumed run), which were not made at this run's pace.
  double running_seconds = 0.0;
  int first_generation = 0;
};

// Estimated seconds until `generations` are done, at the pace of this run so far; negative
// (unknown) before the run has made progress, 0 once finished.
double remaining_seconds(const RunProgress& p, int generations);

// A background run's status with the time it has spent Running (pauses excluded), which the
// time left divides by: one field, so the clock always follows the status.
class TimedStatus {
 public:
  RunStatus get() const { return status_; }
  void set(RunStatus s);
  double running_seconds() const;

 private:
  RunStatus status_ = RunStatus::Idle;
  RunClock clock_;
};

// Thrown by RunControl::evaluated() once the run is stopped: it unwinds the generation under
// way, whose evaluations are abandoned (the hosts' states stay at the last completed one).
struct RunCancelled {};

class RunControl {
 public:
  // `first_generation`: the generation the run makes first (0, or a checkpoint's next).
  explicit RunControl(int first_generation = 0) : first_generation_(first_generation), generation_(first_generation) {}
  ~RunControl() { join(); }
  RunControl(const RunControl&) = delete;
  RunControl& operator=(const RunControl&) = delete;

  // Reader side.
  // Starts `worker` on its own thread, once; Paused if pause() came first; nothing if stop()
  // came first.
  void start(std::function<void()> worker);
  // Pause holds the worker at its next proceed() or evaluated(): within one evaluation.
  void pause();
  void resume();
  // Stop ends the worker at its next proceed() or evaluated(), also while paused; before
  // start() it ends the run at once (Stopped). Idempotent.
  void stop();
  void wait();  // until the worker has ended (returns at once if it never started)
  void join();  // stop, then join the worker thread; the host's destructor calls it first
  RunStatus status() const;
  RunProgress progress() const;
  bool ended() const;

  // Worker side.
  // Between generations: waits while paused; false once stopped.
  bool proceed();
  // After each evaluation (done of total): records the progress, waits while paused, and
  // throws RunCancelled once stopped. Holding here stops a thread pool's other workers as
  // they finish their current evaluation.
  void evaluated(size_t done, size_t total);
  // The generation `generation` is complete: the next one is under way, nothing evaluated.
  void completed(int generation);
  bool stop_requested() const;
  // The worker's last word: Finished, Stopped or Failed (with its one-line error).
  void end(RunStatus final_status, std::string error = {});

 private:
  std::thread thread_;
  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable changed_;
  TimedStatus status_;
  bool started_ = false, pause_requested_ = false, stop_requested_ = false, ended_ = false;
  int first_generation_, generation_;
  size_t evaluated_ = 0, to_evaluate_ = 0;
  std::string error_;
};

// RunControl with the snapshot hand-off: the worker publishes immutable snapshots, the reader
// takes the latest whenever it draws and may keep it as long as it likes.
template <class Snapshot>
class BackgroundRun : public RunControl {
 public:
  explicit BackgroundRun(std::shared_ptr<const Snapshot> first = {}, int first_generation = 0)
      : RunControl(first_generation), snapshot_(std::move(first)) {}

  std::shared_ptr<const Snapshot> snapshot() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  // Replaces what readers see, the generation under way unchanged (an edit the reader made).
  void show(std::shared_ptr<const Snapshot> s) {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshot_ = std::move(s);
  }
  // Generation `generation` is complete and `s` shows it.
  void publish(std::shared_ptr<const Snapshot> s, int generation) {
    show(std::move(s));
    completed(generation);
  }

 private:
  mutable std::mutex snapshot_mutex_;
  std::shared_ptr<const Snapshot> snapshot_;
};

}  // namespace evo
