#pragma once
// A creature swimming live in the tank, paced by the wall clock: stage 1 (straight, its own
// controllers) or stage 2 (a PathFollower with or without a brain). It steps a fixed
// simulation step as often as real time asks, so the motion runs at true speed whatever the
// frame rate, and it starts over when it blows up or reaches the path's end.
#include <cstdint>
#include <memory>
#include <optional>

#include <glm/vec3.hpp>

#include "app/step_clock.h"
#include "brain/follow.h"
#include "brain/network.h"
#include "brain/path.h"
#include "scene/fill.h"
#include "scene/scene.h"
#include "sim/body_plan.h"
#include "sim/swimmer.h"

namespace evo {

class LiveCreature {
 public:
  // Stage 1: swims from its rest pose, driven by its motor programs.
  LiveCreature(const BodyPlan& plan, uint64_t colour_id, const SimConfig& sim = {});
  // Stage 2: placed at the path's start and driven by `brain` (nullopt: the stage-1 gait
  // unmodulated). Probes the body first (brain/torso.h): a few thousand simulation steps, so
  // build it off the render thread.
  LiveCreature(const BodyPlan& plan, const Path& path, std::optional<Network> brain, uint64_t colour_id,
               const FollowParams& params = {});
  ~LiveCreature();
  LiveCreature(const LiveCreature&) = delete;
  LiveCreature& operator=(const LiveCreature&) = delete;

  // Advances by `seconds` of wall time (scaled by `speed`), at most max_steps simulation
  // steps (a stalled frame drops time instead of freezing the next one). Returns the steps run.
  int advance(double seconds, double speed = 1.0, int max_steps = 40);
  void restart();

  // Appends the creature and, when following, its path and current target to the scene.
  void fill(RenderScene& scene, bool selected) const;

  bool following() const { return follower_ != nullptr; }
  const Swimmer& swimmer() const;
  glm::dvec3 centre_of_mass() const { return swimmer().centre_of_mass(); }
  double sim_time() const { return swimmer().time(); }
  int restarts() const { return restarts_; }
  // Distance to the path now (following only; 0 otherwise), and share of the path done.
  double path_distance() const;
  double path_progress() const;
  const BodyPlan& plan() const { return rest_plan_; }
  const CreatureLook& look() const { return look_; }

 private:
  BodyPlan rest_plan_;
  SimConfig sim_;
  FollowParams params_;
  CreatureLook look_;
  std::unique_ptr<Swimmer> swimmer_;      // stage 1
  std::unique_ptr<FollowCourse> course_;  // stage 2 (the follower keeps a reference)
  std::optional<Network> brain_;
  std::unique_ptr<PathFollower> follower_;
  StepClock clock_;  // wall time not yet simulated
  int restarts_ = 0;
};

}  // namespace evo
