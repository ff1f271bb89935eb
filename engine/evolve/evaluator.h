#pragma once
// Evaluation of a batch of genomes, apart from the algorithm (pagmo2's batch fitness
// evaluator): the evolution loop hands over genomes and gets fitness records back in the
// same order. ThreadEvaluator runs them on a thread pool on this machine; an evaluator that
// ships genomes to other processes (MPI) can replace it behind the same interface.
#include <functional>
#include <memory>
#include <vector>

#include "core/thread_pool.h"
#include "evolve/swim_fitness.h"
#include "genome/genome.h"

namespace evo {

// The stage-1 problem: a genome's body swims one trial. Deterministic: the same genome and
// trial give the same score bit for bit, on any thread.
SwimScore evaluate_genome(const Genome& g, const SwimTrial& trial);

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Scores genomes[i] into result[i]. `on_progress(done)` (optional) is called after each
  // finished evaluation, never concurrently with itself.
  virtual std::vector<SwimScore> evaluate(const std::vector<const Genome*>& genomes, const SwimTrial& trial,
                                          const std::function<void(size_t done)>& on_progress = {}) = 0;
  virtual int concurrency() const = 0;
};

class ThreadEvaluator final : public Evaluator {
 public:
  explicit ThreadEvaluator(int threads = 0);  // 0: every core
  std::vector<SwimScore> evaluate(const std::vector<const Genome*>& genomes, const SwimTrial& trial,
                                  const std::function<void(size_t done)>& on_progress = {}) override;
  int concurrency() const override { return pool_.size(); }

 private:
  ThreadPool pool_;
};

}  // namespace evo
