// How far stage 1 scales over MPI ranks, estimated from a measured paper-scale run: every
// individual's evaluation time and rank 0's own work per generation (selection, variation,
// score reuse, the best's speed report, the run files) are recorded, then each generation is
// replayed with the farm's rule (dist/task_farm.h: items in index order, each to the first
// free thread) on R ranks of one thread. A generation ends when its slowest body does, so a
// few long bodies hold many ranks idle.
//   build/release/mpi_scaling_bench [population steps generations threads]   (default 300 1500 4 2)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <mutex>
#include <numeric>
#include <queue>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/thread_pool.h"
#include "evolve/checkpoint.h"
#include "evolve/evaluator.h"
#include "evolve/evolution.h"
#include "sim/ode_context.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The threaded evaluator, timing each evaluation.
class TimingEvaluator final : public evo::Evaluator {
 public:
  explicit TimingEvaluator(int threads) : pool_(threads, [] { evo::ensure_ode_thread(); }) {}
  std::vector<evo::SwimScore> evaluate(const std::vector<const evo::Genome*>& genomes, const evo::SwimTrial& trial,
                                       const std::function<void(size_t)>&) override {
    std::vector<evo::SwimScore> scores(genomes.size());
    last.assign(genomes.size(), 0.0);
    const auto t0 = Clock::now();
    pool_.parallel_for(genomes.size(), [&](size_t i) {
      const auto t = Clock::now();
      scores[i] = evo::evaluate_genome(*genomes[i], trial);
      last[i] = since(t);
    });
    wall = since(t0);
    return scores;
  }
  int concurrency() const override { return pool_.size(); }
  std::vector<double> last;  // seconds per item of the last batch
  double wall = 0.0;

 private:
  evo::ThreadPool pool_;
};

// The farm's dispatch replayed: items in order, each to the thread that frees first.
double makespan(const std::vector<double>& costs, int threads) {
  std::priority_queue<double, std::vector<double>, std::greater<double>> free_at;
  for (int i = 0; i < threads; ++i) free_at.push(0.0);
  double end = 0.0;
  for (double c : costs) {
    const double t = free_at.top() + c;
    free_at.pop();
    free_at.push(t);
    end = std::max(end, t);
  }
  return end;
}

}  // namespace

int main(int argc, char** argv) {
  const int population = argc > 1 ? std::atoi(argv[1]) : 300;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 1500;
  const int generations = argc > 3 ? std::atoi(argv[3]) : 4;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  evo::EvolutionSettings s;
  s.population = population;
  s.generations = generations;
  s.trial.steps = steps;
  evo::EvolutionState st = evo::start_evolution(s);
  TimingEvaluator ev(threads);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("evq_scaling_" + std::to_string(::getpid()))).string();

  std::vector<std::vector<double>> costs;
  std::vector<double> master;
  std::printf("mpi_scaling_bench: population %d, %d steps, %d generations measured on %d threads\n", population, steps,
              generations, threads);
  std::printf("gen  evals  sum_s   mean_ms  p50_ms  p90_ms  max_ms  rank0_s\n");
  for (int g = 0; g < generations; ++g) {
    const auto t0 = Clock::now();
    evo::run_generation(st, ev);
    evo::write_generation_files(dir, st);  // rank 0 writes them between generations
    const double total = since(t0);
    std::vector<double> c = ev.last;
    costs.push_back(c);
    master.push_back(total - ev.wall);
    std::sort(c.begin(), c.end());
    const double sum = std::accumulate(c.begin(), c.end(), 0.0);
    auto q = [&](double f) { return c.empty() ? 0.0 : 1e3 * c[size_t(f * double(c.size() - 1))]; };
    std::printf("%3d  %5zu  %6.2f  %7.1f  %6.1f  %6.1f  %6.1f  %7.3f\n", g, c.size(), sum,
                c.empty() ? 0.0 : 1e3 * sum / double(c.size()), q(0.5), q(0.9), q(1.0), master.back());
  }
  std::filesystem::remove_all(dir);

  // Per generation on R one-thread ranks: rank 0's work, then the replayed evaluation.
  double serial = 0.0;
  for (size_t g = 0; g < costs.size(); ++g)
    serial += master[g] + std::accumulate(costs[g].begin(), costs[g].end(), 0.0);
  const double per_gen_serial = serial / double(costs.size());
  std::printf("\nranks  s/generation  speed-up  efficiency  (evaluation bound: the slowest body)  %d-generation run\n",
              100);
  for (int ranks : {1, 2, 8, 32, 128}) {
    double t = 0.0, bound = 0.0;
    for (size_t g = 0; g < costs.size(); ++g) {
      t += master[g] + makespan(costs[g], ranks);
      bound += costs[g].empty() ? 0.0 : *std::max_element(costs[g].begin(), costs[g].end());
    }
    const double per_gen = t / double(costs.size());
    std::printf("%5d  %12.3f  %8.1f  %9.0f%%  %8.3f s                          %6.0f s\n", ranks, per_gen,
                per_gen_serial / per_gen, 100.0 * per_gen_serial / per_gen / ranks, bound / double(costs.size()),
                100.0 * per_gen);
  }
  return 0;
}
