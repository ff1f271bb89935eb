// The race: every entrant in its own lane along the path, heat after heat.
#include "app/path_race.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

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

TEST(PathRace, BodiesOfOtherSizesRaceTheirOwnScaleOfAPathInBodyLengthsSideBySide) {
  const char* kOther = EVQ_SOURCE_DIR "/assets/creatures/swift-follow.creature.json";
  const Creature a = load_creature(kFollower), b = load_creature(kOther);
  const BodyPlan plan_a = expand(a.genome), plan_b = expand(b.genome);
  const double bl_a = body_length(plan_a), bl_b = body_length(plan_b);
  ASSERT_GT(std::fabs(bl_a - bl_b), 0.05 * std::max(bl_a, bl_b));  // the test needs two sizes
  // Five body lengths straight along +Z, in body lengths: each body swims its own size of it.
  Path unscaled = make_path({{0.0, 0.0, 0.0}, {0.0, 0.0, 5.0}}, "test", "five");
  unscaled.units = PathUnits::BodyLengths;
  const Path path_a = scale_to_body(unscaled, bl_a, "test"), path_b = scale_to_body(unscaled, bl_b, "test");
  std::vector<RaceBody> bodies(2);
  bodies[0] = {plan_a, path_a, FollowParams{}, {}};
  bodies[0].params.sim = creature_sim(a);
  bodies[0].entrants = {{"a: follow", network_from_record(a.brains[0], plan_a.dof(), kFollower, 0)},
                        {"a: gait", std::nullopt}};
  bodies[1] = {plan_b, path_b, FollowParams{}, {}};
  bodies[1].params.sim = creature_sim(b);
  bodies[1].entrants = {{"b: follow", network_from_record(b.brains[0], plan_b.dof(), kOther, 0)}};
  PathRace race(bodies, 2.5);
  ASSERT_EQ(race.lanes(), 3);
  PathRace::Frame f = race.frame();
  ASSERT_EQ(f.lanes.size(), 3u);
  EXPECT_EQ(f.scene.creatures.size(), 3u);
  EXPECT_EQ(f.lanes[0].body, 0);
  EXPECT_EQ(f.lanes[1].body, 0);
  EXPECT_EQ(f.lanes[2].body, 1);
  EXPECT_EQ(f.lanes[2].label, "b: follow");
  // Lanes 2.5 body lengths of the longer body apart (slots 0, +1, -1), each in its own lengths.
  const double longest = std::max(bl_a, bl_b);
  EXPECT_NEAR(f.lanes[0].offset_bl, 0.0, 1e-12);
  EXPECT_NEAR(f.lanes[1].offset_bl * bl_a, 2.5 * longest, 1e-9);
  EXPECT_NEAR(f.lanes[2].offset_bl * bl_b, -2.5 * longest, 1e-9);
  // The heat lasts as long as the slower body's limit needs: at least each body's own race's.
  const double own_a = PathRace(plan_a, path_a, {{"a", std::nullopt}}, bodies[0].params).frame().limit_seconds;
  const double own_b = PathRace(plan_b, path_b, {{"b", std::nullopt}}, bodies[1].params).frame().limit_seconds;
  EXPECT_EQ(f.limit_seconds, std::max(own_a, own_b));
  // Every lane gets going along its own path.
  race.advance(4.0, 100000);
  f = race.frame();
  for (const PathRace::Lane& l : f.lanes) {
    EXPECT_FALSE(l.blew_up) << l.label;
    EXPECT_GT(l.progress, 0.0) << l.label;
  }
}

TEST(PathRace, TheFirstLaneHomeClosesTheHeatAtHalfAsLongAgainAsItsOwnTime) {
  // swift-follow (about 1.2 m/s along a path) against the darter (about 0.5 m/s), whose slow
  // gait sets the heat's limit: without the close every heat would wait minutes for it.
  const char* kSwift = EVQ_SOURCE_DIR "/assets/creatures/swift-follow.creature.json";
  const char* kDarter = EVQ_SOURCE_DIR "/assets/creatures/darter-follow.creature.json";
  const Creature fast = load_creature(kSwift), slow = load_creature(kDarter);
  const Path path = make_path({{0.0, 0.0, 0.0}, {0.0, 0.0, 12.0}}, "test", "straight");
  std::vector<RaceBody> bodies(2);
  bodies[0] = {expand(fast.genome), path, FollowParams{}, {}};
  bodies[0].params.sim = creature_sim(fast);
  bodies[0].entrants = {{"swift", network_from_record(fast.brains[0], bodies[0].plan.dof(), kSwift, 0)}};
  bodies[1] = {expand(slow.genome), path, FollowParams{}, {}};
  bodies[1].params.sim = creature_sim(slow);
  bodies[1].entrants = {{"darter", network_from_record(slow.brains[0], bodies[1].plan.dof(), kDarter, 0)}};
  PathRace race(bodies);
  const double limit = race.frame().limit_seconds;
  PathRace::Frame last = race.frame();
  for (int i = 0; i < 100000 && race.heats() == 0; ++i) {
    last = race.frame();
    race.advance(0.05, 100000);
  }
  ASSERT_EQ(race.heats(), 1);
  const double won = last.lanes[0].finish_seconds;
  ASSERT_GT(won, 0.0);                            // swift got home
  EXPECT_EQ(last.lanes[1].finish_seconds, -1.0);  // the darter had not
  EXPECT_EQ(last.limit_seconds, kRaceCloseFactor * won);
  EXPECT_LT(last.limit_seconds, 0.5 * limit);
  EXPECT_GT(last.seconds, last.limit_seconds - 0.05 - 1e-9);  // it ran until the close, not longer
  EXPECT_EQ(race.frame().limit_seconds, limit);               // the next heat starts with the full limit
}

TEST(PathRace, BodiesMustShareATimeStepAndARaceNeedsAnEntrant) {
  const Creature c = load_creature(kFollower);
  const BodyPlan plan = expand(c.genome);
  const Path path = make_path({{0.0, 0.0, 0.0}, {0.0, 0.0, 2.0}}, "test", "short");
  EXPECT_THROW({ PathRace none(std::vector<RaceBody>{{plan, path, FollowParams{}, {}}}); }, std::invalid_argument);
  std::vector<RaceBody> bodies = {{plan, path, FollowParams{}, {{"gait", std::nullopt}}},
                                  {plan, path, FollowParams{}, {{"gait", std::nullopt}}}};
  bodies[1].params.sim.dt = 0.005;
  EXPECT_THROW({ PathRace mixed(bodies); }, std::invalid_argument);
}

}  // namespace
}  // namespace evo
