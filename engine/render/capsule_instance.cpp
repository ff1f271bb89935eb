#include "render/capsule_instance.h"

#include <algorithm>

namespace evo {

void pack_capsule_instance(const SceneCapsule& c, bool selected, float* out) {
  const glm::vec3 x = c.rotation[0], y = c.rotation[1], z = c.rotation[2];
  const float v[kFloatsPerInstance] = {c.centre.x, c.centre.y, c.centre.z, c.radius,
                                       x.x,        x.y,        x.z,        c.length,
                                       y.x,        y.y,        y.z,        c.torso ? 1.0f : 0.0f,
                                       z.x,        z.y,        z.z,        c.emissive,
                                       c.colour.x, c.colour.y, c.colour.z, selected ? 1.0f : 0.0f};
  std::copy(v, v + kFloatsPerInstance, out);
}

}  // namespace evo
