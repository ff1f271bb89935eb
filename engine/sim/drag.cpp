#include "sim/drag.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "sim/segment.h"

namespace evo {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double drag_area(const CapsuleShape& c, double sin_theta) {
  return 2.0 * c.radius * c.length * sin_theta + kPi * c.radius * c.radius;
}

glm::dvec3 drag_force(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho) {
  const double speed = glm::length(v);
  if (speed <= 0.0) return glm::dvec3(0.0);
  // sinθ from the cross product is exact near θ = 0 and θ = π, where acos loses digits.
  const double sin_theta = std::min(1.0, glm::length(glm::cross(axis, v)) / speed);
  return -rho * drag_area(c, sin_theta) * speed * v;
}

glm::dvec3 drag_force_crossflow(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho) {
  const glm::dvec3 vt = glm::dot(v, axis) * axis;
  const glm::dvec3 vn = v - vt;
  const double end_area = kPi * c.radius * c.radius;
  const double side_area = 2.0 * c.radius * c.length + end_area;
  return -rho * (side_area * glm::length(vn) * vn + end_area * glm::length(vt) * vt);
}

namespace {
// Cross-flow drag where only open ends meet the water (open-ends and water): the normal part
// with the given side-on coefficients on the cylinder and on the open half-caps, the axial part
// a rounded nose on the leading open end plus skin friction on the wetted surface.
glm::dvec3 drag_force_open_capsule(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho,
                                   double side_cylinder, double side_caps) {
  const double along = glm::dot(v, axis);
  const glm::dvec3 vt = along * axis;
  const glm::dvec3 vn = v - vt;
  const double disc = kPi * c.radius * c.radius;
  const double open = c.start_open + c.end_open;
  const double normal_area = side_cylinder * 2.0 * c.radius * c.length + side_caps * 0.5 * disc * open;
  const double leading_open = along > 0.0 ? c.end_open : c.start_open;
  const double wetted = 2.0 * kPi * c.radius * c.length + 2.0 * disc * open;
  const double axial_area = kNosePressure * disc * leading_open + kSkinFriction * wetted;
  return -rho * (normal_area * glm::length(vn) * vn + axial_area * glm::length(vt) * vt);
}
}  // namespace

glm::dvec3 drag_force_open_ends(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho) {
  return drag_force_open_capsule(c, axis, v, rho, 1.0, 1.0);  // the paper's side-on coefficients
}

glm::dvec3 drag_force_water(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho) {
  return drag_force_open_capsule(c, axis, v, rho, kSideOnCylinder, kSideOnSphere);
}

glm::dvec3 drag_torque_coefficients_water(const CapsuleShape& c, double rho) {
  const double R = c.radius, L = c.length;
  const double t =
      kSideOnCylinder * drag_torque_body_transverse(c, rho) + kSideOnSphere * drag_torque_caps_transverse(c, rho);
  const double R4 = R * R * R * R;
  const double z =
      rho * kSkinFriction * (2.0 * kPi * R4 * L + (c.start_open + c.end_open) * (3.0 * kPi * kPi / 8.0) * R4 * R);
  return {t, t, z};
}

double wake_added_mass(const CapsuleShape& c, double open_share, double rho) {
  return rho * kPi * c.radius * c.radius * open_share;
}

double uncovered_share(const glm::dvec3& end, double radius, const glm::dvec3& a, const glm::dvec3& b,
                       double other_radius) {
  const double d = segment_distance(end, end, a, b, nullptr, nullptr);
  if (radius <= 0.0) return d >= other_radius ? 1.0 : 0.0;
  return std::clamp((d - other_radius + radius) / (2.0 * radius), 0.0, 1.0);
}

glm::dvec3 wake_force(double added_mass, const glm::dvec3& outward, const glm::dvec3& v_end) {
  const double along = glm::dot(v_end, outward);
  if (!(along < 0.0) || added_mass <= 0.0) return glm::dvec3(0.0);
  const glm::dvec3 vn = v_end - along * outward;
  return added_mass * (along * vn - 0.5 * glm::dot(vn, vn) * outward);
}

double dissipative_share(const glm::dvec3& dv, const glm::dvec3& v) {
  const double along = glm::dot(v, dv), dv2 = glm::dot(dv, dv);
  if (!(along < 0.0) || dv2 <= 0.0) return 0.0;
  return std::min(1.0, -along / dv2);
}

glm::dvec3 dissipative_force(const glm::dvec3& f, const glm::dvec3& v, double mass, double dt) {
  const double s = dissipative_share(f * (dt / mass), v);
  if (s <= 0.0) return glm::dvec3(0.0);
  return f * s;
}

double dissipative_torque(double t, double w, double inertia, double dt) {
  const double dw = t * dt / inertia;
  if (!(dw * w < 0.0)) return 0.0;
  return std::abs(dw) > std::abs(w) ? t * (std::abs(w) / std::abs(dw)) : t;
}

double drag_torque_body_transverse(const CapsuleShape& c, double rho) {
  const double L = c.length;
  return rho * c.radius * L * L * L * L / 16.0;
}

double drag_torque_caps_transverse(const CapsuleShape& c, double rho) {
  const double d = 0.5 * c.length + 4.0 * c.radius / (3.0 * kPi);
  return rho * kPi * c.radius * c.radius * d * d * d * 0.5 * (c.start_open + c.end_open);
}

double drag_torque_axial(const CapsuleShape& c, double rho) {
  const double R = c.radius;
  return rho * (c.length + 2.0 * R) * R * R * R * R / 2.0;
}

glm::dvec3 drag_torque_coefficients(const CapsuleShape& c, double rho) {
  const double t = drag_torque_body_transverse(c, rho) + drag_torque_caps_transverse(c, rho);
  return {t, t, drag_torque_axial(c, rho)};
}

glm::dvec3 drag_torque_local(const CapsuleShape& c, const glm::dvec3& w, double rho) {
  return drag_torque_local(drag_torque_coefficients(c, rho), w);
}

glm::dvec3 drag_torque_local(const glm::dvec3& k, const glm::dvec3& w) {
  return {-k.x * w.x * std::abs(w.x), -k.y * w.y * std::abs(w.y), -k.z * w.z * std::abs(w.z)};
}

}  // namespace evo
