#pragma once
// Where the pointer touches the water, for the sandbox's follow-the-pointer mode: the ray from
// the camera through the cursor meets a horizontal plane at the creature's depth (the height
// of its centre of mass), so the target is always level with it and a click means "swim over
// there", not "dive to the sand". (docs/decisions.md, Follow the pointer.) Pure maths, no GL.
#include <optional>

#include <glm/vec3.hpp>

#include "scene/orbit_camera.h"

namespace evo {

// Hits farther than this from the eye are refused: beyond the camera's reach, in the fog,
// where a ray nearly parallel to the water would put a target minutes of swimming away.
inline constexpr float kMaxPointerReach = OrbitCamera::kMaxDistance;

// The point of the plane y = depth under pixel (px, py) of a width x height viewport (py from
// the top); nullopt when the ray runs parallel to it, away from it, or past kMaxPointerReach.
std::optional<glm::vec3> pointer_on_water(const OrbitCamera& camera, float px, float py, float width, float height,
                                          float depth);

}  // namespace evo
