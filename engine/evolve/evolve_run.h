#pragma once
// A whole stage-1 run: generations until the state is finished, the run files
// (evolve/checkpoint.h) rewritten after every generation, and a progress bar. Both hosts run
// it: `evoquarium evolve` in the foreground, the sandbox's EvolutionRun
// (evolve/evolution_run.h) on a background thread through the hooks, so the two cannot
// drift (docs/decisions.md, Run hosts). Interrupting it leaves the files of the last
// completed generation; resuming from them ends exactly where an unbroken run would.
#include <cstdio>
#include <functional>
#include <string>

#include "evolve/evolution.h"

namespace evo {

struct EvolveRunOptions {
  std::string out_dir;  // empty: no files
  bool show_progress = true;
  std::FILE* progress_out = stderr;

  // For a host that steers and watches the run (each may be empty).
  std::function<bool()> proceed;                        // before each generation: false ends the run there
  std::function<void(size_t, size_t)> on_evaluated;     // after each evaluation; throwing abandons the generation
  std::function<void()> on_generation;                  // after each generation, before its files (edits go in them)
  std::function<void(const EvolutionState&)> on_saved;  // after each generation's files
};

// Runs `st` to the end with `evaluator`. If a hook or the evaluator throws, `st` is the last
// completed generation and the files hold it.
void run_evolution(EvolutionState& st, Evaluator& evaluator, const EvolveRunOptions& options);

}  // namespace evo
