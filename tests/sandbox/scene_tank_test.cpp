// The generation in the tank, apart from GL: lanes that keep bodies apart, the pointer's ray
// against capsules, and the swimmers replaced when a new generation arrives.
#include <gtest/gtest.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <glm/geometric.hpp>

#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scene/decorations.h"
#include "scene/fill.h"
#include "scene/picking.h"
#include "scene/tank_generation.h"
#include "scene/tank_layout.h"

namespace evo {
namespace {

// Extents 0.2-0.8 m in no order: rows of different sizes.
std::vector<float> mixed_extents(int count) {
  std::vector<float> e;
  for (int i = 0; i < count; ++i) e.push_back(0.2f + 0.6f * float((i * 7) % 11) / 10.0f);
  return e;
}

TEST(TankLayout, GivesEveryCreatureALaneAndNoTwoLanesOverlap) {
  for (int count : {1, 2, 7, 16, 60}) {
    const std::vector<float> extents = mixed_extents(count);
    const TankLayout t = lay_out_tank(extents);
    ASSERT_EQ(int(t.centres.size()), count);
    ASSERT_EQ(int(t.extents.size()), count);
    EXPECT_GE(t.columns * t.rows, count);
    EXPECT_LT((t.rows - 1) * t.columns, count);  // no empty row
    for (size_t i = 0; i < size_t(count); ++i) {
      EXPECT_GE(t.extents[i], extents[i]);  // the lane holds its body
      const size_t row = i / size_t(t.columns);
      for (size_t j = row * size_t(t.columns); j < std::min(size_t(count), (row + 1) * size_t(t.columns)); ++j)
        EXPECT_EQ(t.extents[i], t.extents[j]);  // a row's lanes are alike
      EXPECT_FLOAT_EQ(t.lane_length(i), kLaneLengthExtents * t.extents[i]);
      EXPECT_FLOAT_EQ(t.lane_width(i), kLaneWidthExtents * t.extents[i]);
      for (size_t j = i + 1; j < size_t(count); ++j) {
        // Lane rectangles are disjoint: apart in x by their half lengths or in z by their half widths.
        const glm::vec3 d = glm::abs(t.centres[i] - t.centres[j]);
        EXPECT_TRUE(d.x >= 0.5f * (t.lane_length(i) + t.lane_length(j)) - 1e-4f ||
                    d.z >= 0.5f * (t.lane_width(i) + t.lane_width(j)) - 1e-4f)
            << count << ": " << i << ", " << j;
      }
      // Every lane's corners are inside the circle the camera frames.
      for (float sx : {-0.5f, 0.5f})
        for (float sz : {-0.5f, 0.5f}) {
          const glm::vec3 corner = t.centres[i] + glm::vec3(sx * t.lane_length(i), 0, sz * t.lane_width(i));
          EXPECT_LE(glm::distance(corner, t.middle), t.radius + 1e-4f);
        }
    }
  }
  // 16 long lanes of one size make a grid about as deep as it is wide.
  const TankLayout t = lay_out_tank(16, 0.5f);
  const float w = float(t.columns) * t.lane_length(0), d = float(t.rows) * t.lane_width(0);
  EXPECT_GT(w / d, 0.6f);
  EXPECT_LT(w / d, 1.7f);
  // A row of small bodies is not spread by a big one elsewhere.
  std::vector<float> e(6, 0.2f);
  e[5] = 1.0f;
  const TankLayout u = lay_out_tank(e);
  ASSERT_EQ(u.columns, 2);
  EXPECT_FLOAT_EQ(u.extents[0], 0.2f);
  EXPECT_FLOAT_EQ(u.extents[4], 1.0f);
}

TEST(TankLayout, BodiesWrappedIntoTheirLanesStayApartWhereverTheySwim) {
  const std::vector<float> extents = mixed_extents(12);
  const TankLayout t = lay_out_tank(extents);
  // Centres thrown far and wide (several lane lengths), each wrapped back into its lane.
  std::vector<glm::vec3> bodies;
  for (size_t i = 0; i < t.centres.size(); ++i) {
    const glm::vec3 reach = lane_reach(t, i);
    ASSERT_GT(reach.x, 0.0f);
    ASSERT_GT(reach.z, 0.0f);
    const float k = float(i) + 1.0f;
    const glm::vec3 offset(std::sin(7.1f * k) * 5.0f * t.lane_length(i), 0.0f,
                           std::cos(3.3f * k) * 4.0f * t.lane_width(i));
    const glm::vec3 wrapped = offset + wrap_into_lane(offset, t, i);
    EXPECT_LE(std::fabs(wrapped.x), reach.x + 1e-4f);
    EXPECT_LE(std::fabs(wrapped.z), reach.z + 1e-4f);
    bodies.push_back(t.centres[i] + wrapped);
  }
  // Each body's sphere (its own extent) keeps the margin from every other's.
  for (size_t i = 0; i < bodies.size(); ++i)
    for (size_t j = i + 1; j < bodies.size(); ++j)
      EXPECT_GE(glm::distance(bodies[i], bodies[j]),
                extents[i] + extents[j] + kLaneMarginExtents * (t.extents[i] + t.extents[j]) - 1e-4f);
  // Past the front it comes in at the back, the same distance on; inside nothing moves.
  const glm::vec3 reach = lane_reach(t, 0);
  EXPECT_EQ(wrap_into_lane(glm::vec3(0.5f * reach.x, 0.0f, -0.5f * reach.z), t, 0), glm::vec3(0.0f));
  const glm::vec3 past(reach.x + 0.01f, 0.0f, 0.0f);
  EXPECT_NEAR((past + wrap_into_lane(past, t, 0)).x, -reach.x + 0.01f, 1e-5f);
  const glm::vec3 side(0.0f, 0.0f, -reach.z - 0.02f);
  EXPECT_NEAR((side + wrap_into_lane(side, t, 0)).z, reach.z - 0.02f, 1e-5f);
}

Ray ray(glm::vec3 origin, glm::vec3 direction) { return Ray{origin, glm::normalize(direction)}; }

TEST(Picking, ARayMeetsACapsuleWhereItsSurfaceIs) {
  const glm::vec3 a(-1, 0, 0), b(1, 0, 0);
  const float r = 0.5f;
  // Square on to the side, and end on into a cap.
  EXPECT_NEAR(ray_capsule(ray({0.3f, 0, 5}, {0, 0, -1}), a, b, r), 4.5f, 1e-5f);
  EXPECT_NEAR(ray_capsule(ray({3, 0, 0}, {-1, 0, 0}), a, b, r), 1.5f, 1e-5f);
  // Off the side of the cylinder by 0.3 of the radius: sqrt(r^2 - 0.3^2) short of the axis.
  EXPECT_NEAR(ray_capsule(ray({0, 0.3f, 5}, {0, 0, -1}), a, b, r), 5.0f - 0.4f, 1e-5f);
  // Beyond the segment's end the cap is a sphere: x = 1.3 passes 0.3 from b.
  EXPECT_NEAR(ray_capsule(ray({1.3f, 0, 5}, {0, 0, -1}), a, b, r), 5.0f - 0.4f, 1e-5f);
  // Oblique: wherever it hits, the point is on the surface (radius from the segment).
  for (float k = -2.0f; k <= 2.0f; k += 0.25f) {
    const Ray q = ray({k, 4, 3}, {-0.2f * k, -4, -3.2f});
    const float t = ray_capsule(q, a, b, r);
    if (t < 0.0f) continue;
    const glm::vec3 p = q.origin + t * q.direction;
    const float s = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
    EXPECT_NEAR(glm::distance(p, a + s * (b - a)), r, 1e-4f) << k;
  }
  // Misses: past the side, past the cap, pointing away; from inside: 0.
  EXPECT_LT(ray_capsule(ray({0, 0.51f, 5}, {0, 0, -1}), a, b, r), 0.0f);
  EXPECT_LT(ray_capsule(ray({1.51f, 0, 5}, {0, 0, -1}), a, b, r), 0.0f);
  EXPECT_LT(ray_capsule(ray({0, 0, 5}, {0, 0, 1}), a, b, r), 0.0f);
  EXPECT_EQ(ray_capsule(ray({0.9f, 0.1f, 0}, {0, 0, 1}), a, b, r), 0.0f);
  // A sphere (a == b).
  EXPECT_NEAR(ray_capsule(ray({-1, 0, 5}, {0, 0, -1}), a, a, r), 4.5f, 1e-5f);
  EXPECT_LT(ray_capsule(ray({0, 0, 5}, {0, 0, -1}), a, a, r), 0.0f);
}

TEST(Picking, ThePointerFindsTheNearestCreatureAndSeesThroughScenery) {
  RenderScene s;
  s.creatures.resize(2);
  s.capsules.push_back(segment_capsule({-1, 0, -3}, {1, 0, -3}, 0.3f, glm::vec3(1), 0.0f));  // far
  s.capsules.back().creature = 0;
  s.capsules.push_back(segment_capsule({-1, 0, 0}, {1, 0, 0}, 0.3f, glm::vec3(1), 0.0f));  // near
  s.capsules.back().creature = 1;
  s.capsules.push_back(segment_capsule({-1, 0, 2}, {1, 0, 2}, 0.5f, glm::vec3(1), 0.0f));  // weed
  s.capsules.back().creature = -1;
  float d = 0.0f;
  EXPECT_EQ(pick_creature(ray({0, 0, 5}, {0, 0, -1}), s, &d), 1);
  EXPECT_NEAR(d, 4.7f, 1e-4f);
  EXPECT_EQ(pick_creature(ray({0, 0, -1}, {0, 0, -1}), s, &d), 0);  // behind the near one
  EXPECT_NEAR(d, 1.7f, 1e-4f);
  EXPECT_EQ(pick_creature(ray({0, 2, 5}, {0, 0, -1}), s, &d), -1);
  EXPECT_EQ(d, -1.0f);
}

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
