// Follow the pointer: the target follower paced like the tank.
#include "app/pointer_swim.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

const char* kFollower = EVQ_SOURCE_DIR "/assets/creatures/paddler-follow.creature.json";

TEST(PointerSwim, TheBundledBrainSwimsToATargetAFewBodyLengthsAwayAndFollowsItWhenItMoves) {
  const Creature c = load_creature(kFollower);
  const BodyPlan plan = expand(c.genome);
  const Network brain = network_from_record(c.brains[0], plan.dof(), kFollower, 0);
  FollowParams params;
  params.sim = creature_sim(c);
  PointerSwim swim(plan, brain, 1, params, glm::dvec3(0.0));
  const double bl = swim.frame().body_length;
  // To its side, 4 body lengths away: it has to turn.
  swim.set_target(glm::dvec3(4.0 * bl, 0.0, 0.0));
  EXPECT_NEAR(swim.distance_bl(), 4.0, 0.3);
  double closest = 1e9;
  for (int i = 0; i < 60 * 10 && closest >= 1.0; ++i) {  // up to 60 s, a tenth of a second at a time
    swim.advance(0.1, 1000);
    closest = std::min(closest, swim.distance_bl());
  }
  EXPECT_LT(closest, 1.0);
  EXPECT_EQ(swim.restarts(), 0);
  // Moved behind it: it turns back and gets there too.
  const glm::dvec3 back = swim.centre_of_mass() + glm::dvec3(-3.0 * bl, 0.0, -3.0 * bl);
  swim.set_target(back);
  const PointerSwim::Frame f = swim.frame();
  EXPECT_TRUE(f.scene.has_target);
  EXPECT_LT(glm::distance(glm::dvec3(f.scene.target), back), 1e-4);
  EXPECT_EQ(f.scene.creatures.size(), 1u);
  closest = 1e9;
  for (int i = 0; i < 60 * 10 && closest >= 1.0; ++i) {
    swim.advance(0.1, 1000);
    closest = std::min(closest, swim.distance_bl());
  }
  EXPECT_LT(closest, 1.0);
}

}  // namespace
}  // namespace evo
