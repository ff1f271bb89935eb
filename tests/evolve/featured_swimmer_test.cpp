// The sandbox's first creature is an honest swimmer (docs/stage1.md, The bundled stage-1
// creatures): its speed belongs to the body, not to the time step, it is cheap to run, and
// it neither rolls nor drifts sideways. Each aim is checked as `evoquarium swim --json`
// measures it, 10 s from rest, at the production step and at an eighth of it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "evolve/swim_fitness.h"
#include "evolve/torso_swing.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

Creature skipper() { return load_creature(std::string(EVQ_SOURCE_DIR) + "/assets/creatures/skipper.creature.json"); }

SwimReport swim_at(const Creature& c, double dt) {
  SimConfig sim = creature_sim(c);
  sim.dt = dt;
  return measure_swim(expand(c.genome), kSpeedReportSeconds, sim);
}

// Bred on from clapper with a rudder (docs/stage1.md, A rudder): 1.570 BL/s and 1.566 at dt
// 0.00125, cost of transport 0.294 and 0.274, roll 0.26° and 0.34°, sideways 0.0000 m of 13.7
// at both steps.
TEST(FeaturedSwimmer, SwimsOverOneAndAHalfBodyLengthsASecondForUnderAThirdOfItsWeight) {
  const Creature c = skipper();
  const SwimReport coarse = swim_at(c, 0.01), fine = swim_at(c, 0.00125);
  for (const SwimReport* r : {&coarse, &fine}) {
    ASSERT_FALSE(r->blew_up);
    ASSERT_TRUE(r->has_work);
    EXPECT_GE(r->speed_bl_per_s, 1.5);
    EXPECT_LE(r->cost_of_transport, 0.3);
    EXPECT_LE(r->torso_roll_deg, 20.0);
    // The mirrored pair beats symmetrically: no sideways drift.
    EXPECT_LT(std::abs(r->displacement_m.y), 0.01 * r->distance_m);
  }
  EXPECT_NEAR(coarse.speed_bl_per_s, fine.speed_bl_per_s, 0.05 * fine.speed_bl_per_s);
}

// "The torso" is the part closest to the centre of mass on average; none of the parts rolls
// more than the aim, whichever is taken.
TEST(FeaturedSwimmer, NoPartRollsMoreThanTwentyDegrees) {
  const Creature c = skipper();
  const BodyPlan plan = expand(c.genome);
  const SimConfig sim = creature_sim(c);
  Swimmer swimmer(plan, sim);
  std::vector<std::vector<glm::dmat3>> rotations(plan.parts.size());
  const int steps = int(std::lround(kSpeedReportSeconds / sim.dt));
  for (int i = 0; i < steps; ++i) {
    swimmer.drive_controllers();
    ASSERT_TRUE(swimmer.step());
    for (size_t p = 0; p < plan.parts.size(); ++p) rotations[p].push_back(swimmer.part(int(p)).rotation);
  }
  const size_t first_period = size_t(std::lround(plan.period / sim.dt));
  for (size_t p = 0; p < plan.parts.size(); ++p) {
    const TorsoSwing s = torso_swing(rotations[p], first_period);
    EXPECT_LE(s.roll_deg, 20.0) << "part " << p;
  }
}

}  // namespace
}  // namespace evo
