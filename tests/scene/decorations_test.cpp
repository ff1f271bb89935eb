// The path, its handles and the target marker as glowing capsules.
#include "scene/decorations.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {
namespace {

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

}  // namespace
}  // namespace evo
