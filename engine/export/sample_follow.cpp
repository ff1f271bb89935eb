#include "export/sample_follow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "export/sample.h"

namespace evo::exporter {

FollowSample sample_follow(const FollowCourse& course, const Network* brain, const FollowParams& params,
                           const FollowSampling& options) {
  FollowSample out;
  const double dt = params.sim.dt;
  const int stride = std::max(1, int(std::lround(1.0 / (options.fps * dt))));
  const int total = std::max(1, int(std::lround(options.seconds / dt)));
  PathFollower follower(course, brain, params);
  auto key = [&] {
    out.clip.times.push_back(follower.time());
    out.clip.poses.push_back(part_poses(follower.swimmer()));
    out.clip.to_clip.push_back(Rigid{});
    out.steps.push_back(follower.swimmer().steps());
  };
  out.clip.name = "follow";
  key();
  for (int s = 1; s <= total; ++s) {
    if (!follower.step())
      throw std::runtime_error("the creature's simulation blew up (" + follower.swimmer().blowup_reason() +
                               ") at t = " + std::to_string(follower.time()) + " s on the path");
    const bool done = s == total || (options.stop_at_end && follower.reached_end());
    if (s % stride == 0 || done) key();
    if (done) break;
  }
  out.reached_end = follower.reached_end();
  out.progress = follower.progress();
  return out;
}

}  // namespace evo::exporter
