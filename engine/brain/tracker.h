#pragma once
// Following a moving centre of mass along a path: the tracked closest point, the heading
// target and the terms of the stage-2 fitness (brain/follow_fitness.h), from positions and
// velocities alone, so they can be checked on a scripted trajectory.
//
// Tracking: the closest point is searched within ±kTrackingWindowBl body lengths of arc
// around the previous one (the first near the path's start), so a path that passes near
// itself (a heart's cusp, a spiral) does not make the creature jump to another pass.
#include <glm/vec3.hpp>

#include "brain/path.h"
#include "brain/target.h"

namespace evo {

inline constexpr double kTrackingWindowBl = 4.0;

struct TrackerParams {
  double body_length = 1.0;       // m
  double lookahead_time = 1.0;    // s: the plane through the tip of v·1 s (paper)
  double min_lookahead_bl = 1.0;  // body lengths (brain/target.h)
};

class PathTracker {
 public:
  // Starts at the path's beginning with centre of mass `com` and velocity `v`.
  PathTracker(const Path& path, const TrackerParams& params, const glm::dvec3& com, const glm::dvec3& v);

  // The state after a step of `dt` seconds: the new centre of mass and its velocity.
  void update(const glm::dvec3& com, const glm::dvec3& v, double dt);

  const PathPoint& closest() const { return closest_; }  // d_min = closest().distance
  const HeadingTarget& target() const { return target_; }
  const glm::dvec3& com() const { return com_; }
  const glm::dvec3& velocity() const { return velocity_; }
  double along_speed() const { return along_speed_; }                  // v_t, m/s
  double target_acceleration() const { return target_acceleration_; }  // a_T, m/s²
  double progress() const { return path_progress(path_, max_arc_); }
  // The closest point is the path's last point: the centre of mass is at or past the end.
  bool reached_end() const { return closest_.segment == path_.segments() - 1 && closest_.t >= 1.0; }

 private:
  const Path& path_;
  TrackerParams params_;
  glm::dvec3 com_, velocity_;
  PathPoint closest_;
  HeadingTarget target_;
  double max_arc_ = 0.0;
  double along_speed_ = 0.0;
  double target_acceleration_ = 0.0;
};

}  // namespace evo
