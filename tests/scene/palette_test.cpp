// Colours: a hue per creature, a shade per genome node, none of them the water's.
#include "scene/palette.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {
namespace {

float hue_of(const glm::vec3& c) {
  const float mx = std::max({c.x, c.y, c.z}), mn = std::min({c.x, c.y, c.z}), d = mx - mn;
  if (d < 1e-6f) return 0.0f;
  float h;
  if (mx == c.x) h = std::fmod((c.y - c.z) / d + 6.0f, 6.0f);
  else if (mx == c.y) h = (c.z - c.x) / d + 2.0f;
  else h = (c.x - c.y) / d + 4.0f;
  return h / 6.0f;
}

TEST(Palette, HsvPrimariesAndCreatureHuesAvoidTheWater) {
  EXPECT_EQ(hsv_to_rgb(0.0f, 1.0f, 1.0f), glm::vec3(1, 0, 0));
  const glm::vec3 g = hsv_to_rgb(1.0f / 3.0f, 1.0f, 1.0f);
  EXPECT_NEAR(g.x, 0.0f, 1e-5f);
  EXPECT_NEAR(g.y, 1.0f, 1e-5f);
  EXPECT_EQ(hsv_to_rgb(0.5f, 0.0f, 0.4f), glm::vec3(0.4f));
  for (uint64_t id = 0; id < 300; ++id) {
    const float h = hue_of(creature_colour(id));
    EXPECT_FALSE(h > 0.42f && h < 0.68f) << "id " << id << " hue " << h;  // no cyan-blue
  }
}

TEST(Palette, NodeShadesKeepTheBaseForNodeZeroAndDifferOtherwise) {
  const glm::vec3 base = creature_colour(7);
  EXPECT_EQ(node_colour(base, 0), base);
  for (int n = 1; n < 6; ++n) {
    const glm::vec3 c = node_colour(base, n);
    EXPECT_GT(glm::distance(c, base), 0.02f) << n;
    const float dh = std::abs(hue_of(c) - hue_of(base));
    EXPECT_LT(std::min(dh, 1.0f - dh), 0.15f) << n;  // the creature's hue band (hue wraps)
  }
}

}  // namespace
}  // namespace evo
