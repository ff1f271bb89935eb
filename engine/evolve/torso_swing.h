#pragma once
// How much a swimmer's torso rolls and yaws: a creature that tumbles or thrashes its body round
// is no swimmer to show in a tank or a game, whatever its speed (docs/stage1.md, Measures).
#include <vector>

#include <glm/mat3x3.hpp>

namespace evo {

struct TorsoSwing {
  double roll_deg = 0.0;  // largest turn about its own long axis, from the mean
  double yaw_deg = 0.0;   // largest swing of its long axis (its heading), from the mean
};

// From the torso's orientation at each step (columns x, y, z; z the long axis), skipping the
// first `skip` steps (the start from rest). Angles are relative to the first orientation kept:
// roll is the twist about the long axis in the swing-twist split of that relative rotation
// (unwrapped, so a body that rolls over and over counts every turn); yaw is the long axis's
// angle in the plane of the first kept frame's z and x axes, about its y axis (unwrapped).
TorsoSwing torso_swing(const std::vector<glm::dmat3>& rotations, size_t skip);

}  // namespace evo
