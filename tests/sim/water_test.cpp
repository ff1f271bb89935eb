// The table of waters (sim/water.h): every DragModel has one row, its name reads back, and a
// Swimmer applies exactly the forces its water's row names.
#include "sim/water.h"

#include <gtest/gtest.h>
#include <ode/ode.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <set>
#include <string>

#include "sim/swimmer.h"

namespace evo {
namespace {

constexpr DragModel kEveryDragModel[] = {DragModel::Paper, DragModel::CrossFlow, DragModel::OpenEnds, DragModel::Water,
                                         DragModel::Reactive};

TEST(WaterTable, EveryDragModelHasOneRowWhoseNameReadsBack) {
  ASSERT_EQ(std::size(kWaterModels), std::size(kEveryDragModel));
  std::set<std::string> names;
  for (DragModel m : kEveryDragModel) {
    const WaterModel& w = water_model(m);
    EXPECT_EQ(w.model, m);
    EXPECT_STREQ(drag_model_name(m), w.name);
    EXPECT_GT(std::string(w.description).size(), 10u) << w.name;
    DragModel back = m == DragModel::Paper ? DragModel::Reactive : DragModel::Paper;
    ASSERT_TRUE(parse_drag_model(w.name, &back)) << w.name;
    EXPECT_EQ(back, m);
    names.insert(w.name);
  }
  EXPECT_EQ(names.size(), std::size(kEveryDragModel));
  DragModel unchanged = DragModel::Water;
  EXPECT_FALSE(parse_drag_model("sea", &unchanged));
  EXPECT_EQ(unchanged, DragModel::Water);
}

TEST(WaterTable, ErrorMessagesListTheWatersNewRunsMayChooseFirst) {
  EXPECT_EQ(drag_model_choices(), "\"reactive\", \"paper\", \"water\", \"crossflow\" or \"open-ends\"");
  EXPECT_EQ(water_choices(), "\"reactive\" or \"paper\"");
  // The choices for new runs and the older files' waters are every row once.
  std::set<DragModel> listed(std::begin(kWaters), std::end(kWaters));
  listed.insert(std::begin(kOlderWaters), std::end(kOlderWaters));
  EXPECT_EQ(listed.size(), std::size(kWaters) + std::size(kOlderWaters));
  EXPECT_EQ(listed.size(), std::size(kWaterModels));
  EXPECT_EQ(kWaters[0], SimConfig{}.drag_model);  // the default first
}

// One step of a lone capsule sliding obliquely and spinning about its x axis. With the wake off
// the velocities change by exactly the row's drag force and torque over the step (a lone
// capsule's ends are open, the mid-step prediction restarts at the kick, and so little drag is
// far from the energy guard); the reactive water's trailing end adds the wake's reaction.
TEST(WaterTable, ASwimmerAppliesTheForcesOfItsWatersRow) {
  const double R = 0.12, L = 0.5, dt = 0.01;
  BodyPlan plan;
  PartPlan p;
  p.radius = R;
  p.length = L;
  p.start = {0, 0, -L / 2};
  plan.parts.push_back(p);
  dMass mass;
  dMassSetCapsule(&mass, kBodyDensity, 3, R, L);
  const glm::dvec3 v0(0.3, -0.1, 0.4), w0(1.5, 0, 0);
  std::set<std::array<double, 3>> velocities;
  for (const WaterModel& water : kWaterModels) {
    SimConfig cfg;
    cfg.drag_model = water.model;
    cfg.dt = dt;
    Swimmer s(plan, cfg);
    s.set_part_velocity(0, v0, w0);
    ASSERT_TRUE(s.step());
    const CapsuleShape shape{R, L};
    const glm::dvec3 drag_only = v0 + water.drag_force(shape, {0, 0, 1}, v0, kWaterDensity) * (dt / mass.mass);
    const double kx = water.torque_coefficients(shape, kWaterDensity).x;
    const glm::dvec3 v = s.part(0).velocity;
    if (!water.wake) {
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(v[a], drag_only[a], 1e-14) << water.name << " axis " << a;
      EXPECT_NEAR(s.part(0).angular_velocity.x, w0.x - kx * w0.x * w0.x * dt / mass.I[0], 1e-12) << water.name;
    } else {
      EXPECT_GT(glm::length(v - drag_only), 1e-5) << water.name;
    }
    velocities.insert({v.x, v.y, v.z});
  }
  EXPECT_EQ(velocities.size(), std::size(kWaterModels));  // no two rows swim alike
}

}  // namespace
}  // namespace evo
