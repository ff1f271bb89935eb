#pragma once
// One creature on one path, run and measured as `evoquarium follow` reports it; the course
// benchmark (brain/course.h) runs many of these. Shared so the two cannot drift apart.
#include "brain/follow.h"

namespace evo {

// The longest run when none is asked for: three times as long as the stage-1 gait needs for
// the path's length, within [20 s, 600 s] (a run stops at the path's end anyway).
double follow_seconds_limit(double path_length, double gait_speed);

// Speed along the path: the arc length of the furthest point reached per second simulated,
// in body lengths per second (0 for a run of no time).
double speed_along_path_bl(const FollowResult& r, double path_length, double body_length);

struct PathRun {
  FollowResult result;
  double path_length = 0.0;     // m
  double body_length = 1.0;     // m
  double seconds_limit = 0.0;   // s, the run's budget
  double speed_bl_per_s = 0.0;  // speed_along_path_bl
  double mean_distance_bl() const { return result.mean_distance / body_length; }
};

// Places the creature (probed once: brain/torso.h) at the path's start and follows it with
// `brain` (null: the stage-1 gait) for `seconds` (0: follow_seconds_limit).
PathRun run_path(const BodyPlan& rest_plan, const CreatureProbe& probe, const Path& path, const Network* brain,
                 const FollowParams& params, double seconds = 0.0);

}  // namespace evo
