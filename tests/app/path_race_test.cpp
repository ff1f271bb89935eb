// The race: every entrant in its own lane along the path, heat after heat.
#include "app/path_race.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

#include "brain/path.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

const char* kFollower = EVQ_SOURCE_DIR "/assets/creatures/paddler-follow.creature.json";

TEST(PathRace, EveryEntrantSwimsItsOwnLaneAndAHeatStartsAgainWhenAllAreDone) {
  EXPECT_EQ(PathRace::lane_slot(0), 0);
  EXPECT_EQ(PathRace::lane_slot(1), 1);
  EXPECT_EQ(PathRace::lane_slot(2), -1);
  EXPECT_EQ(PathRace::lane_slot(3), 2);
  EXPECT_EQ(PathRace::lane_slot(4), -2);
  const Creature c = load_creature(kFollower);
  const BodyPlan plan = expand(c.genome);
  const double bl = body_length(plan);
  const Network brain = network_from_record(c.brains[0], plan.dof(), kFollower, 0);
  FollowParams params;
  params.sim = creature_sim(c);
  // A short straight path along +Z: lanes lie along X.
  const Path path = make_path({{0.0, 0.0, 0.0}, {0.0, 0.0, 3.0 * bl}}, "test", "short");
  std::vector<RaceEntrant> entrants = {{"brain", brain}, {"copy", brain}, {"gait", std::nullopt}};
  PathRace race(plan, path, entrants, params, 2.5);
  ASSERT_EQ(race.lanes(), 3);
  PathRace::Frame f = race.frame();
  ASSERT_EQ(f.lanes.size(), 3u);
  EXPECT_EQ(f.scene.creatures.size(), 3u);
  EXPECT_EQ(f.lanes[0].offset_bl, 0.0);
  EXPECT_EQ(f.lanes[1].offset_bl, 2.5);
  EXPECT_EQ(f.lanes[2].offset_bl, -2.5);
  // Placed on their lanes' starts: side by side, 2.5 body lengths apart across the path.
  // Right of +Z (seen from above, +Y up) is -X.
  EXPECT_NEAR(f.lanes[1].centre_of_mass.x - f.lanes[0].centre_of_mass.x, -2.5 * bl, 1e-6 * bl);
  EXPECT_NEAR(f.lanes[2].centre_of_mass.x - f.lanes[0].centre_of_mass.x, 2.5 * bl, 1e-6 * bl);
  EXPECT_NE(f.lanes[0].colour, f.lanes[2].colour);
  // The same brain in two lanes swims the same, only moved sideways.
  race.advance(5.0, 100000);
  f = race.frame();
  const glm::dvec3 d = f.lanes[1].centre_of_mass - f.lanes[0].centre_of_mass;
  // (Rounding differs where the coordinates do, so not bit for bit.)
  EXPECT_NEAR(d.x, -2.5 * bl, 1e-3 * bl);
  EXPECT_NEAR(d.y, 0.0, 1e-3 * bl);
  EXPECT_NEAR(d.z, 0.0, 1e-3 * bl);
  EXPECT_GT(f.lanes[0].progress, 0.0);
  for (int i = 0; i < 1000 && race.heats() == 0; ++i) race.advance(1.0, 100000);
  EXPECT_EQ(race.heats(), 1);
  EXPECT_LT(race.frame().seconds, 1.0 + 1e-9);  // the next heat has just begun
}

}  // namespace
}  // namespace evo
