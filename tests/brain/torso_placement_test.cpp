#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "brain/placement.h"
#include "brain/torso.h"
#include "brain_fixtures.h"

namespace evo {
namespace {

TEST(Torso, ClosestOnAverageToTheCentreOfMass) {
  EXPECT_EQ(torso_from_distances({0.5, 0.2, 0.2, 0.9}), 1);  // lowest index on a tie
  // Mirrored limbs tie up to rounding (the darter's two reflected capsules differ in the
  // 16th digit, by orientation): still a tie. A real difference of 1e-6 is not.
  EXPECT_EQ(torso_from_distances({0.5, 0.2 + 1e-15, 0.2, 0.9}), 1);
  EXPECT_EQ(torso_from_distances({0.5, 0.2 + 1e-6, 0.2, 0.9}), 2);
  // A symmetric three-in-a-row body: the middle capsule is the torso even though the root is
  // at one end (the paper's point: the root of the tree need not be the trunk).
  BodyPlan plan;
  PartPlan a;
  a.length = 0.5;
  a.radius = 0.15;
  a.start = {0, 0, -0.75};
  plan.parts.push_back(a);
  for (int i = 1; i <= 2; ++i) {
    PartPlan p = a;
    p.parent = i - 1;
    p.start = plan.parts[size_t(i - 1)].end();
    p.range = {0.3, 0.3};
    p.motor[0].curve.points[0] = 0.5;
    p.motor[0].curve.points[1] = -0.5;
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  EXPECT_EQ(probe_creature(plan, {}, 1.0).torso, 1);
}

TEST(Placement, RotationBetween) {
  const glm::dvec3 pairs[][2] = {{{0, 0, 1}, {1, 0, 0}},
                                 {{0, 0, 1}, {0, 0, 1}},
                                 {{0, 0, 1}, {0, 0, -1}},
                                 {{1, 2, 3}, {-3, 0.5, 2}},
                                 {{1, 0, 0}, {-1, 0, 0}}};
  for (const auto& pr : pairs) {
    const glm::dmat3 r = rotation_between(pr[0], pr[1]);
    const glm::dvec3 got = r * glm::normalize(pr[0]);
    EXPECT_NEAR(glm::length(got - glm::normalize(pr[1])), 0.0, 1e-12);
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
    const glm::dmat3 rtr = glm::transpose(r) * r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(rtr[i][j], i == j ? 1.0 : 0.0, 1e-12);
  }
  // Horizontal to horizontal turns about +Y only: "up" stays up.
  const glm::dmat3 r = rotation_between({0, 0, 1}, {1, 0, 0});
  EXPECT_NEAR(glm::length(r * glm::dvec3(0, 1, 0) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
}

TEST(Placement, TheMeasuredForwardPointsAlongTheFirstSegment) {
  const BodyPlan plan = test::darter_plan();
  const CreatureProbe probe = probe_creature(plan, test::darter_sim());
  EXPECT_FALSE(probe.blew_up);
  EXPECT_GT(probe.speed, 0.5);
  const Path path = make_path({{3, 1, 2}, {3 + 6, 1 + 2, 2 - 3}, {20, 0, 0}});
  const BodyPlan placed = place_at_path_start(plan, probe.forward, path);
  EXPECT_NEAR(glm::length(rest_centre_of_mass(placed) - path.points[0]), 0.0, 1e-12);
  // Swimming is rotation-invariant (no gravity): the placed creature's own probe swims
  // along the path's first segment.
  const CreatureProbe again = probe_creature(placed, test::darter_sim());
  EXPECT_GT(glm::dot(again.forward, path.direction(0)), 0.999);
  EXPECT_EQ(again.torso, probe.torso);
  EXPECT_NEAR(again.speed, probe.speed, 1e-6 * probe.speed);
}

}  // namespace
}  // namespace evo
