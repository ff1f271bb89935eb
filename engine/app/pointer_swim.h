#pragma once
// The creature on stage steered by its brain to a target the user moves (the sandbox's
// follow-the-pointer mode): a TargetFollower (brain/target_follower.h) paced by the wall
// clock, run by a SimThread (app/sim_thread.h) off the render thread. The target may move at
// any moment; the network sees the move from its next cycle on. A swimmer that blows up starts
// again from where it last was well, heading for the same target.
#include <cstdint>
#include <memory>

#include <glm/vec3.hpp>

#include "app/step_clock.h"
#include "brain/follow.h"
#include "brain/network.h"
#include "brain/target_follower.h"
#include "brain/torso.h"
#include "scene/fill.h"
#include "scene/scene.h"

namespace evo {

class PointerSwim {
 public:
  struct Frame {
    RenderScene scene;  // the creature; has_target and target: the pointer's target
    glm::dvec3 centre_of_mass{0.0};
    glm::dvec3 target{0.0};
    double distance_bl = 0.0;  // from the centre of mass to the target, body lengths
    double body_length = 1.0;  // m
    double sim_time = 0.0;     // s since the last (re)start
    int restarts = 0;
  };

  // Probes `plan` (a few thousand steps: make it off the render thread) and places it with its
  // centre of mass at `start`, heading along +Z; the target starts one look-ahead ahead.
  PointerSwim(const BodyPlan& plan, const Network& brain, uint64_t colour_id, const FollowParams& params,
              const glm::dvec3& start);
  PointerSwim(const PointerSwim&) = delete;
  PointerSwim& operator=(const PointerSwim&) = delete;

  void set_target(const glm::dvec3& target);
  // Steps as often as `seconds` of simulated time ask, at most `max_steps` (a stalled pass
  // drops time instead of catching up in one burst). Returns the steps run.
  int advance(double seconds, int max_steps = 40);
  Frame frame() const;

  double distance_bl() const { return follower_->distance() / follower_->body_length(); }
  glm::dvec3 centre_of_mass() const { return follower_->centre_of_mass(); }
  int restarts() const { return restarts_; }

 private:
  void place(const glm::dvec3& start, const glm::dvec3& heading);

  BodyPlan plan_;
  Network brain_;
  FollowParams params_;
  CreatureProbe probe_;
  CreatureLook look_;
  glm::dvec3 target_{0.0};
  glm::dvec3 last_good_{0.0};  // the centre of mass after the last step that did not blow up
  std::unique_ptr<TargetFollower> follower_;
  StepClock clock_;
  int restarts_ = 0;
};

}  // namespace evo
