#pragma once
// Rotations between directions, for placing a body (stage 2) and for reading a trajectory in
// a swimmer's own frame (stage 1's steering probe).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace evo {

// The smallest rotation taking unit vector `from` onto unit vector `to` (about their common
// normal; for opposite vectors a half turn about an axis perpendicular to `from`).
glm::dmat3 rotation_between(const glm::dvec3& from, const glm::dvec3& to);

}  // namespace evo
