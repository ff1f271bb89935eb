#pragma once
// Stage 1 over MPI: the Evaluator (evolve/evaluator.h) whose genomes go to whichever rank has
// a free thread. A genome travels as its creature-file JSON (genome/creature_file.h), so every
// gene the file format carries travels, and the worker rebuilds the body with expand() and
// swims it with evaluate_genome(), the threaded evaluator's own code; the generation's
// SwimTrial (steps, physics, cut-off threshold) and the SwimScore come back as their bytes.
#include <string>

#include "evolve/evaluator.h"

namespace evo::dist {

class TaskFarm;

inline constexpr const char* kSwimJob = "swim";

class MpiEvaluator final : public Evaluator {
 public:
  explicit MpiEvaluator(TaskFarm& farm) : farm_(farm) {}
  std::vector<SwimScore> evaluate(const std::vector<const Genome*>& genomes, const SwimTrial& trial,
                                  const std::function<void(size_t done)>& on_progress = {}) override;
  int concurrency() const override;

 private:
  TaskFarm& farm_;
};

// The wire forms, for the worker (dist/job_kinds.h) and tests.
std::string encode_genome(const Genome& g);
Genome decode_genome(const std::string& bytes);
std::string encode_swim_score(const SwimScore& s);
SwimScore decode_swim_score(const std::string& bytes);
// Evaluates one encoded genome under the context's trial: what a worker does with an item.
std::string evaluate_swim_item(const std::string& context, const std::string& item);

}  // namespace evo::dist
