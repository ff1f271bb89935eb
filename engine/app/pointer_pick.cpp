#include "app/pointer_pick.h"

#include <glm/geometric.hpp>

namespace evo {

std::optional<glm::vec3> pointer_on_water(const OrbitCamera& camera, float px, float py, float width, float height,
                                          float depth) {
  const Ray ray = camera.pixel_ray(px, py, width, height);
  glm::vec3 hit;
  if (!intersect_plane_y(ray, depth, &hit)) return std::nullopt;
  if (glm::distance(hit, ray.origin) > kMaxPointerReach) return std::nullopt;
  return hit;
}

}  // namespace evo
