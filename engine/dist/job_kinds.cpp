#include "dist/job_kinds.h"

#include "dist/follow_job.h"
#include "dist/swim_job.h"

namespace evo::dist {

JobKinds standard_job_kinds() {
  JobKinds k;
  k.make[kSwimJob] = [](const std::string& context) {
    return std::make_shared<const EvaluateItem>(
        [context](const std::string& item) { return evaluate_swim_item(context, item); });
  };
  k.make[kFollowJob] = FollowJobMaker{};
  return k;
}

}  // namespace evo::dist
