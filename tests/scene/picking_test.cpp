// The pointer's ray against the capsules of a scene, for hovering and clicking creatures.
#include "scene/picking.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

#include "scene/decorations.h"
#include "scene/fill.h"

namespace evo {
namespace {

Ray ray(glm::vec3 origin, glm::vec3 direction) { return Ray{origin, glm::normalize(direction)}; }

TEST(Picking, ARayMeetsACapsuleWhereItsSurfaceIs) {
  const glm::vec3 a(-1, 0, 0), b(1, 0, 0);
  const float r = 0.5f;
  // Square on to the side, and end on into a cap.
  EXPECT_NEAR(ray_capsule(ray({0.3f, 0, 5}, {0, 0, -1}), a, b, r), 4.5f, 1e-5f);
  EXPECT_NEAR(ray_capsule(ray({3, 0, 0}, {-1, 0, 0}), a, b, r), 1.5f, 1e-5f);
  // Off the side of the cylinder by 0.3 of the radius: sqrt(r^2 - 0.3^2) short of the axis.
  EXPECT_NEAR(ray_capsule(ray({0, 0.3f, 5}, {0, 0, -1}), a, b, r), 5.0f - 0.4f, 1e-5f);
  // Beyond the segment's end the cap is a sphere: x = 1.3 passes 0.3 from b.
  EXPECT_NEAR(ray_capsule(ray({1.3f, 0, 5}, {0, 0, -1}), a, b, r), 5.0f - 0.4f, 1e-5f);
  // Oblique: wherever it hits, the point is on the surface (radius from the segment).
  for (float k = -2.0f; k <= 2.0f; k += 0.25f) {
    const Ray q = ray({k, 4, 3}, {-0.2f * k, -4, -3.2f});
    const float t = ray_capsule(q, a, b, r);
    if (t < 0.0f) continue;
    const glm::vec3 p = q.origin + t * q.direction;
    const float s = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
    EXPECT_NEAR(glm::distance(p, a + s * (b - a)), r, 1e-4f) << k;
  }
  // Misses: past the side, past the cap, pointing away; from inside: 0.
  EXPECT_LT(ray_capsule(ray({0, 0.51f, 5}, {0, 0, -1}), a, b, r), 0.0f);
  EXPECT_LT(ray_capsule(ray({1.51f, 0, 5}, {0, 0, -1}), a, b, r), 0.0f);
  EXPECT_LT(ray_capsule(ray({0, 0, 5}, {0, 0, 1}), a, b, r), 0.0f);
  EXPECT_EQ(ray_capsule(ray({0.9f, 0.1f, 0}, {0, 0, 1}), a, b, r), 0.0f);
  // A sphere (a == b).
  EXPECT_NEAR(ray_capsule(ray({-1, 0, 5}, {0, 0, -1}), a, a, r), 4.5f, 1e-5f);
  EXPECT_LT(ray_capsule(ray({0, 0, 5}, {0, 0, -1}), a, a, r), 0.0f);
}

TEST(Picking, ThePointerFindsTheNearestCreatureAndSeesThroughScenery) {
  RenderScene s;
  s.creatures.resize(2);
  s.capsules.push_back(segment_capsule({-1, 0, -3}, {1, 0, -3}, 0.3f, glm::vec3(1), 0.0f));  // far
  s.capsules.back().creature = 0;
  s.capsules.push_back(segment_capsule({-1, 0, 0}, {1, 0, 0}, 0.3f, glm::vec3(1), 0.0f));  // near
  s.capsules.back().creature = 1;
  s.capsules.push_back(segment_capsule({-1, 0, 2}, {1, 0, 2}, 0.5f, glm::vec3(1), 0.0f));  // weed
  s.capsules.back().creature = -1;
  float d = 0.0f;
  EXPECT_EQ(pick_creature(ray({0, 0, 5}, {0, 0, -1}), s, &d), 1);
  EXPECT_NEAR(d, 4.7f, 1e-4f);
  EXPECT_EQ(pick_creature(ray({0, 0, -1}, {0, 0, -1}), s, &d), 0);  // behind the near one
  EXPECT_NEAR(d, 1.7f, 1e-4f);
  EXPECT_EQ(pick_creature(ray({0, 2, 5}, {0, 0, -1}), s, &d), -1);
  EXPECT_EQ(d, -1.0f);
}

}  // namespace
}  // namespace evo
