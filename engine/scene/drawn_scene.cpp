#include "scene/drawn_scene.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "scene/decorations.h"

namespace evo {

std::vector<int> shadow_casters(const RenderScene& scene, const glm::vec3& focus) {
  int only = -1;
  if (scene.creatures.size() > 1)
    for (size_t i = 0; i < scene.creatures.size() && only < 0; ++i)
      if (scene.creatures[i].selected) only = int(i);
  std::vector<int> casters;
  for (int i = 0; i < int(scene.capsules.size()); ++i) {
    const SceneCapsule& c = scene.capsules[size_t(i)];
    if (c.creature >= 0 && (scene.creatures.size() <= 1 || c.creature == only)) casters.push_back(i);
  }
  const std::vector<SceneCapsule>& caps = scene.capsules;
  std::sort(casters.begin(), casters.end(), [&](int a, int b) {
    return glm::distance(caps[size_t(a)].centre, focus) < glm::distance(caps[size_t(b)].centre, focus);
  });
  if (casters.size() > size_t(kMaxShadowCasters)) casters.resize(size_t(kMaxShadowCasters));
  return casters;
}

void build_drawn_scene(const RenderScene& scene, const glm::vec3& focus, DrawnScene* out) {
  out->capsules.assign(scene.capsules.begin(), scene.capsules.end());
  append_decorations(scene, &out->capsules);
  out->creatures.assign(scene.creatures.begin(), scene.creatures.end());
  // The decorations come after the scene's capsules, so these indices hold in out->capsules.
  out->shadow_casters = shadow_casters(scene, focus);
  out->floor_y = scene.floor_y;
  out->time = scene.time;
}

}  // namespace evo
