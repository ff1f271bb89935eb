#pragma once
// A measurement of steering to a moving target (brain/target_follower.h): the target jumps to
// a random point `distance_bl` body lengths from the creature every `interval` seconds; a jump
// counts as reached when the centre of mass comes within `reach_bl` of the target before the
// next jump. Deterministic from the seed.
#include <cstdint>
#include <vector>

#include "brain/target_follower.h"

namespace evo {

struct TargetJumpOptions {
  int jumps = 10;
  double interval = 10.0;    // s between jumps
  double distance_bl = 5.0;  // from the centre of mass at the jump
  double reach_bl = 1.0;
  bool horizontal = false;  // targets on the creature's level only (else anywhere on a sphere)
  uint64_t seed = 1;
  TargetSteering steering;
};

struct TargetJumpResult {
  int reached = 0;
  std::vector<double> closest_bl;     // per jump: the closest the creature came
  std::vector<double> reach_seconds;  // per jump: when it came within reach_bl (-1: never)
  bool blew_up = false;
};

TargetJumpResult run_target_jumps(const BodyPlan& rest_plan, const CreatureProbe& probe, const Network* brain,
                                  const FollowParams& params, const TargetJumpOptions& options);

}  // namespace evo
