// Scenery on the sand: seeded, clear of the path, within its radius.
#include "scene/tank_decor.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {
namespace {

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

}  // namespace
}  // namespace evo
