#pragma once
// Stage-2 training on a background thread, for the sandbox: the stage-2 twin of
// evolve/evolution_run.h, on the same core (core/background_run.h: status, run clock, pause,
// stop, snapshots). The worker runs brain/train_run.h's run_training, the loop `evoquarium
// train` runs, so a run started here writes the same files after every generation
// (checkpoint.json, generations.csv, best.creature.json) and saves the same brain, and one
// stopped here or by the command line carries on from its folder (continue_training_job).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brain/path.h"
#include "brain/trainer.h"
#include "core/background_run.h"
#include "genome/creature.h"

namespace evo {

// What the GUI draws: one completed generation, immutable once published.
struct TrainingSnapshot {
  int generation = -1;  // last completed generation
  int generations = 0;
  int dof = 0, hidden = 0;
  // The brain the run saves (best_brain_record: the champion, else the best of the
  // generation), named and described as in best.creature.json.
  BrainRecord brain;
  FollowResult best_result;  // that brain's result
  std::vector<TrainGenerationStats> history;
  double body_length = 1.0;
};

// A stage-2 run: what it trains, on what, and where it saves.
struct TrainingJob {
  TrainState state;     // start_training(settings, dof), or a checkpoint to carry on
  Creature creature;    // the body, swimming in its own physics and water; the brain is added to it
  Path path;            // the training path; with a curriculum, generation 0's first generated one instead
  std::string out_dir;  // empty: no files
  std::string brain_name = "follow";  // replaces a brain of that name (docs/stage2.md, Training files)
  std::string trained_on;             // recorded in the brain
  int threads = 1;
  // A carried-on checkpoint's course hash and file: on another creature or path the run fails
  // with "FILE: course_hash: ...".
  std::optional<uint64_t> course_hash;
  std::string checkpoint_file;
};

// A new run of `settings` for `creature` on `path` (unused with a curriculum): the creature's
// physics and water, hidden units as the settings say (0: brain/train_recipe.h's
// resolve_hidden_units), trained_on as `train` records it.
TrainingJob new_training_job(const TrainSettings& settings, const Creature& creature, const Path& path);

// The run saved in `dir` (checkpoint.json and best.creature.json, from the sandbox or `train
// --out`), to go on up to `generations` or its own target, whichever is more. The creature is
// best.creature.json's; the brain it trains is the one there whose weights are the
// checkpoint's (so its name and trained_on carry over); the path is dir/path.path.json if the
// sandbox saved one, else `path` (a curriculum generates its own). Throws InputError
// "FILE: FIELD: problem"; and "DIR: generation: N generations already done, ..." when there is
// nothing left to run.
TrainingJob continue_training_job(const std::string& dir, int generations, const std::optional<Path>& path);

// The file the sandbox saves a run's path in, next to the run's files.
inline constexpr const char* kTrainingPathFile = "path.path.json";

class TrainingRun {
 public:
  explicit TrainingRun(TrainingJob job);
  ~TrainingRun();  // stops and joins
  TrainingRun(const TrainingRun&) = delete;
  TrainingRun& operator=(const TrainingRun&) = delete;

  void start();
  // Pause holds the run within one evaluation; resume continues it.
  void pause();
  void resume();
  // Stop abandons the generation under way (the state, the files and the snapshot stay at
  // the last completed one) and ends the worker. Idempotent.
  void stop();
  void wait();  // until the worker has ended (finished, stopped or failed)

  std::shared_ptr<const TrainingSnapshot> snapshot() const;  // null before the first generation
  RunStatus status() const;
  RunProgress progress() const;
  const TrainingJob& job() const { return job_; }  // as given (its state is the one it started from)
  // The state after the worker ended; empty (generation -1, no population) before.
  TrainState final_state() const;

 private:
  void worker();

  const TrainingJob job_;
  TrainState state_;  // worker-only while running
  BackgroundRun<TrainingSnapshot> run_;
};

}  // namespace evo
