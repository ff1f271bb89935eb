// Colours, baked textures, decorations and scenery: the pure parts of the look.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "scene/decorations.h"
#include "scene/fill.h"
#include "scene/palette.h"
#include "scene/procedural.h"
#include "scene/tank_decor.h"
#include "sim/sim_fixtures.h"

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

// Mean absolute difference between columns a and b of one channel.
double column_diff(const std::vector<uint8_t>& t, int size, int channels, int a, int b, int ch,
                   size_t frame_offset = 0) {
  double s = 0.0;
  for (int y = 0; y < size; ++y)
    s += std::abs(int(t[frame_offset + (size_t(y) * size + a) * channels + ch]) -
                  int(t[frame_offset + (size_t(y) * size + b) * channels + ch]));
  return s / size;
}

TEST(Procedural, TexturesTileAcrossTheirEdges) {
  // Across the wrap (last column to first) the change is like any neighbouring columns'.
  const Texture2D noise = bake_noise(64, 4, 3);
  const double inner = column_diff(noise.texels, 64, 1, 30, 31, 0);
  EXPECT_LT(column_diff(noise.texels, 64, 1, 63, 0, 0), 3.0 * inner + 1.0);
  EXPECT_GT(column_diff(noise.texels, 64, 1, 0, 32, 0), inner);  // and it does vary

  const Texture2D sand = bake_sand(64, 5);
  for (int ch : {0, 3})
    EXPECT_LT(column_diff(sand.texels, 64, 4, 63, 0, ch), 3.0 * column_diff(sand.texels, 64, 4, 30, 31, ch) + 2.0);
  for (size_t i = 1; i < sand.texels.size(); i += 4) EXPECT_GT(sand.texels[i], 160);  // normals up

  const Texture3D c = bake_caustics(64, 4, 4, 9);
  ASSERT_EQ(c.texels.size(), 64u * 64u * 4u);
  EXPECT_LT(column_diff(c.texels, 64, 1, 63, 0, 0), 3.0 * column_diff(c.texels, 64, 1, 30, 31, 0) + 2.0);
  int bright = 0, dark = 0;
  for (uint8_t v : c.texels) {
    if (v > 150) ++bright;
    if (v < 60) ++dark;
  }
  EXPECT_GT(bright, 0);                       // filaments
  EXPECT_GT(dark, int(c.texels.size()) / 3);  // and mostly dark cells between them
}

TEST(Procedural, ACausticSliceBlendsTheTwoNearestFramesAsGlsLinearFilterDoes) {
  Texture3D t;
  t.size = 2;
  t.frames = 4;
  // Frame f's texels are 10 f, 10 f + 1, ...: each frame and texel tell apart.
  for (int f = 0; f < 4; ++f)
    for (int i = 0; i < 4; ++i) t.texels.push_back(uint8_t(10 * f + i));
  uint8_t out[8] = {};
  auto slice = [&](double loop, int stride = 1) {
    std::fill(out, out + 8, uint8_t(255));
    caustic_slice(t, loop, out, stride);
  };
  slice(2.5 / 4.0);  // frame 2's centre: frame 2 exactly
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{20, 21, 22, 23}));
  slice(3.0 / 4.0);  // half way from frame 2's centre to frame 3's
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{25, 26, 27, 28}));
  slice(0.0);  // the loop's start is half way from the last frame back to the first
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{15, 16, 17, 18}));
  slice(-1.0 + 0.75 / 4.0);  // a quarter of the way from frame 0 to frame 1, a loop earlier
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{3, 4, 5, 6}));  // 2.5 + texel, rounded up
  slice(7.0 + 0.75 / 4.0);                                                            // and seven loops later
  EXPECT_EQ(out[0], 3);
  slice(2.5 / 4.0, 2);  // every other byte: the others untouched
  EXPECT_EQ(std::vector<uint8_t>(out, out + 8), (std::vector<uint8_t>{20, 255, 21, 255, 22, 255, 23, 255}));
}

TEST(Decorations, SegmentsAndFramesAreExact) {
  const glm::vec3 a{1, 2, 3}, b{1, 2, 5};
  const SceneCapsule c = segment_capsule(a, b, 0.1f, kPathColour, 0.5f);
  EXPECT_EQ(c.centre, glm::vec3(1, 2, 4));
  EXPECT_FLOAT_EQ(c.length, 2.0f);
  EXPECT_NEAR(glm::distance(c.rotation[2], glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  for (const glm::vec3& axis : {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(1, 2, 3))}) {
    const glm::mat3 f = frame_along(axis);
    EXPECT_NEAR(glm::dot(f[0], f[1]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(f[0]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::cross(f[0], f[1]), f[2]), 1.0f, 1e-5f);  // right-handed
    EXPECT_EQ(f[2], axis);
  }
}

TEST(Decorations, PathHandlesAndTargetMarker) {
  RenderScene s;
  s.path.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 1}};
  std::vector<SceneCapsule> out;
  append_decorations(s, &out);
  EXPECT_EQ(out.size(), 3u);  // 2 segments + the start marker
  s.path.editing = true;
  s.path.highlighted = 2;
  s.has_target = true;
  s.target = {1, 0, 0};
  s.floor_y = -2;
  out.clear();
  append_decorations(s, &out);
  EXPECT_EQ(out.size(), 2u + 3u + 2u);      // segments, handles, target and its line to the sand
  EXPECT_GT(out[4].radius, out[3].radius);  // the highlighted handle is larger
  for (const SceneCapsule& c : out) EXPECT_EQ(c.creature, -1);
}

TEST(TankDecor, DeterministicClearOfThePathAndInsideTheRadius) {
  DecorSettings ds;
  std::vector<glm::vec3> clear = {{0, 0, 0}, {4, 0, 0}};
  std::vector<SceneCapsule> a, b;
  append_decor({1, 0, 1}, -2.0f, 3.0f, clear, ds, &a);
  append_decor({1, 0, 1}, -2.0f, 3.0f, clear, ds, &b);
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].centre, b[i].centre);
  for (const SceneCapsule& c : a) {
    EXPECT_EQ(c.creature, -1);
    EXPECT_LT(std::hypot(c.centre.x - 1.0f, c.centre.z - 1.0f), ds.radius + 2.0f);
    for (const glm::vec3& p : clear) EXPECT_GT(std::hypot(c.centre.x - p.x, c.centre.z - p.z), ds.keep_clear - 1.5f);
    EXPECT_GT(c.centre.y, -2.0f - c.radius);  // on the sand, not under it
    EXPECT_LT(c.centre.y, -2.0f + 2.0f);      // and low: never up at swimming depth
  }
}

TEST(SceneFill, OneCapsulePerPartTheTorsoMarkedAndNodeColours) {
  const BodyPlan plan = test_fish();
  RenderScene s;
  CreatureLook look = look_for(plan, 3);
  look.selected = true;
  EXPECT_EQ(add_body_plan(s, plan, look), 0);
  ASSERT_EQ(s.capsules.size(), plan.parts.size());
  int torsos = 0;
  for (const SceneCapsule& c : s.capsules) torsos += c.torso;
  EXPECT_EQ(torsos, 1);
  // Masses 56.5, 25.3 and 14.2 kg put the centre of mass at z = 0.259 m: the first tail
  // segment's centre (z = 0.5) is 0.241 m from it, the body's (z = 0) 0.259 m.
  EXPECT_EQ(rest_pose_torso(plan), 1);
  EXPECT_TRUE(s.capsules[1].torso);
  ASSERT_EQ(s.creatures.size(), 1u);
  EXPECT_TRUE(s.creatures[0].selected);
  for (size_t i = 0; i < plan.parts.size(); ++i) {
    const PartPlan& p = plan.parts[i];
    EXPECT_NEAR(glm::distance(s.capsules[i].centre, glm::vec3(p.centre())), 0.0f, 1e-6f);
    // The extent holds every part's far end.
    EXPECT_LE(glm::distance(glm::vec3(p.end()), s.creatures[0].centre_of_mass),
              s.creatures[0].extent + float(p.radius) + 1e-5f);
    EXPECT_EQ(s.capsules[i].colour, node_colour(look.base_colour, p.genome_node));
  }
}

}  // namespace
}  // namespace evo
