// Which capsule ends meet the water (open_end_fractions), from the rest pose's geometry.
#include "sim/body_plan.h"

#include <gtest/gtest.h>
#include <cmath>

namespace evo {
namespace {

// A straight chain along z; part i has radius radii[i] and length 0.3.
BodyPlan chain(const std::vector<double>& radii) {
  BodyPlan plan;
  for (size_t i = 0; i < radii.size(); ++i) {
    PartPlan p;
    p.parent = int(i) - 1;
    p.depth = int(i);
    p.length = 0.3;
    p.radius = radii[i];
    p.start = i == 0 ? glm::dvec3(0.0) : plan.parts[i - 1].end();
    plan.parts.push_back(p);
  }
  return plan;
}

TEST(OpenEnds, AChainIsOpenOnlyAtItsTwoTips) {
  const auto open = open_end_fractions(chain({0.1, 0.1, 0.1, 0.1}));
  ASSERT_EQ(open.size(), 4u);
  EXPECT_EQ(open[0][0], 1.0);  // the root's start: the chain's tip
  EXPECT_EQ(open[3][1], 1.0);  // the last link's end: the other tip
  for (size_t i = 0; i < 4; ++i) {
    if (i > 0) {
      EXPECT_EQ(open[i][0], 0.0) << i;
    }
    if (i < 3) {
      EXPECT_EQ(open[i][1], 0.0) << i;
    }
  }
}

TEST(OpenEnds, AThinnerNeighbourCoversOnlyItsOwnCrossSection) {
  // Fat root (R 0.2), thin child (R 0.1) at its end: a ring of the root's end stays open,
  // 1 - (0.1/0.2)² = 0.75; the child's start is inside the fatter root, fully covered.
  const auto open = open_end_fractions(chain({0.2, 0.1}));
  EXPECT_DOUBLE_EQ(open[0][1], 0.75);
  EXPECT_EQ(open[1][0], 0.0);
  // The other way round: the fat child's start shows the same ring around the thin root.
  const auto rev = open_end_fractions(chain({0.1, 0.2}));
  EXPECT_EQ(rev[0][1], 0.0);
  EXPECT_DOUBLE_EQ(rev[1][0], 0.75);
}

TEST(OpenEnds, ALimbFromTheMiddleLeavesTheTorsoEndsOpen) {
  BodyPlan plan = chain({0.15});
  PartPlan limb;
  limb.parent = 0;
  limb.depth = 1;
  limb.length = 0.4;
  limb.radius = 0.1;
  limb.start = plan.parts[0].start + glm::dvec3(0, 0, 0.15);  // half way along the torso
  limb.rotation = glm::dmat3(glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0));  // along +x
  plan.parts.push_back(limb);
  const auto open = open_end_fractions(plan);
  EXPECT_EQ(open[0][0], 1.0);
  EXPECT_EQ(open[0][1], 1.0);
  EXPECT_EQ(open[1][0], 0.0);  // the limb's root is buried in the torso
  EXPECT_EQ(open[1][1], 1.0);
}

TEST(OpenEnds, AChildStartingShortOfTheEndCoversItsSlice) {
  // The child's start sphere (R 0.1) centred 0.06 short of the parent's end cuts the end's
  // plane in a disc of radius sqrt(0.1² - 0.06²) = 0.08: open share 1 - (0.08/0.1)² = 0.36.
  BodyPlan plan = chain({0.1, 0.1});
  plan.parts[1].start = plan.parts[0].end() - glm::dvec3(0, 0, 0.06);
  const auto open = open_end_fractions(plan);
  EXPECT_NEAR(open[0][1], 0.36, 1e-12);
  EXPECT_EQ(open[0][0], 1.0);
}

}  // namespace
}  // namespace evo
