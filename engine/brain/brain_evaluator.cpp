#include "brain/brain_evaluator.h"

#include <mutex>

#include "core/thread_pool.h"

namespace evo {

std::vector<FollowResult> ThreadBrainEvaluator::evaluate(const std::vector<const std::vector<double>*>& weights,
                                                         const FollowCourse& course, const BrainTrial& trial,
                                                         const std::function<void(size_t)>& on_progress) {
  std::vector<FollowResult> results(weights.size());
  std::mutex progress_mutex;
  size_t done = 0;
  pool_.parallel_for(weights.size(), [&](size_t i) {
    results[i] = evaluate_brain(*weights[i], trial.hidden, course, trial.settings, trial.check_time);
    if (on_progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      on_progress(++done);
    }
  });
  return results;
}

}  // namespace evo
