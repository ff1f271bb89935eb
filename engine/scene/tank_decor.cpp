#include "scene/tank_decor.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/rng.h"
#include "scene/decorations.h"
#include "scene/palette.h"

namespace evo {

namespace {

float unit(uint64_t h, int k) { return float((h >> (8 * k)) & 0xff) / 255.0f; }

void boulders(const glm::vec3& at, uint64_t h, std::vector<SceneCapsule>* out) {
  const int count = 1 + int(h % 3);
  for (int i = 0; i < count; ++i) {
    const uint64_t hi = splitmix64(h + uint64_t(i));
    const float r = 0.25f + 0.55f * unit(hi, 0) * (i == 0 ? 1.0f : 0.6f);
    const glm::vec3 offset{(unit(hi, 1) - 0.5f) * 1.4f, 0.0f, (unit(hi, 2) - 0.5f) * 1.4f};
    // Grey-brown stone, a little green from algae on some.
    const glm::vec3 colour =
        hsv_to_rgb(0.08f + 0.12f * unit(hi, 3), 0.18f + 0.2f * unit(hi, 4), 0.32f + 0.18f * unit(hi, 5));
    SceneCapsule c = segment_capsule(at + offset, at + offset, r, colour, 0.0f);
    c.centre.y += r * 0.35f;  // sunk about a third into the sand
    out->push_back(c);
  }
}

void seaweed(const glm::vec3& at, uint64_t h, float time, std::vector<SceneCapsule>* out) {
  const int stalks = 2 + int(h % 4);
  for (int s = 0; s < stalks; ++s) {
    const uint64_t hs = splitmix64(h ^ (uint64_t(s) * 0x9E37ull));
    glm::vec3 p = at + glm::vec3((unit(hs, 0) - 0.5f) * 0.9f, 0.0f, (unit(hs, 1) - 0.5f) * 0.9f);
    const int segments = 4 + int(hs % 3);
    const float seg_len = 0.14f + 0.08f * unit(hs, 2);
    const float phase = 6.2832f * unit(hs, 3);
    const glm::vec3 colour =
        hsv_to_rgb(0.22f + 0.10f * unit(hs, 4), 0.55f + 0.25f * unit(hs, 5), 0.35f + 0.25f * unit(hs, 6));
    float radius = 0.055f + 0.02f * unit(hs, 7);
    for (int k = 0; k < segments; ++k) {
      // The sway grows towards the tip and travels up the stalk like a slow wave.
      const float bend = 0.18f * float(k + 1) / float(segments);
      const float sway = std::sin(time * 0.9f + phase - 0.55f * float(k));
      const glm::vec3 dir =
          glm::normalize(glm::vec3(bend * sway, 1.0f, 0.6f * bend * std::cos(time * 0.7f + phase - 0.5f * float(k))));
      const glm::vec3 q = p + dir * seg_len;
      out->push_back(segment_capsule(p, q, radius, colour, 0.0f));
      p = q;
      radius *= 0.88f;
    }
  }
}

}  // namespace

void append_decor(const glm::vec3& centre, float floor_y, float time, const std::vector<glm::vec3>& clear,
                  const DecorSettings& settings, std::vector<SceneCapsule>* out) {
  const int reach = int(std::ceil(settings.radius / settings.cell));
  const int cx = int(std::floor(centre.x / settings.cell));
  const int cz = int(std::floor(centre.z / settings.cell));
  for (int j = cz - reach; j <= cz + reach; ++j)
    for (int i = cx - reach; i <= cx + reach; ++i) {
      const uint64_t h = stream_seed(settings.seed, uint64_t(int64_t(i)), uint64_t(int64_t(j)));
      const float kind = unit(h, 7);
      if (kind > 0.45f) continue;  // most cells are bare sand
      const glm::vec3 at{(float(i) + 0.2f + 0.6f * unit(h, 5)) * settings.cell, floor_y,
                         (float(j) + 0.2f + 0.6f * unit(h, 6)) * settings.cell};
      if (std::hypot(at.x - centre.x, at.z - centre.z) > settings.radius) continue;
      bool blocked = false;
      for (const glm::vec3& c : clear)
        if (std::hypot(at.x - c.x, at.z - c.z) < settings.keep_clear) {
          blocked = true;
          break;
        }
      if (blocked) continue;
      if (kind < 0.2f) boulders(at, h, out);
      else seaweed(at, h, time, out);
    }
}

}  // namespace evo
