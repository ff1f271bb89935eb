// The simulation thread: posted commands in order, frames published, errors said.
#include "app/sim_thread.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <thread>

#include "app/pointer_swim.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

const char* kFollower = EVQ_SOURCE_DIR "/assets/creatures/paddler-follow.creature.json";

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
