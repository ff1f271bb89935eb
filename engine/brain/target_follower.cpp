#include "brain/target_follower.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace evo {

TargetFollower::TargetFollower(const BodyPlan& rest_plan, const CreatureProbe& probe, const Network* brain,
                               const FollowParams& params, const glm::dvec3& start, const glm::dvec3& heading,
                               const TargetSteering& steering)
    : course_(make_course(rest_plan, probe,
                          make_path({start, start + glm::normalize(heading) * (10.0 * probe.body_length)}, "target"))),
      params_(params),
      steering_(steering),
      target_(start + glm::normalize(heading) * (params.min_lookahead_bl * probe.body_length)),
      follower_(std::make_unique<PathFollower>(course_, brain, params)) {}

glm::dvec3 TargetFollower::steer_point() const {
  if (steering_.raw) return target_;
  // The tracker's state is what the next cycle reads (PathFollower::start_cycle).
  const glm::dvec3 com = follower_->tracker().com();
  const double lookahead = std::max(glm::length(follower_->tracker().velocity()) * params_.lookahead_time,
                                    params_.min_lookahead_bl * course_.body_length);
  const glm::dvec3 to_target = target_ - com;
  const double d = glm::length(to_target);
  return d <= lookahead ? target_ : com + to_target * (lookahead / d);
}

bool TargetFollower::step() {
  follower_->steer_to(steer_point());
  return follower_->step();
}

double TargetFollower::distance() const { return glm::length(target_ - centre_of_mass()); }

}  // namespace evo
