#include "brain/path_run.h"

#include <algorithm>

namespace evo {

double follow_seconds_limit(double path_length, double gait_speed) {
  return std::clamp(3.0 * path_length / std::max(gait_speed, 0.05), 20.0, 600.0);
}

double speed_along_path_bl(const FollowResult& r, double path_length, double body_length) {
  if (r.seconds <= 0.0 || body_length <= 0.0) return 0.0;
  return r.progress * path_length / r.seconds / body_length;
}

PathRun run_path(const BodyPlan& rest_plan, const CreatureProbe& probe, const Path& path, const Network* brain,
                 const FollowParams& params, double seconds) {
  const FollowCourse course = make_course(rest_plan, probe, path);
  PathRun run;
  run.path_length = path.length();
  run.body_length = course.body_length;
  run.seconds_limit = seconds > 0.0 ? seconds : follow_seconds_limit(path.length(), probe.speed);
  FollowRunOptions options;
  options.seconds = run.seconds_limit;
  run.result = run_follow(course, brain, params, options);
  run.speed_bl_per_s = speed_along_path_bl(run.result, run.path_length, run.body_length);
  return run;
}

}  // namespace evo
