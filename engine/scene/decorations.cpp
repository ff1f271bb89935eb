#include "scene/decorations.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace evo {

glm::mat3 frame_along(const glm::vec3& axis) {
  const glm::vec3 z = axis;
  // Cross with the world axis least parallel to z, so the frame never degenerates.
  const glm::vec3 helper = std::abs(z.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 x = glm::normalize(glm::cross(helper, z));
  const glm::vec3 y = glm::cross(z, x);
  return glm::mat3(x, y, z);
}

SceneCapsule segment_capsule(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec3& colour,
                             float emissive) {
  SceneCapsule c;
  const glm::vec3 d = b - a;
  const float len = glm::length(d);
  c.centre = 0.5f * (a + b);
  c.rotation = len > 1e-6f ? frame_along(d / len) : glm::mat3(1.0f);
  c.radius = radius;
  c.length = len;
  c.colour = colour;
  c.emissive = emissive;
  c.creature = -1;
  return c;
}

void append_decorations(const RenderScene& scene, std::vector<SceneCapsule>* out) {
  const std::vector<glm::vec3>& pts = scene.path.points;
  for (size_t i = 1; i < pts.size(); ++i)
    out->push_back(segment_capsule(pts[i - 1], pts[i], kPathRadius, kPathColour, 0.85f));
  if (scene.path.editing) {
    for (int i = 0; i < int(pts.size()); ++i) {
      const bool hot = (i == scene.path.highlighted);
      out->push_back(segment_capsule(pts[i], pts[i], hot ? 1.5f * kHandleRadius : kHandleRadius,
                                     hot ? kHighlightColour : kHandleColour, hot ? 1.0f : 0.6f));
    }
  } else if (!pts.empty()) {
    // The start is marked even when not editing: that is where a follower is placed.
    out->push_back(segment_capsule(pts.front(), pts.front(), kHandleRadius, kHandleColour, 0.6f));
  }
  if (scene.has_target) {
    const float pulse = 1.0f + 0.18f * std::sin(scene.time * 6.0f);
    out->push_back(segment_capsule(scene.target, scene.target, kTargetRadius * pulse, kTargetColour, 1.0f));
    const glm::vec3 foot{scene.target.x, scene.floor_y, scene.target.z};
    if (scene.target.y > scene.floor_y + 2.0f * kTargetRadius)
      out->push_back(segment_capsule(foot, scene.target, 0.008f, kTargetColour, 0.5f));
  }
}

}  // namespace evo
