#include "dist/follow_job.h"

#include <stdexcept>

#include "brain/train_files.h"
#include "dist/task_farm.h"
#include "dist/wire.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::dist {

FollowCourse course_from_recipe(const Creature& creature, const Path& path) {
  return make_course(expand(creature.genome), path, creature_sim(creature));
}

std::string encode_weights(const std::vector<double>& w) {
  WireWriter out;
  out.pod(uint64_t(w.size()));
  for (double x : w) out.pod(x);
  return out.take();
}

std::vector<double> decode_weights(const std::string& bytes) {
  WireReader in(bytes);
  const uint64_t n = in.pod<uint64_t>();
  if (n != (bytes.size() - sizeof(uint64_t)) / sizeof(double))
    throw std::runtime_error("weights of unexpected size arrived");
  std::vector<double> w(static_cast<size_t>(n));
  for (double& x : w) x = in.pod<double>();
  return w;
}

std::string encode_follow_result(const FollowResult& r) { return WireWriter().pod(r).take(); }

FollowResult decode_follow_result(const std::string& bytes) {
  WireReader in(bytes);
  const FollowResult r = in.pod<FollowResult>();
  if (!in.done()) throw std::runtime_error("a follow result of unexpected size arrived");
  return r;
}

MpiBrainEvaluator::MpiBrainEvaluator(TaskFarm& farm, const Creature& creature, const Path& path)
    : farm_(farm), creature_json_(creature_to_json_text(creature)), path_json_(path_to_json_text(path)) {}

std::vector<FollowResult> MpiBrainEvaluator::evaluate(const std::vector<const std::vector<double>*>& weights,
                                                      const FollowCourse& course, const BrainTrial& trial,
                                                      const std::function<void(size_t)>& on_progress) {
  FarmJob job;
  job.kind = kFollowJob;
  job.context = WireWriter()
                    .text(creature_json_)
                    .text(path_to_json_text(course.path))  // the course's own: a curriculum changes it every generation
                    .pod(course_hash(course))
                    .pod(trial.hidden)
                    .pod(trial.settings)
                    .pod(trial.check_time)
                    .take();
  job.count = weights.size();
  job.encode_item = [&](size_t i) { return encode_weights(*weights[i]); };
  job.evaluate_local = [&](size_t i) {
    return encode_follow_result(evaluate_brain(*weights[i], trial.hidden, course, trial.settings, trial.check_time));
  };
  const std::vector<std::string> bytes = farm_.run(job, on_progress);
  std::vector<FollowResult> results;
  results.reserve(bytes.size());
  for (const std::string& b : bytes) results.push_back(decode_follow_result(b));
  return results;
}

std::shared_ptr<const std::function<std::string(const std::string&)>> FollowJobMaker::operator()(
    const std::string& context) {
  WireReader in(context);
  const std::string creature_json = in.text(), path_json = in.text();
  const uint64_t hash = in.pod<uint64_t>();
  const int hidden = in.pod<int>();
  const TrainSettings settings = in.pod<TrainSettings>();
  const double check_time = in.pod<double>();
  const std::string recipe = creature_json + '\n' + path_json;
  if (!course_ || recipe != recipe_) {
    course_ = std::make_shared<const FollowCourse>(course_from_recipe(
        creature_from_json_text(creature_json, "rank 0's creature"), path_from_json_text(path_json, "rank 0's path")));
    recipe_ = recipe;
  }
  if (course_hash(*course_) != hash)
    throw std::runtime_error("the course made here from rank 0's creature and path differs from rank 0's");
  auto course = course_;
  return std::make_shared<const std::function<std::string(const std::string&)>>(
      [course, hidden, settings, check_time](const std::string& item) {
        return encode_follow_result(evaluate_brain(decode_weights(item), hidden, *course, settings, check_time));
      });
}

}  // namespace evo::dist
