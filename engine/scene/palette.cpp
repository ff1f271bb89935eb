#include "scene/palette.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "core/rng.h"

namespace evo {

glm::vec3 hsv_to_rgb(float h, float s, float v) {
  h = h - std::floor(h);
  const float k = h * 6.0f;
  const int sector = std::min(int(k), 5);
  const float f = k - float(sector);
  const float p = v * (1.0f - s), q = v * (1.0f - s * f), t = v * (1.0f - s * (1.0f - f));
  switch (sector) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

namespace {
// Reef hues (turns): coral, orange, gold, lime, magenta, violet, rose. Cyan-blue (0.45-0.65)
// is left out: it would melt into the water's own colour through the fog.
constexpr float kHues[] = {0.01f, 0.07f, 0.13f, 0.25f, 0.87f, 0.77f, 0.95f};
constexpr int kHueCount = int(sizeof(kHues) / sizeof(kHues[0]));
}  // namespace

glm::vec3 creature_colour(uint64_t id) {
  const uint64_t mix = splitmix64(id);
  const float hue = kHues[id % kHueCount] + 0.02f * (float((mix >> 8) & 0xff) / 255.0f - 0.5f);
  const float sat = 0.70f + 0.15f * float((mix >> 16) & 0xff) / 255.0f;
  return hsv_to_rgb(hue, sat, 0.92f);
}

glm::vec3 node_colour(const glm::vec3& base, int node) {
  if (node <= 0) return base;
  // Recover the base's hue, then alternate small hue steps either side and darker shades.
  const float mx = std::max({base.x, base.y, base.z}), mn = std::min({base.x, base.y, base.z});
  const float d = mx - mn;
  float h = 0.0f;
  if (d > 1e-6f) {
    if (mx == base.x) h = std::fmod((base.y - base.z) / d + 6.0f, 6.0f) / 6.0f;
    else if (mx == base.y) h = ((base.z - base.x) / d + 2.0f) / 6.0f;
    else h = ((base.x - base.y) / d + 4.0f) / 6.0f;
  }
  const float s = mx > 0.0f ? d / mx : 0.0f;
  const float side = (node % 2 == 1) ? 1.0f : -1.0f;
  const float step = float((node + 1) / 2);
  const float hue = h + side * 0.035f * step;
  const float value = std::clamp(mx * (1.0f - 0.12f * float(node % 3)), 0.25f, 1.0f);
  const float sat = std::clamp(s * (1.0f - 0.08f * float(node % 4)), 0.0f, 1.0f);
  return hsv_to_rgb(hue, sat, value);
}

}  // namespace evo
