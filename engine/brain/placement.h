#pragma once
// Putting a creature at the start of a path: its rest pose is turned so that its measured
// forward direction (brain/torso.h) points along the path's first segment, and moved so that
// its centre of mass sits on the path's first point.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "brain/path.h"
#include "core/rotation.h"
#include "sim/body_plan.h"

namespace evo {

// Centre of mass of the rest pose.
glm::dvec3 rest_centre_of_mass(const BodyPlan& plan);

// A copy of `plan` turned by `rotation` about its rest centre of mass, then moved so that
// centre lies at `position`.
BodyPlan transformed_plan(const BodyPlan& plan, const glm::dmat3& rotation, const glm::dvec3& position);

// The plan placed at the path's start, `forward` (rest frame, unit) along the first segment.
BodyPlan place_at_path_start(const BodyPlan& plan, const glm::dvec3& forward, const Path& path);

}  // namespace evo
