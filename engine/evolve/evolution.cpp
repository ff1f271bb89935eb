#include "evolve/evolution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/number_text.h"
#include "evolve/score_reuse.h"
#include "evolve/settings_fields.h"
#include "genome/expand.h"

namespace evo {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::string validate_settings(const EvolutionSettings& s) {
  // Each field against its bounds (evolve/settings_fields.h), then the rules that join fields.
  if (std::string problem = check_setting_fields(evolution_fields(), s); !problem.empty()) return problem;
  // Servo motors report no work, so a budget there would be silently ignored: refused instead.
  if (s.trial.params.max_cost_of_transport > 0.0 && s.trial.sim.physics != Physics::Muscle)
    return "max_cost_of_transport: needs muscle physics (servo motors report no work)";
  const SteerTrial& steer = s.trial.steer;
  if (steer.seconds < steer.settle_seconds + 3 * kTurnSampleSeconds) {
    std::string problem = "steer.seconds: must leave three samples after the settle time (steer.settle_seconds + ";
    return problem.append(shortest_decimal(3 * kTurnSampleSeconds)).append(" s)");
  }
  const SelectionSettings& q = s.selection;
  if (q.reproduction + q.crossover > 1.0) return "reproduction: reproduction and crossover shares sum to more than 1";
  return "";
}

double cutoff_threshold(const std::vector<Individual>& previous, double ratio) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Individual& ind : previous)
    if (ind.evaluated && ind.score.completed()) lowest = std::min(lowest, ind.fitness());
  return std::isfinite(lowest) ? ratio * lowest : 0.0;
}

EvolutionState start_evolution(const EvolutionSettings& s) {
  EvolutionState st;
  st.settings = s;
  return st;
}

std::string founder_mismatch(const Creature& c, const EvolutionSettings& s) {
  if (c.physics != s.trial.sim.physics)
    return std::string("physics: ") + physics_name(c.physics) + ", the run breeds in " +
           physics_name(s.trial.sim.physics);
  if (c.drag != s.trial.sim.drag_model)
    return std::string("drag: ") + drag_model_name(c.drag) + ", the run's water is " +
           drag_model_name(s.trial.sim.drag_model);
  if (c.genome.phase_offsets != s.phase_offsets)
    return std::string("genome.phase_offsets: ") + (c.genome.phase_offsets ? "true, the run evolves without phase genes"
                                                                           : "false, the run evolves phase genes");
  return "";
}

GenerationStats population_stats(const std::vector<Individual>& pop, int generation) {
  GenerationStats g;
  g.generation = generation;
  if (pop.empty()) return g;
  g.best = -std::numeric_limits<double>::infinity();
  g.min = std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const Individual& ind : pop) {
    g.best = std::max(g.best, ind.fitness());
    g.min = std::min(g.min, ind.fitness());
    sum += ind.fitness();
    g.blowups += ind.score.blew_up;
    g.cutoffs += ind.score.cut_off;
  }
  g.mean = sum / double(pop.size());
  return g;
}

double best_speed_bl_per_s(const std::vector<Individual>& pop, const SimConfig& sim) {
  const std::vector<int> ranked = rank_population(pop);
  if (ranked.empty()) return 0.0;
  return measure_swim(expand(pop[size_t(ranked[0])].genome), kSpeedReportSeconds, sim).speed_bl_per_s;
}

GenerationStats run_generation(EvolutionState& state, Evaluator& evaluator,
                               const std::function<void(size_t, size_t)>& on_progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const EvolutionSettings& s = state.settings;
  const int gen = state.generation + 1;
  std::vector<Individual> next = gen == 0 ? initial_population(s.population, s.seed, s.phase_offsets, state.founders,
                                                               s.selection.mutation_strength)
                                          : next_generation(state.population, s.seed, gen, s.selection);

  SwimTrial trial = s.trial;
  trial.cutoff_threshold = gen == 0 ? 0.0 : cutoff_threshold(state.population, s.cutoff_ratio);

  // Bodies simulated for the previous generation, by phenotype (score_reuse.h).
  std::unordered_map<std::string, const SwimScore*> known;
  for (const Individual& ind : state.population) {
    if (!ind.evaluated) continue;
    const auto [it, fresh] = known.emplace(phenotype_key(expand(ind.genome)), &ind.score);
    if (!fresh && it->second->cut_off && !ind.score.cut_off) it->second = &ind.score;  // the fuller record
  }

  std::vector<size_t> pending;
  std::vector<const Genome*> genomes;
  int reused = 0;
  for (size_t i = 0; i < next.size(); ++i) {
    // A carried elite that was cut off has only a partial score; it runs again in full
    // (under this generation's threshold) so its rank is not frozen by an old cut-off.
    if (next[i].evaluated && !next[i].score.cut_off) continue;
    if (!known.empty()) {
      const auto hit = known.find(phenotype_key(expand(next[i].genome)));
      if (hit != known.end() && rescore(*hit->second, trial, &next[i].score)) {
        next[i].evaluated = true;
        ++reused;
        continue;
      }
    }
    pending.push_back(i);
    genomes.push_back(&next[i].genome);
  }
  const auto te = std::chrono::steady_clock::now();
  std::function<void(size_t)> progress;
  if (on_progress) progress = [&](size_t done) { on_progress(done, genomes.size()); };
  const std::vector<SwimScore> scores = evaluator.evaluate(genomes, trial, progress);
  const double eval_seconds = seconds_since(te);
  for (size_t k = 0; k < pending.size(); ++k) {
    next[pending[k]].score = scores[k];
    next[pending[k]].evaluated = true;
  }

  GenerationStats g = population_stats(next, gen);
  g.evaluations = int(pending.size());
  g.reused = reused;
  g.evals_per_s = eval_seconds > 0.0 ? double(pending.size()) / eval_seconds : 0.0;
  // A best that was the best last generation (an elite keeps its id; offspring get new ones)
  // swims as it did: its speed is carried, not measured again.
  const std::vector<int> ranked = rank_population(next), was = rank_population(state.population);
  if (!state.history.empty() && !ranked.empty() && !was.empty() &&
      next[size_t(ranked[0])].id == state.population[size_t(was[0])].id)
    g.best_bl_per_s = state.history.back().best_bl_per_s;
  else g.best_bl_per_s = best_speed_bl_per_s(next, s.trial.sim);
  g.seconds = seconds_since(t0);
  state.population = std::move(next);
  state.generation = gen;
  state.history.push_back(g);
  return g;
}

}  // namespace evo
