#include "brain/target.h"

#include <gtest/gtest.h>

namespace evo {
namespace {

const double kEps = 1e-12;

TEST(HeadingTarget, PlaneThroughVelocityTip) {
  const Path p = make_path({{0, 0, 0}, {0, 0, 20}});
  const glm::dvec3 com(0.5, 0, 5);
  const HeadingTarget t = heading_target(p, closest_point(p, com), com, {0, 0, 3}, 1.0);
  EXPECT_NEAR(t.lookahead, 3.0, kEps);
  EXPECT_NEAR(t.point.arc, 8.0, kEps);  // faster means looking further
  EXPECT_FALSE(t.at_end);
  // Sideways speed does not move the plane: only v·n does.
  const HeadingTarget s = heading_target(p, closest_point(p, com), com, {4, 0, 3}, 1.0);
  EXPECT_NEAR(s.point.arc, 8.0, kEps);
}

TEST(HeadingTarget, MinimumLookaheadAtRestAndBackwards) {
  const Path p = make_path({{0, 0, 0}, {0, 0, 20}});
  const glm::dvec3 com(0, 1, 5);
  EXPECT_NEAR(heading_target(p, closest_point(p, com), com, {0, 0, 0}, 1.5).point.arc, 6.5, kEps);
  EXPECT_NEAR(heading_target(p, closest_point(p, com), com, {0, 0, -2}, 1.5).point.arc, 6.5, kEps);
}

TEST(HeadingTarget, CutOnALaterSegment) {
  // Plane z = 6 cuts segment 1 ((0,0,5) -> (3,0,9)) a quarter of the way along.
  const Path p = make_path({{0, 0, 0}, {0, 0, 5}, {3, 0, 9}});
  const glm::dvec3 com(0, 0, 4);
  const HeadingTarget t = heading_target(p, closest_point(p, com), com, {0, 0, 2}, 0.5);
  EXPECT_EQ(t.point.segment, 1);
  EXPECT_NEAR(t.point.point.x, 0.75, kEps);
  EXPECT_NEAR(t.point.point.z, 6.0, kEps);
}

TEST(HeadingTarget, ClampsAtThePathsEnd) {
  const Path p = make_path({{0, 0, 0}, {0, 0, 10}});
  const glm::dvec3 com(0, 0, 9);
  const HeadingTarget t = heading_target(p, closest_point(p, com), com, {0, 0, 3}, 1.0);
  EXPECT_TRUE(t.at_end);
  EXPECT_EQ(t.point.point, glm::dvec3(0, 0, 10));
}

TEST(HeadingTarget, HairpinTighterThanLookaheadGivesItsApex) {
  // The path turns back 1 m after the corner; the plane z = 14 is never reached on this
  // stretch, and the later pass that would reach it is beyond the search window.
  const Path p = make_path({{0, 0, 0}, {0, 0, 10}, {1, 0, 10}, {1, 0, 0}, {2, 0, 0}, {2, 0, 30}});
  const glm::dvec3 com(0, 0, 9);
  const HeadingTarget t = heading_target(p, closest_point(p, com), com, {0, 0, 5}, 1.0);
  EXPECT_FALSE(t.at_end);
  EXPECT_NEAR(t.point.point.z, 10.0, kEps);
  EXPECT_LT(t.point.arc, 11.0 + kEps);
}

}  // namespace
}  // namespace evo
