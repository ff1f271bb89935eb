#pragma once
// What a worker can evaluate, by name. A job's context (the generation's settings, the
// course) arrives once per job; `make` turns it into the evaluation of one item (bytes in,
// result bytes out), which the worker's threads then call concurrently.
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace evo::dist {

using EvaluateItem = std::function<std::string(const std::string& item)>;

struct JobKinds {
  std::map<std::string, std::function<std::shared_ptr<const EvaluateItem>(const std::string& context)>> make;
};

// Stage 1's swims and stage 2's path runs (dist/swim_job.h, dist/follow_job.h).
JobKinds standard_job_kinds();

}  // namespace evo::dist
