#pragma once
// A whole stage-2 training run: generations on a thread pool until the state is finished,
// the run files (brain/train_files.h) rewritten after every generation, and a progress bar.
// Interrupting it at any point leaves the files of the last completed generation; resuming
// from them ends exactly where an unbroken run would.
#include <cstdio>
#include <string>

#include "brain/brain_evaluator.h"
#include "brain/train_files.h"
#include "brain/trainer.h"
#include "genome/creature.h"

namespace evo {

struct TrainRunOptions {
  std::string out_dir;               // empty: no files
  std::string brain_name = "follow";
  std::string trained_on;            // recorded in the brain (the path's file name)
  int threads = 0;                   // 0: every core
  BrainEvaluator* evaluator = nullptr;  // evaluates the generations if set (then `threads` is unused)
  bool show_progress = true;
  std::FILE* progress_out = stderr;
};

// Runs `st` to the end on `course`; `base` is the creature the brain is added to.
void run_training(TrainState& st, const FollowCourse& course, const Creature& base, const TrainRunOptions& options);

}  // namespace evo
