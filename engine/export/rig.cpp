#include "export/rig.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace evo::exporter {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::dquat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// HSV (h in turns) to RGB, then to linear light (glTF base colours are linear).
glm::dvec3 hsv_linear(double h, double s, double v) {
  h -= std::floor(h);
  const double k[3] = {5.0, 3.0, 1.0};
  glm::dvec3 rgb;
  for (int i = 0; i < 3; ++i) {
    const double x = std::fmod(k[i] + h * 6.0, 6.0);
    const double c = v - v * s * std::max(0.0, std::min({x, 4.0 - x, 1.0}));
    rgb[i] = std::pow(c, 2.2);
  }
  return rgb;
}

}  // namespace

glm::dvec3 node_colour(int genome_node) {
  // Cool hues only (cyan to violet, 0.45-0.8 turns), so no limb is mistaken for the warm torso.
  constexpr double kGolden = 0.6180339887498949;
  const double f = std::fmod(genome_node * kGolden, 1.0);
  return hsv_linear(0.45 + 0.35 * f, 0.55, 0.85);
}

glm::dvec3 torso_colour() { return hsv_linear(0.06, 0.8, 0.95); }  // warm orange

PartPose pose_from_centre(const glm::dvec3& centre, const glm::dmat3& rotation, double length) {
  PartPose p;
  p.rotation = glm::normalize(glm::quat_cast(rotation));
  p.translation = centre - rotation[2] * (0.5 * length);
  return p;
}

Rig make_rig(const BodyPlan& plan, int torso, const std::string& name) {
  Rig rig;
  rig.name = name;
  rig.torso = torso;
  rig.parts.reserve(plan.parts.size());
  for (size_t i = 0; i < plan.parts.size(); ++i) {
    const PartPlan& p = plan.parts[i];
    RigPart r;
    r.name = int(i) == torso ? "torso" : "part_" + std::to_string(i);
    r.parent = p.parent;
    r.genome_node = p.genome_node;
    r.length = p.length;
    r.radius = p.radius;
    r.colour = int(i) == torso ? torso_colour() : node_colour(p.genome_node);
    r.rest.rotation = glm::normalize(glm::quat_cast(p.rotation));
    r.rest.translation = p.start;
    rig.parts.push_back(r);
  }
  return rig;
}

std::string validate(const Rig& rig, const std::vector<Clip>& clips) {
  const size_t n = rig.parts.size();
  if (n == 0) return "rig has no parts";
  if (rig.torso < 0 || size_t(rig.torso) >= n) return "torso index out of range";
  for (size_t i = 0; i < n; ++i) {
    const RigPart& p = rig.parts[i];
    const std::string where = "part " + std::to_string(i) + ": ";
    if (i == 0 ? p.parent != -1 : (p.parent < 0 || size_t(p.parent) >= i))
      return where + "parent must come before the part (and only part 0 is the root)";
    if (!(p.length > 0.0 && p.radius > 0.0 && std::isfinite(p.length) && std::isfinite(p.radius)))
      return where + "length and radius must be positive and finite";
    if (!finite(p.rest.translation) || !finite(p.rest.rotation) || !finite(p.colour))
      return where + "non-finite rest pose or colour";
    if (p.name.empty()) return where + "empty name";
    for (size_t j = 0; j < i; ++j)
      if (rig.parts[j].name == p.name) return where + "name '" + p.name + "' is not unique";
  }
  for (const Clip& c : clips) {
    const std::string where = "clip '" + c.name + "': ";
    if (c.name.empty()) return "clip with an empty name";
    if (c.times.size() < 2) return where + "needs at least two keys";
    if (c.poses.size() != c.times.size()) return where + "poses and times differ in count";
    if (!c.to_clip.empty() && c.to_clip.size() != c.times.size()) return where + "to_clip and times differ in count";
    for (size_t k = 0; k < c.times.size(); ++k) {
      if (!std::isfinite(c.times[k])) return where + "non-finite time";
      if (k > 0 && !(c.times[k] > c.times[k - 1])) return where + "times must increase";
      if (c.poses[k].size() != n) return where + "a key does not have one pose per part";
      for (const PartPose& p : c.poses[k])
        if (!finite(p.translation) || !finite(p.rotation)) return where + "non-finite pose";
    }
    if (c.times.front() < 0.0) return where + "times must start at or after 0";
  }
  return "";
}

}  // namespace evo::exporter
