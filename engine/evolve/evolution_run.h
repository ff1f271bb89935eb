#pragma once
// Stage-1 evolution on a background thread, for the sandbox: the GUI starts a run, reads a
// consistent snapshot whenever it draws, and steers it (pause, resume, stop, discard or keep
// individuals) without touching the running state. The worker owns the EvolutionState;
// the GUI only ever sees immutable snapshots published after each generation, and its
// requests are queued and applied between generations. No data is shared unguarded.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/run_clock.h"
#include "evolve/evolution.h"

namespace evo {

enum class RunStatus : uint8_t { Idle, Running, Paused, Stopped, Finished, Failed };
const char* run_status_name(RunStatus s);

// What the GUI draws: one completed generation, immutable once published.
struct EvolutionSnapshot {
  int generation = -1;                  // last completed generation
  int generations = 0;                  // the target
  std::vector<Individual> population;   // that generation, in slot order
  std::vector<int> rank;                // rank[i] of population[i]: 0 = best; -1 = removed
  std::vector<GenerationStats> history;
  // The run's physics and water (settings.trial.sim): its creatures swim in them wherever shown.
  Physics physics = Physics::Muscle;
  DragModel drag = DragModel::Water;
};

// Fills s.rank from s.population (selection's order; removed individuals get -1).
void rank_snapshot(EvolutionSnapshot& s);

// Progress inside the generation under way (changes with every evaluation).
struct RunProgress {
  RunStatus status = RunStatus::Idle;
  int generation = 0;        // the generation being made
  size_t evaluated = 0, to_evaluate = 0;
  std::string error;         // set when status is Failed
  // For the time left: seconds spent running (pauses excluded), and the generations already
  // done when the run started (a resumed run), which were not made at this run's pace.
  double running_seconds = 0.0;
  int first_generation = 0;
};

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

// Estimated seconds until `generations` are done, at the pace of this run so far; negative
// (unknown) before the run has made progress, 0 once finished.
double remaining_seconds(const RunProgress& p, int generations);

class EvolutionRun {
 public:
  // A new run, or the continuation of a saved state (load_checkpoint). If `out_dir` is not
  // empty, write_generation_files() runs after every generation.
  EvolutionRun(EvolutionState state, int threads = 0, std::string out_dir = {});
  explicit EvolutionRun(const EvolutionSettings& settings, int threads = 0, std::string out_dir = {})
      : EvolutionRun(start_evolution(settings), threads, std::move(out_dir)) {}
  ~EvolutionRun();  // stops and joins
  EvolutionRun(const EvolutionRun&) = delete;
  EvolutionRun& operator=(const EvolutionRun&) = delete;

  void start();   // starts the worker (once)
  // Pause holds the run after the evaluations under way finish (within one simulation, not
  // one generation); resume continues it.
  void pause();
  void resume();
  // Stop abandons the generation under way (the state stays at the last completed one, as
  // the checkpoint) and ends the worker. Idempotent.
  void stop();
  void wait();    // until the worker has ended (finished, stopped or failed)

  // Requests for individuals of the current population, by id; applied before the next
  // generation is made. remove(): not a parent, not kept, replaced by a new individual.
  // keep(): pinned (an elite every generation, never mutated) or unpinned. Return false if
  // no current individual has that id.
  bool remove(uint64_t id);
  bool keep(uint64_t id, bool pinned = true);

  std::shared_ptr<const EvolutionSnapshot> snapshot() const;
  RunStatus status() const;
  RunProgress progress() const;
  // The full state after the worker ended (for saving); empty before.
  EvolutionState final_state() const;

 private:
  struct Request { uint64_t id; enum { Remove, Keep, Unkeep } what; };
  void worker();
  void publish();
  // Applies queued requests to state_.population; `previous` (the generation the requests
  // were made on, when a new one has been made since) lets a kept creature be brought back.
  void apply_requests(const std::vector<Individual>* previous);
  bool request(const Request& r);
  static void apply_request(const Request& r, std::vector<Individual>& pop);
  void on_evaluated(size_t done, size_t total);  // progress, pause point, cancel point
  void set_status(RunStatus s, std::string error = {});
  bool wait_while_paused();  // false if stopped

  EvolutionState state_;  // worker-only while running
  int threads_;
  std::string out_dir_;
  std::thread thread_;

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable changed_;
  std::shared_ptr<const EvolutionSnapshot> snapshot_;
  std::vector<Request> requests_;
  TimedStatus status_;
  bool started_ = false, pause_requested_ = false, stop_requested_ = false, ended_ = false;
  size_t evaluated_ = 0, to_evaluate_ = 0;
  std::string error_;
  int first_generation_ = 0;
};

}  // namespace evo
