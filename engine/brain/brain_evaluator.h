#pragma once
// Evaluation of a generation's chromosomes apart from the stage-2 algorithm, as stage 1's
// Evaluator (evolve/evaluator.h): the trainer hands over weight vectors and gets results back
// in the same order. ThreadBrainEvaluator runs them on a thread pool on this machine; an
// evaluator that ships them to other processes (MPI) can replace it behind the same interface.
#include <functional>
#include <vector>

#include "brain/follow.h"
#include "brain/trainer.h"

namespace evo {

class ThreadPool;

// Everything of one generation's evaluations but the chromosome: evaluate_brain's arguments.
struct BrainTrial {
  int hidden = 0;
  TrainSettings settings;
  double check_time = 0.0;
};

class BrainEvaluator {
 public:
  virtual ~BrainEvaluator() = default;
  // evaluate_brain(*weights[i], ...) into result[i]. `on_progress(done)` (optional) after each
  // finished evaluation, never concurrently with itself.
  virtual std::vector<FollowResult> evaluate(const std::vector<const std::vector<double>*>& weights,
                                             const FollowCourse& course, const BrainTrial& trial,
                                             const std::function<void(size_t done)>& on_progress = {}) = 0;
};

class ThreadBrainEvaluator final : public BrainEvaluator {
 public:
  explicit ThreadBrainEvaluator(ThreadPool& pool) : pool_(pool) {}
  std::vector<FollowResult> evaluate(const std::vector<const std::vector<double>*>& weights, const FollowCourse& course,
                                     const BrainTrial& trial,
                                     const std::function<void(size_t done)>& on_progress = {}) override;

 private:
  ThreadPool& pool_;
};

}  // namespace evo
