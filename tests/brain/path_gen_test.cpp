#include "brain/path_gen.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "brain/course.h"

namespace evo {
namespace {

constexpr double kPi = 3.14159265358979323846;

double circumradius(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double twice_area = glm::length(glm::cross(b - a, c - a));
  return twice_area < 1e-12 ? 1e300 : glm::length(b - a) * glm::length(c - b) * glm::length(a - c) / (2.0 * twice_area);
}

double turn_deg(const Path& p, int i) {  // at interior point i
  return std::acos(std::clamp(glm::dot(p.direction(i - 1), p.direction(i)), -1.0, 1.0)) * 180.0 / kPi;
}

TEST(PathGenerator, TheSameSeedGivesTheSamePathBitForBit) {
  const GeneratedPath a = generate_path(course_seed(0, 7)), b = generate_path(course_seed(0, 7));
  EXPECT_EQ(a.path.points, b.path.points);
  EXPECT_EQ(a.pieces.size(), b.pieces.size());
  EXPECT_NE(generate_path(course_seed(0, 8)).path.points, a.path.points);
  EXPECT_EQ(a.path.units, PathUnits::BodyLengths);
  EXPECT_EQ(a.path.unit_m, 1.0);
}

TEST(PathGenerator, TheCourseSeedsLieInTheirOwnRange) {
  EXPECT_EQ(course_seed(0, 0), kCourseSeedBase);
  EXPECT_EQ(course_seed(0, 49), kCourseSeedBase + 49);
  EXPECT_EQ(course_seed(1, 0), kCourseSeedBase + 1000);
  EXPECT_LT(course_seed(kMaxCourseSets - 1, kMaxCoursePaths - 1), kCourseSeedBase + 1000000);
}

// The benchmark's 50 paths, as generated: the pieces the benchmark promises, and no bend
// tighter than a body length except at the sharp vertices it lists.
TEST(PathGenerator, TheBenchmarkPathsHaveTightTurnsCornersHairpinsCuspsAndClimbs) {
  const PathGenParams g;
  double tightest = 1e300, sharpest = 0.0, deepest = 0.0, steepest = 0.0;
  int corners = 0, cusps = 0, hairpins = 0, climbs = 0, tight_turns = 0;
  for (int i = 0; i < 50; ++i) {
    const GeneratedPath gp = generate_path(course_seed(0, i));
    const Path& p = gp.path;
    SCOPED_TRACE(gp.seed);
    // It starts at the origin along +z, with a straight lead-in.
    EXPECT_EQ(p.points[0], glm::dvec3(0.0));
    EXPECT_EQ(p.direction(0), glm::dvec3(0, 0, 1));
    EXPECT_NEAR(closest_point(p, {0, 0, g.lead_in_bl}).distance, 0.0, 1e-12);
    EXPECT_GE(p.length(), g.min_length_bl);
    EXPECT_LE(p.length(), g.max_length_bl + 20.0);  // the last piece and straight
    for (int k = 1; k + 1 < int(p.points.size()); ++k) {
      const bool vertex = std::find(gp.corner_points.begin(), gp.corner_points.end(), k) != gp.corner_points.end();
      if (vertex) {
        const double a = turn_deg(p, k);
        EXPECT_GE(a, 30.0 - 1e-9);
        EXPECT_LE(a, g.max_corner_deg + 1e-9);
        sharpest = std::max(sharpest, a);
      } else {
        tightest =
            std::min(tightest, circumradius(p.points[size_t(k) - 1], p.points[size_t(k)], p.points[size_t(k) + 1]));
      }
    }
    for (const glm::dvec3& q : p.points) deepest = std::max(deepest, std::abs(q.y));
    for (int k = 0; k < p.segments(); ++k)
      steepest = std::max(steepest, std::asin(std::abs(p.direction(k).y)) * 180.0 / kPi);
    for (const PathPiece& piece : gp.pieces) {
      corners += piece.kind == PieceKind::Corner;
      cusps += piece.kind == PieceKind::Cusp;
      hairpins += piece.kind == PieceKind::Hairpin;
      climbs += piece.kind == PieceKind::Climb;
      tight_turns += piece.kind == PieceKind::Turn && piece.radius_bl < 1.5;
    }
  }
  EXPECT_NEAR(tightest, g.min_radius_bl, 0.05);  // turns down to a body length, none tighter
  EXPECT_GE(tightest, g.min_radius_bl - 1e-9);
  EXPECT_GT(sharpest, 115.0);  // corners up to 120 degrees
  EXPECT_GT(corners, 20);
  EXPECT_GT(cusps, 10);
  EXPECT_GT(hairpins, 10);
  EXPECT_GT(tight_turns, 3);
  EXPECT_GT(climbs, 10);
  EXPECT_GT(deepest, 3.0);  // in 3D, within the depth band
  EXPECT_LE(deepest, kPathGenMaxDepthBl + 1e-9);
  EXPECT_GT(steepest, 30.0);
  EXPECT_LE(steepest, g.max_slope_deg + 1e-9);
}

TEST(PathGenerator, AHairpinTurnsBackWithinItsRadius) {
  // Find a hairpin and check the heading before and after it is reversed.
  for (int i = 0; i < 50; ++i) {
    const GeneratedPath gp = generate_path(course_seed(0, i));
    for (size_t k = 0; k + 1 < gp.pieces.size(); ++k) {
      if (gp.pieces[k].kind != PieceKind::Hairpin) continue;
      const Path& p = gp.path;
      const glm::dvec3 in = p.direction(gp.pieces[k].first_point - 1), out = p.direction(gp.pieces[k + 1].first_point);
      EXPECT_NEAR(glm::dot(in, out), -1.0, 1e-9);
      const glm::dvec3 gap =
          p.points[size_t(gp.pieces[k + 1].first_point)] - p.points[size_t(gp.pieces[k].first_point)];
      EXPECT_NEAR(glm::length(gap), 2.0 * gp.pieces[k].radius_bl, 1e-9);  // the legs a diameter apart
      return;
    }
  }
  ADD_FAILURE() << "no hairpin in the benchmark's paths";
}

}  // namespace
}  // namespace evo
