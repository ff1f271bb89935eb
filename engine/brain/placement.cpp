#include "brain/placement.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace evo {

glm::dmat3 rotation_between(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 a = glm::normalize(from), b = glm::normalize(to);
  const glm::dvec3 axis = glm::cross(a, b);
  const double s = glm::length(axis), c = glm::dot(a, b);
  glm::dvec3 k;
  double angle;
  if (s > 1e-12) {
    k = axis / s;
    angle = std::atan2(s, c);
  } else if (c > 0.0) {
    return glm::dmat3(1.0);
  } else {
    // Opposite: any axis perpendicular to a; take the one from the least aligned world axis.
    const glm::dvec3 e = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    k = glm::normalize(glm::cross(a, e));
    angle = 3.14159265358979323846;
  }
  // Rodrigues: R = I cosθ + sinθ [k]x + (1 - cosθ) k kᵀ (glm is column-major: m[col][row]).
  const double ct = std::cos(angle), st = std::sin(angle), vt = 1.0 - ct;
  glm::dmat3 r;
  r[0] = {ct + k.x * k.x * vt, k.y * k.x * vt + k.z * st, k.z * k.x * vt - k.y * st};
  r[1] = {k.x * k.y * vt - k.z * st, ct + k.y * k.y * vt, k.z * k.y * vt + k.x * st};
  r[2] = {k.x * k.z * vt + k.y * st, k.y * k.z * vt - k.x * st, ct + k.z * k.z * vt};
  return r;
}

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
