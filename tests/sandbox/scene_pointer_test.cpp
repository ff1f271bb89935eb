// The GL-free parts of follow the pointer, the race and the demo's wandering target: the pick
// on the water, the target follower paced like the tank, the lanes, and the simulation thread.
#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <thread>

#include "brain/path.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scene/path_race.h"
#include "scene/pointer_pick.h"
#include "scene/pointer_swim.h"
#include "scene/sim_thread.h"
#include "scene/wander.h"

namespace evo {
namespace {

const char* kFollower = EVQ_SOURCE_DIR "/assets/creatures/paddler-follow.creature.json";

TEST(PointerPick, APointAtTheCreaturesDepthProjectedToAPixelPicksBackToItself) {
  OrbitCamera cam;
  cam.target = {0.5f, -0.3f, 1.0f};
  cam.yaw = 1.1f;
  cam.pitch = 0.5f;
  cam.distance = 8.0f;
  const float depth = -0.3f;
  for (float x : {-3.0f, 0.0f, 2.5f})
    for (float z : {-2.0f, 0.0f, 3.0f}) {
      const glm::vec3 world(cam.target.x + x, depth, cam.target.z + z);
      glm::vec2 px;
      ASSERT_TRUE(project_to_pixel(cam, world, 1280.0f, 720.0f, &px));
      const std::optional<glm::vec3> hit = pointer_on_water(cam, px.x, px.y, 1280.0f, 720.0f, depth);
      ASSERT_TRUE(hit.has_value()) << x << " " << z;
      EXPECT_NEAR(hit->y, depth, 1e-5f);
      EXPECT_LT(glm::distance(*hit, world), 2e-3f) << x << " " << z;
    }
}

TEST(PointerPick, NoTargetAboveTheHorizonOrPastTheCamerasReach) {
  OrbitCamera cam;
  cam.pitch = 0.1f;  // looking nearly level: the top of the view is sky, its middle far away
  cam.distance = 5.0f;
  const float depth = cam.target.y;
  // Top row: the ray climbs away from a plane below the eye.
  EXPECT_FALSE(pointer_on_water(cam, 640.0f, 0.0f, 1280.0f, 720.0f, depth).has_value());
  // Pixel by pixel down the middle column the hit comes nearer; the first hits are refused as
  // too far, the rest lie within reach, and none beyond it is ever returned.
  bool refused_far = false, accepted = false;
  for (float py = 0.0f; py < 720.0f; py += 1.0f) {
    const Ray ray = cam.pixel_ray(640.0f, py, 1280.0f, 720.0f);
    glm::vec3 plane_hit;
    const bool on_plane = intersect_plane_y(ray, depth, &plane_hit);
    const std::optional<glm::vec3> hit = pointer_on_water(cam, 640.0f, py, 1280.0f, 720.0f, depth);
    if (on_plane && glm::distance(plane_hit, ray.origin) > kMaxPointerReach) {
      refused_far = true;
      EXPECT_FALSE(hit.has_value());
    }
    if (hit) {
      accepted = true;
      EXPECT_LE(glm::distance(*hit, ray.origin), kMaxPointerReach);
    }
  }
  EXPECT_TRUE(refused_far);
  EXPECT_TRUE(accepted);
}

TEST(WanderingTarget, StaysInItsDiscUnderItsSpeedAtItsHeightAndIsSeeded) {
  const glm::dvec3 centre(1.0, -0.4, 2.0);
  const WanderingTarget a(centre, 3.0, 0.5, 7), b(centre, 3.0, 0.5, 7), c(centre, 3.0, 0.5, 8);
  double farthest = 0.0, fastest = 0.0, apart = 0.0;
  const double dt = 0.05;
  glm::dvec3 last = a.at(0.0);
  for (double t = dt; t < 3600.0; t += dt) {
    const glm::dvec3 p = a.at(t);
    EXPECT_EQ(p.y, centre.y);
    farthest = std::max(farthest, glm::distance(p, centre));
    fastest = std::max(fastest, glm::distance(p, last) / dt);
    apart = std::max(apart, glm::distance(p, c.at(t)));
    ASSERT_EQ(p, b.at(t));  // the same seed, the same wander, bit for bit
    last = p;
  }
  EXPECT_LE(farthest, 3.0);
  EXPECT_GT(farthest, 1.5);  // it wanders: an hour covers most of the disc
  EXPECT_LE(fastest, 0.5 * (1.0 + 1e-6));
  EXPECT_GT(fastest, 0.2);
  EXPECT_GT(apart, 1.0);  // another seed, another wander
}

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

// A model that counts: what the thread does with commands and frames, without physics.
struct Counter {
  struct Frame {
    int value = 0;
    double seconds = 0.0;
  };
  int value = 0;
  double seconds = 0.0;
  int advance(double s, int) {
    seconds += s;
    return 0;
  }
  Frame frame() const { return {value, seconds}; }
};

TEST(SimThread, AppliesPostedCommandsInOrderAndPublishesFrames) {
  SimThread<Counter> sim([] { return std::make_unique<Counter>(); });
  for (int i = 1; i <= 10; ++i) sim.post([i](Counter& c) { c.value = c.value * 2 + i; });
  const long after = sim.passes() + 2;  // a pass that began after the posts ended
  while (sim.passes() < after) std::this_thread::yield();
  std::shared_ptr<const Counter::Frame> f = sim.frame();
  ASSERT_TRUE(f);
  int expected = 0;
  for (int i = 1; i <= 10; ++i) expected = expected * 2 + i;
  EXPECT_EQ(f->value, expected);
  EXPECT_GE(f->seconds, 0.0);
  EXPECT_TRUE(sim.error().empty());
}

TEST(SimThread, AModelThatCannotBeMadeIsAnErrorNotAFrame) {
  struct Failing : Counter {};
  SimThread<Failing> sim([]() -> std::unique_ptr<Failing> { throw InputError("no such creature"); });
  while (sim.error().empty()) std::this_thread::yield();
  EXPECT_EQ(sim.error(), "no such creature");
  EXPECT_FALSE(sim.frame());
}

TEST(SimThread, RunsThePointerFollowerOnItsOwnThreadAndTakesEachNewTarget) {
  const Creature c = load_creature(kFollower);
  const BodyPlan plan = expand(c.genome);
  const Network brain = network_from_record(c.brains[0], plan.dof(), kFollower, 0);
  FollowParams params;
  params.sim = creature_sim(c);
  SimThread<PointerSwim> sim([&] { return std::make_unique<PointerSwim>(plan, brain, 1, params, glm::dvec3(0.0)); });
  for (int k = 1; k <= 5; ++k) {
    const glm::dvec3 target(double(k), 0.0, -double(k));
    sim.post([target](PointerSwim& p) { p.set_target(target); });
    const long after = sim.passes() + 2;
    while (sim.passes() < after && sim.error().empty()) std::this_thread::yield();
    ASSERT_TRUE(sim.error().empty()) << sim.error();
    const std::shared_ptr<const PointerSwim::Frame> f = sim.frame();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->target, target);
    EXPECT_EQ(glm::dvec3(f->scene.target), glm::dvec3(glm::vec3(target)));
    EXPECT_EQ(f->scene.creatures.size(), 1u);
  }
}

}  // namespace
}  // namespace evo
