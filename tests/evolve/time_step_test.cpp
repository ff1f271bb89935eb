// Stage-1 speeds must belong to the swimmer, not to the time step: evolution maximises
// whatever the integrator gives, so a scheme error that adds thrust is selected for.
#include <gtest/gtest.h>

#include <string>

#include "assets.h"
#include "evolve/swim_fitness.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

// These creatures are servo-era files: they swim in the physics and water they name
// (creature_sim), as every command swims them.
double speed_at(const Creature& c, double dt, double max_joint_speed = SimConfig{}.max_joint_speed) {
  const BodyPlan plan = expand(c.genome);
  SimConfig sim = creature_sim(c);
  sim.dt = dt;
  sim.max_joint_speed = max_joint_speed;
  const SwimReport r = measure_swim(plan, 20.0, sim);
  EXPECT_FALSE(r.blew_up) << "dt " << dt;
  return r.speed_m_per_s;
}

// Evolved under drag taken from the start of each step, this darter swam 0.78 m/s at
// dt = 0.01 and 0.38 m/s at dt = 0.000625: its thrust came from the one-step lag of the
// drag behind its fins. With drag at the predicted mid-step velocity (Swimmer::apply_drag)
// the speed at the production step must match a step eight times finer. (Its strokes reach
// 17 rad/s; the joint speed limit, a separate decision tested below, is lifted here.)
TEST(TimeStep, TheDarterThatLivedOnTheDragLagSwimsTheSameAtAFinerStep) {
  const Creature c = load_creature(std::string(EVQ_SOURCE_DIR) + "/tests/evolve/data/lagging-darter.creature.json");
  const double unlimited = 1e9;
  const double coarse = speed_at(c, 0.01, unlimited), fine = speed_at(c, 0.00125, unlimited);
  EXPECT_GT(fine, 0.3);  // it does swim (0.387 m/s)
  EXPECT_NEAR(coarse, fine, 0.05 * fine);
}

// The bundled stage-1 champion, evolved with the mid-step drag and the joint speed limit
// (300 x 100 x 1500, seed 1): its speed is the swimmer's, 0.533 m/s at dt = 0.01 and
// 0.521 m/s at 0.00125.
TEST(TimeStep, TheBundledChampionSwimsTheSameAtAFinerStep) {
  const Creature c = test::darter_creature();
  const double coarse = speed_at(c, 0.01), fine = speed_at(c, 0.00125);
  EXPECT_GT(fine, 0.5);
  EXPECT_NEAR(coarse, fine, 0.03 * fine);
}

// The servo-era open-ends champion (tests/evolve/data/streak, retired from assets/ because
// its speed came from the servo-era mirror rule; bred with `evolve --drag open-ends`,
// 300 x 300 x 1500, seed 1, phase genes; 10 links, 2.75 m), in the water its file names:
// 4.661 m/s at dt = 0.01 and 4.626 m/s at 0.00125 over 20 s, 1.70 and 1.68 BL/s. Finer
// steps scatter by 2-4 % either way (4.45 at 0.005, 4.44 at 0.000625) without a trend.
TEST(TimeStep, TheOpenEndsChampionSwimsOverOneAndAHalfBodyLengthsASecondAtAnyStep) {
  const Creature c = load_creature(std::string(EVQ_SOURCE_DIR) + "/tests/evolve/data/streak.creature.json");
  ASSERT_EQ(c.drag, DragModel::OpenEnds);
  const BodyPlan plan = expand(c.genome);
  const double unchanged = SimConfig{}.max_joint_speed;
  const double coarse = speed_at(c, 0.01, unchanged);
  const double fine = speed_at(c, 0.00125, unchanged);
  EXPECT_GT(fine / body_length(plan), 1.5);
  EXPECT_GT(coarse / body_length(plan), 1.5);
  EXPECT_NEAR(coarse, fine, 0.03 * fine);
}

}  // namespace
}  // namespace evo
