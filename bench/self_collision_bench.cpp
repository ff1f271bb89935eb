// The cost of self-collision (SimConfig::self_collision): steps per second of random 6-10
// link bodies with and without it.   build/release/self_collision_bench
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "genome/expand.h"
#include "genome/operators.h"
#include "sim/swimmer.h"

namespace {

// 24 random genomes whose bodies have 6 to 10 links, the same ones every run.
const std::vector<evo::BodyPlan>& bodies() {
  static const std::vector<evo::BodyPlan> plans = [] {
    std::vector<evo::BodyPlan> out;
    evo::Rng rng(31);
    while (out.size() < 24) {
      evo::BodyPlan p = evo::expand(evo::random_genome(rng));
      if (p.parts.size() >= 6) out.push_back(std::move(p));
    }
    return out;
  }();
  return plans;
}

// Each iteration steps every body once (after 100 steps of swimming, so limbs are moving);
// a blown-up body is rebuilt so the work per iteration stays the same.
void BM_RandomBodies(benchmark::State& state) {
  evo::SimConfig cfg;
  cfg.self_collision = state.range(0) != 0;
  std::vector<std::unique_ptr<evo::Swimmer>> swimmers;
  for (const auto& p : bodies()) {
    swimmers.push_back(std::make_unique<evo::Swimmer>(p, cfg));
    for (int i = 0; i < 100; ++i) {
      swimmers.back()->drive_controllers();
      swimmers.back()->step();
    }
  }
  for (auto _ : state) {
    for (size_t i = 0; i < swimmers.size(); ++i) {
      if (swimmers[i]->blown_up()) swimmers[i] = std::make_unique<evo::Swimmer>(bodies()[i], cfg);
      swimmers[i]->drive_controllers();
      swimmers[i]->step();
    }
  }
  state.SetItemsProcessed(state.iterations() * int64_t(swimmers.size()));  // body-steps
}
BENCHMARK(BM_RandomBodies)->ArgName("self_collision")->Arg(0)->Arg(1)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
