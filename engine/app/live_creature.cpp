#include "app/live_creature.h"

#include <algorithm>
#include <cmath>

#include "scene/palette.h"

namespace evo {

LiveCreature::LiveCreature(const BodyPlan& plan, uint64_t colour_id, const SimConfig& sim)
    : rest_plan_(plan), sim_(sim), look_(look_for(plan, colour_id)) {
  swimmer_ = std::make_unique<Swimmer>(rest_plan_, sim_);
}

LiveCreature::LiveCreature(const BodyPlan& plan, const Path& path, std::optional<Network> brain, uint64_t colour_id,
                           const FollowParams& params)
    : rest_plan_(plan), sim_(params.sim), params_(params), brain_(std::move(brain)) {
  course_ = std::make_unique<FollowCourse>(make_course(rest_plan_, path, sim_));
  look_.base_colour = creature_colour(colour_id);
  look_.torso_part = course_->torso;  // the measured torso the network sees
  follower_ = std::make_unique<PathFollower>(*course_, brain_ ? &*brain_ : nullptr, params_);
}

LiveCreature::~LiveCreature() = default;

const Swimmer& LiveCreature::swimmer() const { return follower_ ? follower_->swimmer() : *swimmer_; }

void LiveCreature::restart() {
  ++restarts_;
  clock_.reset();
  if (follower_) {
    follower_ = std::make_unique<PathFollower>(*course_, brain_ ? &*brain_ : nullptr, params_);
  } else {
    swimmer_ = std::make_unique<Swimmer>(rest_plan_, sim_);
  }
}

int LiveCreature::advance(double seconds, double speed, int max_steps) {
  const double dt = sim_.dt;
  clock_.add(std::max(seconds, 0.0) * std::max(speed, 0.0));
  while (clock_.take(dt, max_steps)) {
    bool alive;
    if (follower_) {
      alive = follower_->step();
      if (alive && follower_->reached_end()) {
        restart();
        break;
      }
    } else {
      swimmer_->drive_controllers();
      alive = swimmer_->step();
    }
    if (!alive) {
      restart();
      break;
    }
  }
  return clock_.finish(dt, max_steps);
}

void LiveCreature::fill(RenderScene& scene, bool selected) const {
  CreatureLook look = look_;
  look.selected = selected;
  add_swimmer(scene, swimmer(), look);
  if (follower_) {
    set_path(scene, course_->path.points);
    scene.has_target = true;
    scene.target = glm::vec3(follower_->target().point.point);
  }
}

double LiveCreature::path_distance() const { return follower_ ? follower_->closest().distance : 0.0; }

double LiveCreature::path_progress() const { return follower_ ? follower_->progress() : 0.0; }

}  // namespace evo
