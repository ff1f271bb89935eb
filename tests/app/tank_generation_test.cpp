// The generation in the tank, apart from GL: each in its lane, the swimmers replaced when a new
// generation arrives, and the thread that swims them.
#include "app/tank_generation.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <thread>

#include "app/tank_layout.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

// Stage-1 entrants: the bundled paddler under the ids given (one body, told apart by id).
std::vector<TankEntrant> entrants(std::initializer_list<uint64_t> ids) {
  const Creature c = load_creature(std::string(EVQ_SOURCE_DIR) + "/assets/creatures/paddler.creature.json");
  std::vector<TankEntrant> out;
  int rank = 0;
  for (uint64_t id : ids) {
    TankEntrant e;
    e.id = id;
    e.rank = rank++;
    e.fitness = 10.0 - e.rank;
    e.genome = c.genome;
    e.sim = creature_sim(c);
    out.push_back(e);
  }
  return out;
}

TEST(TankSwimmers, EachSwimsAlongItsLaneAndStaysInIt) {
  TankSwimmers tank(1.0);
  tank.replace(entrants({11, 12, 13, 14}));
  ASSERT_EQ(tank.size(), 4u);
  const TankLayout& t = tank.layout();
  ASSERT_EQ(t.centres.size(), 4u);
  TankFrame start, f;
  tank.fill(&start);
  ASSERT_EQ(start.members.size(), 4u);
  ASSERT_EQ(start.creatures.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const glm::vec3 reach = lane_reach(t, i);
    EXPECT_EQ(start.members[i].lane, int(i));
    EXPECT_NEAR(start.members[i].sim_time, 1.0, 1e-9);  // warmed up out of sight
    // It starts at the back of its lane.
    EXPECT_NEAR(start.creatures[i].centre_of_mass.x, t.centres[i].x - reach.x, 1e-2f);
  }
  for (const SceneCapsule& c : start.capsules) ASSERT_TRUE(c.creature >= 0 && c.creature < 4);
  float forward = 0.0f;
  for (int k = 0; k < 30; ++k) {
    tank.advance(0.1, 100);
    tank.fill(&f);
    for (size_t i = 0; i < 4; ++i) {
      const glm::vec3 reach = lane_reach(t, i);
      const glm::vec3 off = f.creatures[i].centre_of_mass - t.centres[i];
      EXPECT_LE(std::fabs(off.x), reach.x + 1e-3f);
      EXPECT_LE(std::fabs(off.z), reach.z + 1e-3f);
    }
    if (k == 9) forward = f.creatures[0].centre_of_mass.x - start.creatures[0].centre_of_mass.x;
  }
  EXPECT_GT(forward, 0.0f);  // turned to swim along +x
  EXPECT_NEAR(f.members[0].sim_time, 4.0, 1e-6);
  EXPECT_EQ(f.members[0].restarts, 0);
}

TEST(TankSwimmers, ACreatureSwimsTheSameWhateverItsCompany) {
  TankSwimmers alone(0.5), crowd(0.5);
  alone.replace(entrants({5}));
  crowd.replace(entrants({7, 8, 5}));  // the same body, in lane 2
  TankFrame a, c;
  for (int k = 0; k < 20; ++k) {
    alone.advance(0.05, 100);
    crowd.advance(0.05, 100);
  }
  alone.fill(&a);
  crowd.fill(&c);
  ASSERT_EQ(c.members[2].id, 5u);
  EXPECT_EQ(a.members[0].sim_time, c.members[2].sim_time);
  // The same pose, relative to its lane.
  ASSERT_EQ(a.capsules.size() * 3, c.capsules.size());
  const size_t n = a.capsules.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 pa = a.capsules[i].centre - a.layout.centres[0];
    const glm::vec3 pc = c.capsules[2 * n + i].centre - c.layout.centres[2];
    EXPECT_NEAR(glm::distance(pa, pc), 0.0f, 1e-4f);
  }
  EXPECT_NEAR(a.members[0].sim_time, 1.5, 1e-9);  // the warm-up and 1 s
}

TEST(TankSwimmers, ANewGenerationReplacesTheOldAndThoseStillInItSwimOn) {
  TankSwimmers tank(0.5);
  tank.replace(entrants({1, 2, 3}));
  tank.advance(1.0, 1000);
  // Generation 2: ids 2 and 3 gone, 1 stays (an elite's id would change; here we keep it to
  // see it carried over), two newcomers.
  tank.replace(entrants({9, 1, 10}));
  TankFrame f;
  tank.fill(&f);
  ASSERT_EQ(f.members.size(), 3u);
  EXPECT_EQ(f.members[0].id, 9u);
  EXPECT_EQ(f.members[1].id, 1u);
  EXPECT_EQ(f.members[2].id, 10u);
  EXPECT_EQ(f.members[1].rank, 1);                // the new rank
  EXPECT_NEAR(f.members[0].sim_time, 0.5, 1e-9);  // fresh, warmed up
  EXPECT_NEAR(f.members[1].sim_time, 1.5, 1e-9);  // went on
  EXPECT_EQ(f.members[1].lane, 1);
  const glm::vec3 off = f.creatures[1].centre_of_mass - f.layout.centres[1];
  EXPECT_LE(std::fabs(off.x), lane_reach(f.layout, 1).x + 1e-3f);
  // Fewer entrants: fewer lanes; none: an empty tank.
  tank.replace(entrants({1}));
  EXPECT_EQ(tank.size(), 1u);
  EXPECT_EQ(tank.layout().centres.size(), 1u);
  tank.replace({});
  tank.fill(&f);
  EXPECT_TRUE(f.members.empty());
  EXPECT_TRUE(f.capsules.empty());
}

TEST(TankGeneration, ItsThreadSwimsTheTimeItIsHandedAndPublishesThePoses) {
  TankGeneration tank;
  EXPECT_EQ(tank.frame(), nullptr);
  tank.replace(entrants({1, 2}));
  std::shared_ptr<const TankFrame> first;
  for (int i = 0; i < 2000 && !(first && first->members.size() == 2); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    first = tank.frame();
  }
  ASSERT_TRUE(first && first->members.size() == 2);
  // Nothing handed over: nobody swims on.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(tank.frame()->members[0].sim_time, first->members[0].sim_time);
  // 0.05 s handed over: five steps of 0.01 s, once the thread has taken it.
  tank.advance(0.05);
  std::shared_ptr<const TankFrame> later = first;
  for (int i = 0; i < 2000 && later->members[0].sim_time <= first->members[0].sim_time; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    later = tank.frame();
  }
  EXPECT_NEAR(later->members[0].sim_time - first->members[0].sim_time, 0.05, 1e-9);
  EXPECT_EQ(first->capsules.size(), later->capsules.size());
}

}  // namespace
}  // namespace evo
