// Creature-steps per second of the water world for chains of 3, 6 and 10 capsules with drag
// and motors, with dWorldStep and with dWorldQuickStep at several iteration counts.
//   build/release/physics_bench
// Counters: items_per_second = creature-steps/s on one core; swim_m = distance swum in the
// benchmark's first 1000 steps (a softer solver swims differently); blowups.
#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include "sim/swimmer.h"

namespace evo {
namespace {

// A chain of n capsules beating as a travelling wave; joints alternate hinge / universal.
BodyPlan chain(int n) {
  BodyPlan plan;
  plan.period = 0.6;
  plan.phase_offsets = true;
  PartPlan root;
  root.length = 0.4;
  root.radius = 0.12;
  root.start = {0, 0, -0.2};
  plan.parts.push_back(root);
  for (int i = 1; i < n; ++i) {
    PartPlan p;
    p.parent = i - 1;
    p.depth = i;
    p.length = 0.4;
    p.radius = 0.12;
    p.start = plan.parts[size_t(i - 1)].end();
    p.joint = i % 2 ? JointType::Hinge : JointType::Universal;
    p.range = {0.7, 0.4};
    for (auto& m : p.motor) {
      m.curve.count = 3;
      m.curve.points[0] = 1.0;
      m.curve.points[1] = -0.3;
      m.curve.points[2] = -0.7;
    }
    p.motor[0].phase = 0.12 * i;
    p.motor[1].phase = 0.12 * i + 0.25;
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  return plan;
}

void run(benchmark::State& state, Stepper stepper) {
  const BodyPlan plan = chain(int(state.range(0)));
  SimConfig cfg;
  cfg.stepper = stepper;
  cfg.quick_iterations = int(state.range(1));
  auto swimmer = std::make_unique<Swimmer>(plan, cfg);
  const glm::dvec3 start = swimmer->centre_of_mass();
  double swim = -1.0;
  int blowups = 0;
  for (auto _ : state) {
    swimmer->drive_controllers();
    if (!swimmer->step()) {
      ++blowups;
      swimmer = std::make_unique<Swimmer>(plan, cfg);
    }
    if (swimmer->steps() == 1000 && swim < 0) swim = glm::length(swimmer->centre_of_mass() - start);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["swim_m"] = swim;
  state.counters["blowups"] = blowups;
}

void BM_WorldStep(benchmark::State& s) { run(s, Stepper::Step); }
void BM_QuickStep(benchmark::State& s) { run(s, Stepper::QuickStep); }

BENCHMARK(BM_WorldStep)->ArgsProduct({{3, 6, 10}, {0}})->MinTime(1.0);
BENCHMARK(BM_QuickStep)->ArgsProduct({{3, 6, 10}, {5, 10, 20, 40}})->MinTime(1.0);

}  // namespace
}  // namespace evo

BENCHMARK_MAIN();
