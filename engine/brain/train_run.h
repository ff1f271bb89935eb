#pragma once
// A whole stage-2 training run: generations on a thread pool until the state is finished,
// the run files (brain/train_files.h) rewritten after every generation, and a progress bar.
// Interrupting it at any point leaves the files of the last completed generation; resuming
// from them ends exactly where an unbroken run would. Both hosts run it: `evoquarium train`
// in the foreground, the sandbox's TrainingRun (brain/training_run.h) on a background thread
// through the hooks, so the two write the same files and save the same brain.
#include <cstdio>
#include <functional>
#include <string>

#include "brain/brain_evaluator.h"
#include "brain/train_files.h"
#include "brain/trainer.h"
#include "genome/creature.h"

namespace evo {

struct TrainRunOptions {
  std::string out_dir;  // empty: no files
  std::string brain_name = "follow";
  std::string trained_on;               // recorded in the brain (the path's file name)
  int threads = 0;                      // 0: every core
  BrainEvaluator* evaluator = nullptr;  // evaluates the generations if set (then `threads` is unused)
  bool show_progress = true;
  std::FILE* progress_out = stderr;

  // For a host that steers and watches the run (each may be empty).
  std::function<bool()> proceed;  // before each generation: false ends the run there
  // After each evaluation, also those choosing the brain to save at the end; throwing abandons
  // the generation (or the choice).
  std::function<void(size_t, size_t)> on_evaluated;
  std::function<void(const TrainState&)> on_saved;  // after each generation's files (and the champion's)
};

// Runs `st` to the end on `course`; `base` is the creature the brain is added to (replacing
// a brain of the same name: docs/stage2.md, Training files). The files are written after
// every generation and once more at the end, so a resumed finished run leaves them whole.
// If a hook throws, `st` is the last completed generation and the files hold it.
void run_training(TrainState& st, const FollowCourse& course, const Creature& base, const TrainRunOptions& options);

}  // namespace evo
