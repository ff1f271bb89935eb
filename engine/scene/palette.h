#pragma once
// Colours for creatures: one hue per creature, a shade per genome node, so copies of the same
// node (a recursive tail, a mirrored fin pair) share a colour and the genome shows in the body.
#include <cstdint>

#include <glm/vec3.hpp>

namespace evo {

// h in [0, 1) turns, s and v in [0, 1]; returns sRGB in [0, 1].
glm::vec3 hsv_to_rgb(float h, float s, float v);

// The base colour of creature `id` (any integer, e.g. an individual's id or rank): warm and
// saturated reef colours that stand out against blue water, never blue-green themselves.
glm::vec3 creature_colour(uint64_t id);

// The colour of a part made from genome node `node` of a creature with base colour `base`:
// node 0 keeps the base, further nodes step around a narrow hue band and in lightness.
glm::vec3 node_colour(const glm::vec3& base, int node);

}  // namespace evo
