// Filling a RenderScene from a body: a capsule a part, the torso marked, a shade a genome node.
#include "scene/fill.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

#include "scene/palette.h"
#include "sim/sim_fixtures.h"

namespace evo {
namespace {

TEST(SceneFill, OneCapsulePerPartTheTorsoMarkedAndNodeColours) {
  const BodyPlan plan = test_fish();
  RenderScene s;
  CreatureLook look = look_for(plan, 3);
  look.selected = true;
  EXPECT_EQ(add_body_plan(s, plan, look), 0);
  ASSERT_EQ(s.capsules.size(), plan.parts.size());
  int torsos = 0;
  for (const SceneCapsule& c : s.capsules) torsos += c.torso;
  EXPECT_EQ(torsos, 1);
  // Masses 56.5, 25.3 and 14.2 kg put the centre of mass at z = 0.259 m: the first tail
  // segment's centre (z = 0.5) is 0.241 m from it, the body's (z = 0) 0.259 m.
  EXPECT_EQ(rest_pose_torso(plan), 1);
  EXPECT_TRUE(s.capsules[1].torso);
  ASSERT_EQ(s.creatures.size(), 1u);
  EXPECT_TRUE(s.creatures[0].selected);
  for (size_t i = 0; i < plan.parts.size(); ++i) {
    const PartPlan& p = plan.parts[i];
    EXPECT_NEAR(glm::distance(s.capsules[i].centre, glm::vec3(p.centre())), 0.0f, 1e-6f);
    // The extent holds every part's far end.
    EXPECT_LE(glm::distance(glm::vec3(p.end()), s.creatures[0].centre_of_mass),
              s.creatures[0].extent + float(p.radius) + 1e-5f);
    EXPECT_EQ(s.capsules[i].colour, node_colour(look.base_colour, p.genome_node));
  }
}

}  // namespace
}  // namespace evo
