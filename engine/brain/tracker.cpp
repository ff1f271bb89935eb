#include "brain/tracker.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace evo {

PathTracker::PathTracker(const Path& path, const TrackerParams& params, const glm::dvec3& com, const glm::dvec3& v)
    : path_(path), params_(params), com_(com), velocity_(v) {
  // Never from a later pass that happens to come as close (a closed heart starts and ends
  // at one point).
  closest_ = closest_point_in_arc_range(path_, com_, 0.0, kTrackingWindowBl * params_.body_length);
  max_arc_ = closest_.arc;
  along_speed_ = glm::dot(v, path_.direction(closest_.segment));
  target_ = heading_target(path_, closest_, com_, velocity_, params_.min_lookahead_bl * params_.body_length,
                           params_.lookahead_time);
}

void PathTracker::update(const glm::dvec3& com, const glm::dvec3& v, double dt) {
  // a_T: this step's acceleration along the direction to the target it was steering to.
  const glm::dvec3 to_target = target_.point.point - com_;
  const double len = glm::length(to_target);
  target_acceleration_ = len > 1e-9 ? glm::dot((v - velocity_) / dt, to_target / len) : 0.0;

  const double window = kTrackingWindowBl * params_.body_length;
  closest_ = closest_point_in_arc_range(path_, com, closest_.arc - window, closest_.arc + window);
  max_arc_ = std::max(max_arc_, closest_.arc);
  along_speed_ = glm::dot(v, path_.direction(closest_.segment));
  target_ =
      heading_target(path_, closest_, com, v, params_.min_lookahead_bl * params_.body_length, params_.lookahead_time);
  com_ = com;
  velocity_ = v;
}

}  // namespace evo
