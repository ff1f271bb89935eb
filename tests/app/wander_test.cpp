// The demo's wandering target.
#include "app/wander.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {
namespace {

TEST(WanderingTarget, StaysInItsDiscUnderItsSpeedAtItsHeightAndIsSeeded) {
  const glm::dvec3 centre(1.0, -0.4, 2.0);
  const WanderingTarget a(centre, 3.0, 0.5, 7), b(centre, 3.0, 0.5, 7), c(centre, 3.0, 0.5, 8);
  double farthest = 0.0, fastest = 0.0, apart = 0.0;
  const double dt = 0.05;
  glm::dvec3 last = a.at(0.0);
  for (double t = dt; t < 3600.0; t += dt) {
    const glm::dvec3 p = a.at(t);
    EXPECT_EQ(p.y, centre.y);
    farthest = std::max(farthest, glm::distance(p, centre));
    fastest = std::max(fastest, glm::distance(p, last) / dt);
    apart = std::max(apart, glm::distance(p, c.at(t)));
    ASSERT_EQ(p, b.at(t));  // the same seed, the same wander, bit for bit
    last = p;
  }
  EXPECT_LE(farthest, 3.0);
  EXPECT_GT(farthest, 1.5);  // it wanders: an hour covers most of the disc
  EXPECT_LE(fastest, 0.5 * (1.0 + 1e-6));
  EXPECT_GT(fastest, 0.2);
  EXPECT_GT(apart, 1.0);  // another seed, another wander
}

}  // namespace
}  // namespace evo
