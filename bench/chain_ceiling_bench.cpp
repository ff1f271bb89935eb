// How fast, and at what cost, can a hand-made undulating chain swim in the default physics
// (muscle physics, the default water)? A grid of 1296 chains, none of them evolved, so the
// figures bound what the physics allows rather than what a search found (docs/physics.md,
// What the physics allows).
//   build/release/chain_ceiling_bench [WATER] [DT]   (about 25 s on one core)
// WATER is any water name (sim/sim_config.h; default: the default water), DT the time step.
// Prints the fastest chain, the fastest with its joints in step, and for each speed the chain
// with the lowest cost of transport that reaches it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "evolve/swim_fitness.h"
#include "sim/body_plan.h"
#include "sim/sim_config.h"

namespace evo {
namespace {

struct Chain {
  int links;
  double length, radius;  // each capsule's L and R, m
  double amplitude;       // the first joint's range, rad
  double growth;          // each further joint's range is this times its parent's
  double period;          // D, s
  double lag;             // phase between neighbouring joints, periods (0: in step)
};

BodyPlan body(const Chain& c) {
  BodyPlan plan;
  plan.period = c.period;
  plan.phase_offsets = true;
  for (int i = 0; i < c.links; ++i) {
    PartPlan p;
    p.parent = i - 1;
    p.depth = i;
    p.length = c.length;
    p.radius = c.radius;
    p.start = i == 0 ? glm::dvec3(0.0) : plan.parts[size_t(i - 1)].end();
    const double a = std::min(1.5, c.amplitude * std::pow(c.growth, i));
    p.range = {a, a};
    p.motor[0].curve.count = 2;  // a sinusoid
    p.motor[0].curve.points[0] = 1.0;
    p.motor[0].curve.points[1] = -1.0;
    p.motor[0].phase = std::fmod(10.0 + c.lag * i, 1.0);
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  return plan;
}

struct Result {
  Chain chain;
  SwimReport swim;
};

void print(const char* what, const Result& r) {
  const Chain& c = r.chain;
  std::printf("%-28s %5.3f BL/s  CoT %6.3f  %5.1f W/kg | %2d links L %.2f R %.2f amp %.2f x%.2f D %.2f lag %+.2f\n",
              what, r.swim.speed_bl_per_s, r.swim.cost_of_transport, r.swim.power_w_per_kg, c.links, c.length, c.radius,
              c.amplitude, c.growth, c.period, c.lag);
}

}  // namespace
}  // namespace evo

int main(int argc, char** argv) {
  using namespace evo;
  SimConfig sim;
  if (argc > 1 && !parse_drag_model(argv[1], &sim.drag_model)) {
    std::fprintf(stderr, "chain_ceiling_bench: water \"%s\" is not %s\n", argv[1], drag_model_choices().c_str());
    return 2;
  }
  if (argc > 2) sim.dt = std::atof(argv[2]);
  std::vector<Result> results;
  for (int n : {5, 7, 10})
    for (double l : {0.2, 0.35})
      for (double r : {0.1, 0.15})
        for (double amp : {0.3, 0.5, 0.8})
          for (double growth : {1.0, 1.15})
            for (double d : {0.3, 0.5, 0.8})
              for (double lag : {0.0, -0.1, -0.2, -0.3, 0.1, 0.2}) {
                const Chain c{n, l, r, amp, growth, d, lag};
                const SwimReport s = measure_swim(body(c), kSpeedReportSeconds, sim);
                if (!s.blew_up) results.push_back({c, s});
              }
  std::printf("%zu chains swam %.0f s from rest (muscle physics, water \"%s\", dt %g s)\n", results.size(),
              kSpeedReportSeconds, drag_model_name(sim.drag_model), sim.dt);
  auto faster = [](const Result& a, const Result& b) { return a.swim.speed_bl_per_s < b.swim.speed_bl_per_s; };
  print("fastest", *std::max_element(results.begin(), results.end(), faster));
  std::vector<Result> in_step;
  for (const Result& r : results)
    if (r.chain.lag == 0.0) in_step.push_back(r);
  if (!in_step.empty()) print("fastest in step", *std::max_element(in_step.begin(), in_step.end(), faster));
  for (double v : {0.2, 0.4, 0.6, 0.8, 1.0, 1.25, 1.5}) {
    const Result* best = nullptr;
    for (const Result& r : results)
      if (r.swim.speed_bl_per_s >= v && (!best || r.swim.cost_of_transport < best->swim.cost_of_transport)) best = &r;
    char what[64];
    std::snprintf(what, sizeof what, "cheapest at >= %.1f BL/s", v);
    if (best) print(what, *best);
  }
  return 0;
}
