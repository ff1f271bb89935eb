#pragma once
// The "follow" clip: a stage-2 run along a path (brain/follow.h), in the path's own (world)
// coordinates, so the root pivot carries the root motion.
#include "brain/follow.h"
#include "export/rig.h"

namespace evo::exporter {

struct FollowSampling {
  double fps = 30.0;      // keys every round(1 / (fps · dt)) steps, and one at the run's end
  double seconds = 60.0;  // longest run
  bool stop_at_end = true;
};

struct FollowSample {
  Clip clip;  // "follow"; to_clip is the identity for every key
  // keys[k] was taken after steps[k] steps of PathFollower(course, brain, params).
  std::vector<int> steps;
  bool reached_end = false;
  double progress = 0.0;  // share of the path reached (brain/follow.h)
};

// Runs the follower and samples it. A heading failure does not stop the run (the clip shows
// the creature losing the path); a blow-up throws std::runtime_error.
FollowSample sample_follow(const FollowCourse& course, const Network* brain, const FollowParams& params = {},
                           const FollowSampling& options = {});

}  // namespace evo::exporter
