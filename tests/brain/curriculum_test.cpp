#include "brain/curriculum.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Radius of the circle through three consecutive points (infinite when they are in line).
double circumradius(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double ab = glm::length(b - a), bc = glm::length(c - b), ca = glm::length(a - c);
  const double area2 = glm::length(glm::cross(b - a, c - a));
  return area2 < 1e-12 ? 1e300 : ab * bc * ca / (2.0 * area2);
}

TEST(Curriculum, TheSameSeedGenerationAndIndexGiveTheSamePathAndOthersDiffer) {
  const auto a = generated_path_points_bl(7, 3, 1, 1.0, 12.0);
  EXPECT_EQ(a, generated_path_points_bl(7, 3, 1, 1.0, 12.0));
  EXPECT_NE(a, generated_path_points_bl(7, 4, 1, 1.0, 12.0));
  EXPECT_NE(a, generated_path_points_bl(7, 3, 2, 1.0, 12.0));
  EXPECT_NE(a, generated_path_points_bl(8, 3, 1, 1.0, 12.0));
}

TEST(Curriculum, PathsStartAtTheOriginAlongZAndHaveTheAskedLengthInBodyLengths) {
  for (int i = 0; i < 20; ++i) {
    const auto p = generated_path_points_bl(1, 0, i, 1.0, 10.0);
    EXPECT_EQ(p.front(), glm::dvec3(0.0));
    EXPECT_NEAR(p[1].x, 0.0, 1e-12);
    EXPECT_GT(p[1].z, 0.0);
    double length = 0.0;
    for (size_t k = 1; k < p.size(); ++k) length += glm::length(p[k] - p[k - 1]);
    EXPECT_NEAR(length, 10.0, 1e-9);
    // Scaled to a creature 1.68 m long, the same shape in metres.
    const Path m = generated_path(1, 0, i, 1.0, 10.0, 1.68);
    EXPECT_NEAR(m.length(), 16.8, 1e-6);
  }
}

// Over many paths at full difficulty: smooth pieces never bend tighter than 1 BL (the turn
// radius at full difficulty), corners reach beyond 90 degrees but not past 120, and some
// paths leave the horizontal plane by a body length or more (climbs and dives).
TEST(Curriculum, FullDifficultyHasTurnsDownToOneBodyLengthCornersUpTo120DegreesAnd3D) {
  double tightest = 1e300, sharpest = 0.0;
  int three_d = 0;
  for (int i = 0; i < 60; ++i) {
    const auto p = generated_path_points_bl(5, 40, i, 1.0, 12.0);
    double height = 0.0;
    for (size_t k = 1; k + 2 < p.size(); ++k) {  // the last chord may end a piece short
      const glm::dvec3 u = glm::normalize(p[k] - p[k - 1]), v = glm::normalize(p[k + 1] - p[k]);
      const double turn = std::acos(std::clamp(glm::dot(u, v), -1.0, 1.0));
      if (turn > 25.0 * kPi / 180.0) sharpest = std::max(sharpest, turn);  // a corner
      else tightest = std::min(tightest, circumradius(p[k - 1], p[k], p[k + 1]));
      height = std::max(height, std::abs(p[k].y));
    }
    three_d += height >= 1.0;
  }
  EXPECT_GE(tightest, 0.99);
  EXPECT_LT(tightest, 1.2);
  EXPECT_GT(sharpest, 100.0 * kPi / 180.0);
  EXPECT_LE(sharpest, 120.0 * kPi / 180.0 + 1e-9);
  EXPECT_GE(three_d, 10);
}

TEST(Curriculum, DifficultyRampsOverTheRampAndHoldsAndGentlePathsTurnWider) {
  CurriculumSettings c;
  c.ramp_generations = 10;
  EXPECT_DOUBLE_EQ(curriculum_difficulty(c, 0), 0.1);
  EXPECT_DOUBLE_EQ(curriculum_difficulty(c, 9), 1.0);
  EXPECT_DOUBLE_EQ(curriculum_difficulty(c, 500), 1.0);
  double tightest = 1e300;
  for (int i = 0; i < 30; ++i) {
    const auto p = generated_path_points_bl(5, 0, i, 0.0, 12.0);
    for (size_t k = 1; k + 2 < p.size(); ++k) {
      const glm::dvec3 u = glm::normalize(p[k] - p[k - 1]), v = glm::normalize(p[k + 1] - p[k]);
      if (std::acos(std::clamp(glm::dot(u, v), -1.0, 1.0)) < 25.0 * kPi / 180.0)
        tightest = std::min(tightest, circumradius(p[k - 1], p[k], p[k + 1]));
    }
  }
  EXPECT_GE(tightest, 3.99);  // R_min = 4 BL at difficulty 0
}

TEST(Curriculum, GenerationsGetTheirOwnPathsAndBadSettingsAreNamed) {
  CurriculumSettings c;
  c.paths = 3;
  const auto g0 = curriculum_paths(c, 2, 0, 1.5), g1 = curriculum_paths(c, 2, 1, 1.5);
  ASSERT_EQ(g0.size(), 3u);
  EXPECT_NE(g0[0].points, g1[0].points);
  EXPECT_NE(g0[0].points, g0[1].points);
  EXPECT_EQ(curriculum_paths(c, 2, 1, 1.5)[2].points, g1[2].points);
  EXPECT_EQ(validate_curriculum(c), "");
  c.paths = -1;
  EXPECT_EQ(validate_curriculum(c).rfind("curriculum_paths:", 0), 0u);
  c.paths = 3;
  c.length_bl = 1.0;
  EXPECT_EQ(validate_curriculum(c).rfind("curriculum_length_bl:", 0), 0u);
  c.length_bl = 10.0;
  c.loose_heading_failure_bl = 0.05;
  EXPECT_EQ(validate_curriculum(c).rfind("curriculum_loose_heading_failure_bl:", 0), 0u);
}

// The heading-failure ramp: loose at generation 0, the final distance from the generation the
// paths reach full difficulty on, geometric between; none without a loose value or a curriculum.
TEST(Curriculum, TheHeadingFailureDistanceTightensWithTheRampAndThenHolds) {
  CurriculumSettings c;
  c.paths = 3;
  c.ramp_generations = 11;
  EXPECT_EQ(curriculum_heading_failure_bl(c, 0, 1.5), 1.5);
  c.loose_heading_failure_bl = 6.0;
  EXPECT_DOUBLE_EQ(curriculum_heading_failure_bl(c, 0, 1.5), 6.0);
  EXPECT_DOUBLE_EQ(curriculum_heading_failure_bl(c, 5, 1.5), 3.0);  // half way: the geometric mean
  EXPECT_DOUBLE_EQ(curriculum_heading_failure_bl(c, 10, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(curriculum_heading_failure_bl(c, 30, 1.5), 1.5);
  EXPECT_NEAR(curriculum_difficulty(c, 10), 1.0, 1e-12);  // the same generation the paths are full
  c.paths = 0;
  EXPECT_EQ(curriculum_heading_failure_bl(c, 0, 1.5), 1.5);
}

}  // namespace
}  // namespace evo
