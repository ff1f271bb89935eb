// Stage-1 speeds must belong to the swimmer, not to the time step: evolution maximises
// whatever the integrator gives, so a scheme error that adds thrust is selected for.
#include <gtest/gtest.h>

#include <string>

#include "evolve/swim_fitness.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo {
namespace {

double speed_at(const BodyPlan& plan, double dt, double max_joint_speed = SimConfig{}.max_joint_speed,
                DragModel drag = SimConfig{}.drag_model) {
  SimConfig sim;
  sim.dt = dt;
  sim.max_joint_speed = max_joint_speed;
  sim.drag_model = drag;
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
  const BodyPlan plan = expand(c.genome);
  const double unlimited = 1e9;
  const double coarse = speed_at(plan, 0.01, unlimited), fine = speed_at(plan, 0.00125, unlimited);
  EXPECT_GT(fine, 0.3);  // it does swim (0.387 m/s)
  EXPECT_NEAR(coarse, fine, 0.05 * fine);
}

// The bundled stage-1 champion, evolved with the mid-step drag and the joint speed limit
// (300 x 100 x 1500, seed 1): its speed is the swimmer's, 0.533 m/s at dt = 0.01 and
// 0.521 m/s at 0.00125.
TEST(TimeStep, TheBundledChampionSwimsTheSameAtAFinerStep) {
  const Creature c = load_creature(std::string(EVQ_SOURCE_DIR) + "/assets/creatures/darter.creature.json");
  const BodyPlan plan = expand(c.genome);
  const double coarse = speed_at(plan, 0.01), fine = speed_at(plan, 0.00125);
  EXPECT_GT(fine, 0.5);
  EXPECT_NEAR(coarse, fine, 0.03 * fine);
}

// The champion of the paper's scale under the open-end drag (`evolve --drag open-ends`,
// 300 x 100 x 1500, seed 1, phase genes): 10 links, 2.87 m, 3.417 m/s at dt = 0.01 and
// 3.438 m/s at 0.00125 over 20 s (1.2 BL/s).
TEST(TimeStep, TheOpenEndsChampionSwimsTheSameAtAFinerStep) {
  const Creature c = load_creature(std::string(EVQ_SOURCE_DIR) + "/tests/evolve/data/cruiser.creature.json");
  const BodyPlan plan = expand(c.genome);
  const double unchanged = SimConfig{}.max_joint_speed;
  const double coarse = speed_at(plan, 0.01, unchanged, DragModel::OpenEnds);
  const double fine = speed_at(plan, 0.00125, unchanged, DragModel::OpenEnds);
  EXPECT_GT(fine, 3.0);
  EXPECT_NEAR(coarse, fine, 0.03 * fine);
}

}  // namespace
}  // namespace evo
