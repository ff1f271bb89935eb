// Stage-1 evaluation speed: evaluations per second, thread scaling, the evaluator's cost
// over bare ODE stepping of the same bodies, and the pause between generations.
//   build/release/evolve_bench                      (all)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "evolve/checkpoint.h"
#include "evolve/evaluator.h"
#include "evolve/evolution.h"
#include "evolve/selection.h"
#include "genome/expand.h"
#include "sim/swimmer.h"

namespace {

// A generation-sized batch: with a few dozen bodies of 3-10 links the last, longest evaluation
// leaves one thread idle and understates the scaling (24 bodies: 1.7x; a real generation of 300:
// 1.98x, from `evoquarium evolve --threads 1|2`).
constexpr int kBatch = 120;
constexpr int kSteps = 300;

// The same random bodies for every benchmark (generation 0 of seed 7).
const std::vector<evo::Individual>& batch() {
  static const std::vector<evo::Individual> pop = evo::initial_population(kBatch, 7, false);
  return pop;
}

std::vector<const evo::Genome*> genomes() {
  std::vector<const evo::Genome*> g;
  for (const auto& i : batch()) g.push_back(&i.genome);
  return g;
}

// Evaluations per second on a pool of state.range(0) threads. /1 against BM_BareSwimmerStepping
// is the evaluator's cost (expansion, fitness meter, pool hand-off); /2 against /1 the scaling.
void BM_EvaluateBatch(benchmark::State& state) {
  evo::ThreadEvaluator ev(int(state.range(0)));
  evo::SwimTrial trial;
  trial.steps = kSteps;
  const auto g = genomes();
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(g, trial));
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["evals_per_s"] = benchmark::Counter(double(state.iterations() * kBatch), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluateBatch)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// The floor: the same bodies, already expanded, driven and stepped for the same number of
// steps (stopping at a blow-up as the evaluator does), nothing else.
void BM_BareSwimmerStepping(benchmark::State& state) {
  std::vector<evo::BodyPlan> plans;
  for (const auto& i : batch()) plans.push_back(evo::expand(i.genome));
  for (auto _ : state) {
    for (const evo::BodyPlan& p : plans) {
      evo::Swimmer s(p);
      for (int k = 0; k < kSteps; ++k) {
        s.drive_controllers();
        if (!s.step()) break;
      }
      benchmark::DoNotOptimize(s.time());
    }
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["evals_per_s"] = benchmark::Counter(double(state.iterations() * kBatch), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareSwimmerStepping)->UseRealTime()->Unit(benchmark::kMillisecond);

// What the evaluation threads wait for after every generation of `evoquarium evolve`: its files
// (the checkpoint of all 300 creatures, generations.csv, best.creature.json), each written
// atomically. A 100-generation paper-scale run pays it 100 times.
void BM_GenerationFiles(benchmark::State& state) {
  evo::EvolutionSettings s;
  s.population = 300;
  s.generations = 1;
  s.trial.steps = 20;  // a real population to save; how far it swam does not matter here
  evo::EvolutionState st = evo::start_evolution(s);
  evo::ThreadEvaluator ev(0);
  evo::run_generation(st, ev);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("evq_bench_files_" + std::to_string(::getpid()));
  for (auto _ : state) evo::write_generation_files(dir.string(), st);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}
BENCHMARK(BM_GenerationFiles)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
