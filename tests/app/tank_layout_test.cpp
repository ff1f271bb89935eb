// Lanes for a generation in the tank that keep the bodies apart wherever they swim.
#include "app/tank_layout.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace evo {
namespace {

// Extents 0.2-0.8 m in no order: rows of different sizes.
std::vector<float> mixed_extents(int count) {
  std::vector<float> e;
  for (int i = 0; i < count; ++i) e.push_back(0.2f + 0.6f * float((i * 7) % 11) / 10.0f);
  return e;
}

TEST(TankLayout, GivesEveryCreatureALaneAndNoTwoLanesOverlap) {
  for (int count : {1, 2, 7, 16, 60}) {
    const std::vector<float> extents = mixed_extents(count);
    const TankLayout t = lay_out_tank(extents);
    ASSERT_EQ(int(t.centres.size()), count);
    ASSERT_EQ(int(t.extents.size()), count);
    EXPECT_GE(t.columns * t.rows, count);
    EXPECT_LT((t.rows - 1) * t.columns, count);  // no empty row
    for (size_t i = 0; i < size_t(count); ++i) {
      EXPECT_GE(t.extents[i], extents[i]);  // the lane holds its body
      const size_t row = i / size_t(t.columns);
      for (size_t j = row * size_t(t.columns); j < std::min(size_t(count), (row + 1) * size_t(t.columns)); ++j)
        EXPECT_EQ(t.extents[i], t.extents[j]);  // a row's lanes are alike
      EXPECT_FLOAT_EQ(t.lane_length(i), kLaneLengthExtents * t.extents[i]);
      EXPECT_FLOAT_EQ(t.lane_width(i), kLaneWidthExtents * t.extents[i]);
      for (size_t j = i + 1; j < size_t(count); ++j) {
        // Lane rectangles are disjoint: apart in x by their half lengths or in z by their half widths.
        const glm::vec3 d = glm::abs(t.centres[i] - t.centres[j]);
        EXPECT_TRUE(d.x >= 0.5f * (t.lane_length(i) + t.lane_length(j)) - 1e-4f ||
                    d.z >= 0.5f * (t.lane_width(i) + t.lane_width(j)) - 1e-4f)
            << count << ": " << i << ", " << j;
      }
      // Every lane's corners are inside the circle the camera frames.
      for (float sx : {-0.5f, 0.5f})
        for (float sz : {-0.5f, 0.5f}) {
          const glm::vec3 corner = t.centres[i] + glm::vec3(sx * t.lane_length(i), 0, sz * t.lane_width(i));
          EXPECT_LE(glm::distance(corner, t.middle), t.radius + 1e-4f);
        }
    }
  }
  // 16 long lanes of one size make a grid about as deep as it is wide.
  const TankLayout t = lay_out_tank(16, 0.5f);
  const float w = float(t.columns) * t.lane_length(0), d = float(t.rows) * t.lane_width(0);
  EXPECT_GT(w / d, 0.6f);
  EXPECT_LT(w / d, 1.7f);
  // A row of small bodies is not spread by a big one elsewhere.
  std::vector<float> e(6, 0.2f);
  e[5] = 1.0f;
  const TankLayout u = lay_out_tank(e);
  ASSERT_EQ(u.columns, 2);
  EXPECT_FLOAT_EQ(u.extents[0], 0.2f);
  EXPECT_FLOAT_EQ(u.extents[4], 1.0f);
}

TEST(TankLayout, BodiesWrappedIntoTheirLanesStayApartWhereverTheySwim) {
  const std::vector<float> extents = mixed_extents(12);
  const TankLayout t = lay_out_tank(extents);
  // Centres thrown far and wide (several lane lengths), each wrapped back into its lane.
  std::vector<glm::vec3> bodies;
  for (size_t i = 0; i < t.centres.size(); ++i) {
    const glm::vec3 reach = lane_reach(t, i);
    ASSERT_GT(reach.x, 0.0f);
    ASSERT_GT(reach.z, 0.0f);
    const float k = float(i) + 1.0f;
    const glm::vec3 offset(std::sin(7.1f * k) * 5.0f * t.lane_length(i), 0.0f,
                           std::cos(3.3f * k) * 4.0f * t.lane_width(i));
    const glm::vec3 wrapped = offset + wrap_into_lane(offset, t, i);
    EXPECT_LE(std::fabs(wrapped.x), reach.x + 1e-4f);
    EXPECT_LE(std::fabs(wrapped.z), reach.z + 1e-4f);
    bodies.push_back(t.centres[i] + wrapped);
  }
  // Each body's sphere (its own extent) keeps the margin from every other's.
  for (size_t i = 0; i < bodies.size(); ++i)
    for (size_t j = i + 1; j < bodies.size(); ++j)
      EXPECT_GE(glm::distance(bodies[i], bodies[j]),
                extents[i] + extents[j] + kLaneMarginExtents * (t.extents[i] + t.extents[j]) - 1e-4f);
  // Past the front it comes in at the back, the same distance on; inside nothing moves.
  const glm::vec3 reach = lane_reach(t, 0);
  EXPECT_EQ(wrap_into_lane(glm::vec3(0.5f * reach.x, 0.0f, -0.5f * reach.z), t, 0), glm::vec3(0.0f));
  const glm::vec3 past(reach.x + 0.01f, 0.0f, 0.0f);
  EXPECT_NEAR((past + wrap_into_lane(past, t, 0)).x, -reach.x + 0.01f, 1e-5f);
  const glm::vec3 side(0.0f, 0.0f, -reach.z - 0.02f);
  EXPECT_NEAR((side + wrap_into_lane(side, t, 0)).z, reach.z - 0.02f, 1e-5f);
}

}  // namespace
}  // namespace evo
