#include "core/rotation.h"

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

}  // namespace evo
