#pragma once
// Stage 2 over MPI: the BrainEvaluator (brain/brain_evaluator.h) whose chromosomes go to
// whichever rank has a free thread. The course travels as its recipe, the creature's file
// JSON and the path's, and each worker makes it as `train` does (make_course of the expanded
// genome in the creature's water) and checks its course_hash against rank 0's; the
// generation's settings and t_c, a chromosome's weights and the FollowResult travel as
// their bytes. The worker runs evaluate_brain(), the threaded evaluator's own code.
#include <memory>
#include <string>

#include "brain/brain_evaluator.h"
#include "brain/path.h"
#include "genome/creature.h"

namespace evo::dist {

class TaskFarm;

inline constexpr const char* kFollowJob = "follow";

class MpiBrainEvaluator final : public BrainEvaluator {
 public:
  // `creature` and `path` are what `course` (passed to evaluate) was made of.
  MpiBrainEvaluator(TaskFarm& farm, const Creature& creature, const Path& path);
  std::vector<FollowResult> evaluate(const std::vector<const std::vector<double>*>& weights, const FollowCourse& course,
                                     const BrainTrial& trial,
                                     const std::function<void(size_t done)>& on_progress = {}) override;

 private:
  TaskFarm& farm_;
  std::string creature_json_, path_json_;
};

// The course a worker makes from the recipe (as the train command makes it).
FollowCourse course_from_recipe(const Creature& creature, const Path& path);

std::string encode_weights(const std::vector<double>& w);
std::vector<double> decode_weights(const std::string& bytes);
std::string encode_follow_result(const FollowResult& r);
FollowResult decode_follow_result(const std::string& bytes);

// What a worker does with a job's context: the course (cached between jobs while the recipe
// stays the same) and the function that evaluates one encoded chromosome.
class FollowJobMaker {
 public:
  std::shared_ptr<const std::function<std::string(const std::string&)>> operator()(const std::string& context);

 private:
  std::string recipe_;
  std::shared_ptr<const FollowCourse> course_;
};

}  // namespace evo::dist
