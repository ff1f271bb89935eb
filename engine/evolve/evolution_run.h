#pragma once
// Stage-1 evolution on a background thread, for the sandbox: the GUI starts a run, reads a
// consistent snapshot whenever it draws, and steers it (pause, resume, stop, discard or keep
// individuals) without touching the running state. The worker owns the EvolutionState;
// the GUI only ever sees immutable snapshots published after each generation, and its
// requests are queued and applied between generations. No data is shared unguarded. Status,
// pause, stop and the snapshot hand-off are core/background_run.h's, as for stage 2; the loop
// is evolve/evolve_run.h's, the one `evoquarium evolve` runs.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/background_run.h"
#include "evolve/evolution.h"

namespace evo {

// What the GUI draws: one completed generation, immutable once published.
struct EvolutionSnapshot {
  int generation = -1;                 // last completed generation
  int generations = 0;                 // the target
  std::vector<Individual> population;  // that generation, in slot order
  std::vector<int> rank;               // rank[i] of population[i]: 0 = best; -1 = removed
  std::vector<GenerationStats> history;
  // The run's physics and water (settings.trial.sim): its creatures swim in them wherever shown.
  Physics physics = Physics::Muscle;
  DragModel drag = DragModel::Reactive;
};

// Fills s.rank from s.population (selection's order; removed individuals get -1).
void rank_snapshot(EvolutionSnapshot& s);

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

  void start();  // starts the worker (once)
  // Pause holds the run after the evaluations under way finish (within one simulation, not
  // one generation); resume continues it.
  void pause();
  void resume();
  // Stop abandons the generation under way (the state stays at the last completed one, as
  // the checkpoint) and ends the worker. Idempotent.
  void stop();
  void wait();  // until the worker has ended (finished, stopped or failed)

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
  struct Request {
    uint64_t id;
    enum { Remove, Keep, Unkeep } what;
  };
  void worker();
  void publish();
  // Applies queued requests to state_.population; `previous` (the generation the requests
  // were made on, when a new one has been made since) lets a kept creature be brought back.
  void apply_requests(const std::vector<Individual>* previous);
  bool request(const Request& r);
  static void apply_request(const Request& r, std::vector<Individual>& pop);

  EvolutionState state_;              // worker-only while running
  std::vector<Individual> previous_;  // worker-only: the generation the latest requests were made on
  int threads_;
  std::string out_dir_;
  BackgroundRun<EvolutionSnapshot> run_;
  // Guards requests_, and makes a request's edit of the snapshot and a publish of the next
  // generation one step each (a request is never lost between them).
  mutable std::mutex requests_mutex_;
  std::vector<Request> requests_;
};

}  // namespace evo
