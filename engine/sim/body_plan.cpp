#include "sim/body_plan.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {

namespace {
constexpr double kPi = 3.14159265358979323846;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

double capsule_mass(double radius, double length) {
  return kBodyDensity * (kPi * radius * radius * length + 4.0 / 3.0 * kPi * radius * radius * radius);
}

void assign_motor_strength(BodyPlan& plan) {
  for (size_t i = 1; i < plan.parts.size(); ++i) {
    PartPlan& p = plan.parts[i];
    const double r = std::min(p.radius, plan.parts[size_t(p.parent)].radius);
    p.max_torque = kMuscleStress * kPi * r * r * r;
  }
}

std::vector<std::array<double, 2>> open_end_fractions(const BodyPlan& plan) {
  const auto& ps = plan.parts;
  std::vector<std::array<double, 2>> covered(ps.size(), {0.0, 0.0});  // covering radius per end
  for (size_t i = 1; i < ps.size(); ++i) {
    const PartPlan& c = ps[i];
    const PartPlan& p = ps[size_t(c.parent)];
    covered[i][0] = std::max(covered[i][0], std::min(c.radius, p.radius));
    const double s = glm::dot(c.start - p.start, p.axis());  // where along the parent it starts
    const double gap[2] = {s, p.length - s};                 // to the parent's start and end
    for (int e = 0; e < 2; ++e)
      if (gap[e] < c.radius) {
        const double r = std::sqrt(c.radius * c.radius - gap[e] * gap[e]);
        covered[size_t(c.parent)][e] = std::max(covered[size_t(c.parent)][e], std::min(r, p.radius));
      }
  }
  std::vector<std::array<double, 2>> open(ps.size());
  for (size_t i = 0; i < ps.size(); ++i)
    for (int e = 0; e < 2; ++e) {
      const double f = covered[i][e] / ps[i].radius;
      open[i][e] = std::clamp(1.0 - f * f, 0.0, 1.0);
    }
  return open;
}

double body_length(const BodyPlan& plan) {
  // The longest distance between two points of the body: the farthest pair among the
  // capsules' end points, each pushed out by its radius (a capsule's extreme points lie on
  // its end spheres, so the pairwise maximum over end spheres is exact).
  double best = 0.0;
  const auto& ps = plan.parts;
  for (size_t i = 0; i < ps.size(); ++i) {
    const glm::dvec3 ei[2] = {ps[i].start, ps[i].end()};
    for (size_t j = i; j < ps.size(); ++j) {
      const glm::dvec3 ej[2] = {ps[j].start, ps[j].end()};
      for (const auto& a : ei)
        for (const auto& b : ej) best = std::max(best, glm::length(a - b) + ps[i].radius + ps[j].radius);
    }
  }
  return best;
}

int torso_from_distances(const std::vector<double>& mean_distance) {
  // Mirrored limbs (a reflected edge) are exactly as far from the centre of mass; their sums
  // differ only by rounding, which depends on the creature's orientation. A relative tie
  // tolerance lets the lowest index win, so the torso is the same wherever the body is placed.
  constexpr double kTie = 1e-9;
  int best = 0;
  for (size_t i = 1; i < mean_distance.size(); ++i)
    if (mean_distance[i] < mean_distance[size_t(best)] * (1.0 - kTie)) best = int(i);
  return best;
}

std::string validate_plan(const BodyPlan& plan) {
  if (plan.parts.empty()) return "body has no parts";
  if (!(plan.period > 0.0) || !std::isfinite(plan.period)) return "period must be positive";
  for (size_t i = 0; i < plan.parts.size(); ++i) {
    const PartPlan& p = plan.parts[i];
    const std::string at = "part " + std::to_string(i) + ": ";
    if (i == 0 ? p.parent != -1 : (p.parent < 0 || p.parent >= int(i))) return at + "bad parent";
    if (!(p.length > 0.0) || !(p.radius > 0.0) || !std::isfinite(p.length) || !std::isfinite(p.radius))
      return at + "size must be positive and finite";
    if (!finite(p.start) || !finite(p.rotation[0]) || !finite(p.rotation[1]) || !finite(p.rotation[2]))
      return at + "pose is not finite";
    if (i > 0 && !is_joint_type(p.joint)) return at + "joint type " + std::to_string(int(p.joint)) + " is unknown";
    for (int k = 0; k < kMaxJointDof; ++k) {
      if (!(p.range[k] >= 0.0) || p.range[k] > kPi) return at + "joint range outside [0, π]";
      const auto& c = p.motor[k].curve;
      if (c.count < kMinControlPoints || c.count > kMaxControlPoints) return at + "control point count outside 2-6";
      for (int j = 0; j < c.count; ++j)
        if (!(std::abs(c.points[j]) <= 1.0)) return at + "control point outside [-1, 1]";
    }
  }
  return "";
}

}  // namespace evo
