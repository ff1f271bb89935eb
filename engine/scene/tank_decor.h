#pragma once
// Scenery on the sand: boulders and swaying seaweed, placed by a hash of a world grid so the
// same spot always holds the same thing (the tank is endless; only what is near the camera is
// made). Capsules with creature = -1: drawn and lit, never casting the creature shadows.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace evo {

struct DecorSettings {
  float cell = 5.0f;        // m: one candidate spot per grid cell
  float radius = 26.0f;     // m around the centre
  float keep_clear = 2.5f;  // m: nothing closer than this to `clear` points (the path)
  uint64_t seed = 0xDEC0;
};

// Appends the scenery around `centre` (its x, z) on the sand at floor_y. Seaweed sways with
// `time`. Spots within keep_clear of any point of `clear` stay empty, so the path and the
// creature's start are never hidden in a weed bed.
void append_decor(const glm::vec3& centre, float floor_y, float time, const std::vector<glm::vec3>& clear,
                  const DecorSettings& settings, std::vector<SceneCapsule>* out);

}  // namespace evo
