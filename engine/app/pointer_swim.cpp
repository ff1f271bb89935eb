#include "app/pointer_swim.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "scene/palette.h"

namespace evo {

PointerSwim::PointerSwim(const BodyPlan& plan, const Network& brain, uint64_t colour_id, const FollowParams& params,
                         const glm::dvec3& start)
    : plan_(plan), brain_(brain), params_(params), probe_(probe_creature(plan, params.sim)) {
  look_.base_colour = creature_colour(colour_id);
  look_.torso_part = probe_.torso;  // the measured torso the network sees
  place(start, glm::dvec3(0.0, 0.0, 1.0));
  target_ = follower_->target();
}

void PointerSwim::place(const glm::dvec3& start, const glm::dvec3& heading) {
  follower_ = std::make_unique<TargetFollower>(plan_, probe_, &brain_, params_, start, heading);
  last_good_ = start;
  clock_.reset();
}

void PointerSwim::set_target(const glm::dvec3& target) {
  target_ = target;
  follower_->set_target(target);
}

int PointerSwim::advance(double seconds, int max_steps) {
  const double dt = params_.sim.dt;
  clock_.add(seconds);
  while (clock_.take(dt, max_steps)) {
    if (!follower_->step()) {
      // Start again where it last swam well, facing the target (or +Z on top of it).
      ++restarts_;
      glm::dvec3 heading = target_ - last_good_;
      heading.y = 0.0;
      if (glm::length(heading) < 1e-6) heading = {0.0, 0.0, 1.0};
      place(last_good_, heading);
      follower_->set_target(target_);
      return clock_.steps();
    }
    const glm::dvec3 c = follower_->centre_of_mass();
    if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) last_good_ = c;
  }
  return clock_.finish(dt, max_steps);
}

PointerSwim::Frame PointerSwim::frame() const {
  Frame f;
  CreatureLook look = look_;
  look.selected = true;
  add_swimmer(f.scene, follower_->follower().swimmer(), look);
  f.scene.has_target = true;
  f.scene.target = glm::vec3(target_);
  f.centre_of_mass = follower_->centre_of_mass();
  f.target = target_;
  f.body_length = follower_->body_length();
  f.distance_bl = distance_bl();
  f.sim_time = follower_->follower().time();
  f.restarts = restarts_;
  return f;
}

}  // namespace evo
