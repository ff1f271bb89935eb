#include "evolve/evaluator.h"

#include <mutex>

#include "genome/expand.h"
#include "sim/ode_context.h"

namespace evo {

SwimScore evaluate_genome(const Genome& g, const SwimTrial& trial) { return swim_trial(expand(g), trial); }

ThreadEvaluator::ThreadEvaluator(int threads) : pool_(threads, [] { ensure_ode_thread(); }) {}

std::vector<SwimScore> ThreadEvaluator::evaluate(const std::vector<const Genome*>& genomes, const SwimTrial& trial,
                                                 const std::function<void(size_t)>& on_progress) {
  std::vector<SwimScore> scores(genomes.size());
  std::mutex progress_mutex;
  size_t done = 0;
  pool_.parallel_for(genomes.size(), [&](size_t i) {
    scores[i] = evaluate_genome(*genomes[i], trial);
    if (on_progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      on_progress(++done);
    }
  });
  return scores;
}

}  // namespace evo
