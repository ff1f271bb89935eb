#include "brain/placement.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace evo {

glm::dvec3 rest_centre_of_mass(const BodyPlan& plan) {
  glm::dvec3 com(0.0);
  double mass = 0.0;
  for (const PartPlan& p : plan.parts) {
    const double m = capsule_mass(p.radius, p.length);
    com += m * p.centre();
    mass += m;
  }
  return mass > 0.0 ? com / mass : com;
}

BodyPlan transformed_plan(const BodyPlan& plan, const glm::dmat3& rotation, const glm::dvec3& position) {
  BodyPlan out = plan;
  const glm::dvec3 com = rest_centre_of_mass(plan);
  for (PartPlan& p : out.parts) {
    p.start = position + rotation * (p.start - com);
    p.rotation = rotation * p.rotation;
  }
  return out;
}

BodyPlan place_at_path_start(const BodyPlan& plan, const glm::dvec3& forward, const Path& path) {
  return transformed_plan(plan, rotation_between(forward, path.direction(0)), path.points[0]);
}

}  // namespace evo
