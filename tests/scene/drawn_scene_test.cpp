// The finished list of what is drawn: decorations appended after the scene's capsules, the
// shadow casters chosen as the renderer's near-sand pass expects them.
#include "scene/drawn_scene.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

#include "scene/decorations.h"

namespace evo {
namespace {

SceneCapsule part(int creature, const glm::vec3& centre) {
  SceneCapsule c;
  c.creature = creature;
  c.centre = centre;
  return c;
}

// The ends of a capsule's axis: where a path segment starts and stops.
glm::vec3 axis_start(const SceneCapsule& c) { return c.centre - c.rotation[2] * (0.5f * c.length); }
glm::vec3 axis_end(const SceneCapsule& c) { return c.centre + c.rotation[2] * (0.5f * c.length); }

TEST(ShadowCasters, ALoneCreaturesPartsCastNearestTheFocusFirstAndSceneryNever) {
  RenderScene s;
  s.creatures.resize(1);  // alone it casts whether selected or not
  s.capsules = {part(0, {3, 0, 0}), part(-1, {0.1f, 0, 0}), part(0, {1, 0, 0}), part(0, {-2, 0, 0})};
  const std::vector<int> casters = shadow_casters(s, glm::vec3(0.0f));
  EXPECT_EQ(casters, (std::vector<int>{2, 3, 0}));  // 1 m, 2 m, 3 m from the focus; the rock not at all
  // Another focus, another order.
  EXPECT_EQ(shadow_casters(s, glm::vec3(4, 0, 0)), (std::vector<int>{0, 2, 3}));
}

TEST(ShadowCasters, InACrowdOnlyTheSelectedCreatureCasts) {
  RenderScene s;
  s.creatures.resize(3);
  s.capsules = {part(0, {0, 0, 0}), part(1, {5, 0, 0}), part(2, {1, 0, 0}), part(1, {4, 0, 0}), part(-1, {0, 0, 0})};
  EXPECT_TRUE(shadow_casters(s, glm::vec3(0.0f)).empty());  // nobody selected: no shadows
  s.creatures[1].selected = true;
  EXPECT_EQ(shadow_casters(s, glm::vec3(0.0f)), (std::vector<int>{3, 1}));
}

TEST(ShadowCasters, NoMoreThanTheShaderHoldsAndThoseTheNearest) {
  RenderScene s;
  s.creatures.resize(1);
  const int parts = kMaxShadowCasters + 5;
  for (int i = 0; i < parts; ++i) s.capsules.push_back(part(0, {float(parts - i), 0, 0}));  // farthest first
  const std::vector<int> casters = shadow_casters(s, glm::vec3(0.0f));
  ASSERT_EQ(int(casters.size()), kMaxShadowCasters);
  for (int k = 0; k < kMaxShadowCasters; ++k) EXPECT_EQ(casters[size_t(k)], parts - 1 - k);  // 1 m, 2 m, ...
}

TEST(DrawnScene, TheScenesCapsulesThenThePathWithItsPointsAndTheTargetMarker) {
  RenderScene s;
  s.creatures.resize(2);
  s.creatures[0].selected = true;
  s.capsules = {part(0, {0, 1, 0}), part(1, {2, 1, 0}), part(-1, {5, -2, 5})};
  s.path.points = {{0, 0, 0}, {2, 0, 0}, {2, 1, 2}};
  s.has_target = true;
  s.target = {2, 1, 2};
  s.floor_y = -2.0f;
  s.time = 1.25f;
  DrawnScene d;
  build_drawn_scene(s, glm::vec3(0, 1, 0), &d);

  // 3 of the scene's, 2 path segments, the start marker, the target and its line to the sand.
  ASSERT_EQ(d.capsules.size(), 3u + 2u + 1u + 2u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(d.capsules[i].centre, s.capsules[i].centre);
  for (size_t i = 0; i < 2; ++i) {
    const SceneCapsule& seg = d.capsules[3 + i];
    EXPECT_EQ(seg.creature, -1);
    EXPECT_FLOAT_EQ(seg.radius, kPathRadius);
    EXPECT_LT(glm::distance(axis_start(seg), s.path.points[i]), 1e-5f);
    EXPECT_LT(glm::distance(axis_end(seg), s.path.points[i + 1]), 1e-5f);
  }
  EXPECT_FLOAT_EQ(d.capsules[3].length, 2.0f);
  EXPECT_FLOAT_EQ(d.capsules[4].length, std::sqrt(5.0f));
  EXPECT_EQ(d.capsules[5].centre, s.path.points[0]);  // where a follower starts
  EXPECT_FLOAT_EQ(d.capsules[5].length, 0.0f);
  EXPECT_EQ(d.capsules[6].centre, s.target);
  EXPECT_EQ(d.capsules[6].colour, kTargetColour);
  EXPECT_LT(glm::distance(axis_start(d.capsules[7]), glm::vec3(2, -2, 2)), 1e-5f);  // down to the sand
  EXPECT_LT(glm::distance(axis_end(d.capsules[7]), s.target), 1e-5f);

  // Only the selected creature's part casts, and the index holds in the finished list.
  ASSERT_EQ(d.shadow_casters, (std::vector<int>{0}));
  EXPECT_EQ(d.capsules[size_t(d.shadow_casters[0])].creature, 0);
  ASSERT_EQ(d.creatures.size(), 2u);
  EXPECT_TRUE(d.creatures[0].selected);
  EXPECT_FALSE(d.creatures[1].selected);
  EXPECT_EQ(d.floor_y, -2.0f);
  EXPECT_EQ(d.time, 1.25f);
}

TEST(DrawnScene, BuildingAgainReplacesTheLastFrameAndLeavesTheSceneAlone) {
  RenderScene s;
  s.creatures.resize(1);
  s.capsules = {part(0, {0, 0, 0})};
  s.path.points = {{0, 0, 0}, {1, 0, 0}};
  DrawnScene d;
  build_drawn_scene(s, glm::vec3(0.0f), &d);
  const size_t first = d.capsules.size();
  EXPECT_EQ(first, 1u + 1u + 1u);  // the part, a segment, the start marker
  build_drawn_scene(s, glm::vec3(0.0f), &d);
  EXPECT_EQ(d.capsules.size(), first);
  EXPECT_EQ(s.capsules.size(), 1u);  // the decorations went into the drawn list only
  s.path.points.clear();
  s.capsules.clear();
  s.creatures.clear();
  build_drawn_scene(s, glm::vec3(0.0f), &d);
  EXPECT_TRUE(d.capsules.empty());
  EXPECT_TRUE(d.creatures.empty());
  EXPECT_TRUE(d.shadow_casters.empty());
}

}  // namespace
}  // namespace evo
