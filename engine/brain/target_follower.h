#pragma once
// Steering a creature to a point that may move at any moment (the sandbox's follow-the-pointer
// mode): the stage-2 network of brain/follow.h, fed a point given from outside as its target T
// (in the torso frame, in body lengths, as for paths) instead of the heading target on a path.
//
// Decisions:
// - What the network is fed: by default the heading target of the straight path from the
//   centre of mass to the target, i.e. the point on that line one look-ahead away (the larger
//   of |v|·1 s and 1 BL, brain/target.h), or the target itself once it is closer. A target
//   many body lengths away lies far outside what a brain trained on paths was ever fed (T one
//   look-ahead ahead). `raw` feeds the target itself, for comparison.
// - The network runs once per cycle (brain/follow.h), so a moved target is seen from the next
//   cycle on. The first cycle starts when the follower is made: it steers along `heading`.
// - The creature is placed as on a path starting at `start` along `heading` (brain/placement.h).
#include <memory>

#include "brain/follow.h"

namespace evo {

// A creature may carry a brain for points beside its brain for paths (one body, several
// brains): the one of this name is what steering to a point uses unless told otherwise
// (`targets`, the sandbox's pointer mode). swift-follow's path brain reaches 4-7 of 10 jumping
// targets, its target brain 10 of 10 (docs/training.md, Restarts and a second brain).
inline constexpr const char* kTargetBrainName = "target";

struct TargetSteering {
  bool raw = false;  // feed the target itself, not a point one look-ahead towards it
};

class TargetFollower {
 public:
  // `brain` (may be null: the stage-1 gait) must outlive the follower. The target starts one
  // look-ahead ahead along `heading`.
  TargetFollower(const BodyPlan& rest_plan, const CreatureProbe& probe, const Network* brain,
                 const FollowParams& params, const glm::dvec3& start, const glm::dvec3& heading,
                 const TargetSteering& steering = {});
  // The follower refers to the course it holds: not copied, not moved.
  TargetFollower(const TargetFollower&) = delete;
  TargetFollower& operator=(const TargetFollower&) = delete;

  void set_target(const glm::dvec3& target) { target_ = target; }
  const glm::dvec3& target() const { return target_; }
  // One time step (as PathFollower::step). False once the swimmer has blown up.
  bool step();

  // What the network would be fed as T (world, m) if a cycle started now.
  glm::dvec3 steer_point() const;
  glm::dvec3 centre_of_mass() const { return follower_->swimmer().centre_of_mass(); }
  double distance() const;  // from the centre of mass to the target, m
  double body_length() const { return course_.body_length; }
  const PathFollower& follower() const { return *follower_; }

 private:
  FollowCourse course_;  // a straight line along `heading`: placement only (before follower_)
  FollowParams params_;
  TargetSteering steering_;
  glm::dvec3 target_;
  std::unique_ptr<PathFollower> follower_;
};

}  // namespace evo
