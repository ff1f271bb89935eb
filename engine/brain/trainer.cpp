#include "brain/trainer.h"

#include <algorithm>
#include <cmath>

#include "brain/brain_evaluator.h"
#include "brain/network.h"
#include "core/thread_pool.h"
#include "evolve/selection.h"

namespace evo {

std::string validate_train_settings(const TrainSettings& s) {
  auto bad = [](const std::string& field, const std::string& what) { return field + ": " + what; };
  if (s.population < 2) return bad("population", std::to_string(s.population) + " is below 2");
  if (s.population > 100000) return bad("population", std::to_string(s.population) + " is above 100000");
  if (s.generations < 1) return bad("generations", std::to_string(s.generations) + " is below 1");
  if (s.steps < 1) return bad("steps", std::to_string(s.steps) + " is below 1");
  if (s.hidden < 0 || s.hidden > kMaxHiddenUnits)
    return bad("hidden", std::to_string(s.hidden) + " is outside [0, " + std::to_string(kMaxHiddenUnits) + "]");
  if (!(s.alpha >= 0.0 && s.alpha <= 1.0)) return bad("alpha", "must be in [0, 1]");
  if (!(s.elite_fraction >= 0.0 && s.elite_fraction < 1.0)) return bad("elite_fraction", "must be in [0, 1)");
  if (!(s.tournament_win >= 0.0 && s.tournament_win <= 1.0)) return bad("tournament_win", "must be in [0, 1]");
  if (!(s.reproduction >= 0.0 && s.reproduction <= 1.0)) return bad("reproduction", "must be in [0, 1]");
  if (s.max_crossover_points < 1) return bad("max_crossover_points", "must be at least 1");
  if (!(s.mutation_rate >= 0.0 && s.mutation_rate <= 1.0)) return bad("mutation_rate", "must be in [0, 1]");
  if (!(s.mutation_sigma >= 0.0 && s.mutation_sigma < 100.0)) return bad("mutation_sigma", "must be in [0, 100)");
  if (!(s.init_sigma >= 0.0 && s.init_sigma < 100.0)) return bad("init_sigma", "must be in [0, 100)");
  return "";
}

const BrainIndividual& TrainState::best() const { return population[size_t(rank_brains(population).front())]; }

double grown_check_time(double current, double run_time, double alpha, int normal_count, int population) {
  const double formula = next_check_time(run_time, alpha, normal_count, population);
  const double step = kMaxCheckTimeGrowth * run_time;
  return std::clamp(formula, current - step, current + step);
}

TrainState start_training(const TrainSettings& s, int dof) {
  TrainState st;
  st.settings = s;
  st.dof = dof;
  st.hidden = s.hidden > 0 ? s.hidden : dof;
  st.check_time = s.alpha * s.run_seconds();
  return st;
}

std::vector<double> crossover_weights(const std::vector<double>& a, const std::vector<double>& b, Rng& rng,
                                      int max_points) {
  const int n = int(a.size());
  std::vector<double> child = a;
  if (n < 2) return child;
  const int points = std::min(rng.integer(1, std::max(1, max_points)), n - 1);
  // Distinct cut positions in [1, n-1], drawn by a partial shuffle of the candidates.
  std::vector<int> cuts(size_t(n - 1));
  for (int i = 0; i < n - 1; ++i) cuts[size_t(i)] = i + 1;
  for (int i = 0; i < points; ++i) std::swap(cuts[size_t(i)], cuts[size_t(rng.integer(i, n - 2))]);
  cuts.resize(size_t(points));
  std::sort(cuts.begin(), cuts.end());
  bool from_b = false;
  size_t next = 0;
  for (int i = 0; i < n; ++i) {
    while (next < cuts.size() && cuts[next] == i) {
      from_b = !from_b;
      ++next;
    }
    if (from_b) child[size_t(i)] = b[size_t(i)];
  }
  return child;
}

void mutate_weights(std::vector<double>& w, Rng& rng, double rate, double sigma) {
  for (double& x : w)
    if (rng.chance(rate)) x = std::clamp(x + sigma * rng.normal(), -kMaxBrainWeight, kMaxBrainWeight);
}

std::vector<int> rank_brains(const std::vector<BrainIndividual>& pop) {
  std::vector<int> ranked(pop.size());
  for (size_t i = 0; i < pop.size(); ++i) ranked[i] = int(i);
  std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) {
    return pop[size_t(a)].result.fitness < pop[size_t(b)].result.fitness;
  });
  return ranked;
}

std::vector<BrainIndividual> initial_brains(const TrainSettings& s, size_t weight_count) {
  std::vector<BrainIndividual> pop(static_cast<size_t>(s.population));
  for (int i = 0; i < s.population; ++i) {
    std::vector<double>& w = pop[size_t(i)].weights;
    w.assign(weight_count, 0.0);
    if (i == 0) continue;  // the stage-1 gait
    Rng rng(stream_seed(s.seed, 0, uint64_t(i)));
    for (double& x : w) x = s.init_sigma * rng.normal();
  }
  return pop;
}

std::vector<BrainIndividual> next_brain_generation(const std::vector<BrainIndividual>& pop, const TrainSettings& s,
                                                   int generation) {
  const int n = int(pop.size());
  const std::vector<int> ranked = rank_brains(pop);
  const int elites = elite_count(n, s.elite_fraction);
  std::vector<BrainIndividual> next(static_cast<size_t>(n));
  for (int i = 0; i < elites; ++i) next[size_t(i)] = pop[size_t(ranked[size_t(i)])];
  // Exact operator counts (as stage 1): the proportions hold in every generation.
  const int offspring = n - elites;
  const int copies = std::clamp(int(std::lround(offspring * s.reproduction)), 0, offspring);
  for (int slot = elites; slot < n; ++slot) {
    Rng rng(stream_seed(s.seed, uint64_t(generation), uint64_t(slot)));
    const BrainIndividual& a = pop[size_t(tournament(ranked, rng, s.tournament_win))];
    BrainIndividual child;
    if (slot - elites < copies) {
      child.weights = a.weights;
    } else {
      const BrainIndividual& b = pop[size_t(ranked[size_t(rng.integer(0, elites - 1))])];
      child.weights = crossover_weights(a.weights, b.weights, rng, s.max_crossover_points);
    }
    mutate_weights(child.weights, rng, s.mutation_rate, s.mutation_sigma);
    next[size_t(slot)] = std::move(child);
  }
  return next;
}

FollowResult evaluate_brain(const std::vector<double>& weights, int hidden, const FollowCourse& course,
                            const TrainSettings& s, double check_time) {
  const Network net({course.dof, hidden}, weights);
  FollowRunOptions options;
  options.seconds = s.run_seconds();
  options.check_time = check_time;
  return run_follow(course, &net, s.follow, options);
}

TrainGenerationStats run_training_generation(TrainState& st, const FollowCourse& course, ThreadPool& pool,
                                             const std::function<void(size_t, size_t)>& on_progress) {
  ThreadBrainEvaluator evaluator(pool);
  return run_training_generation(st, course, evaluator, on_progress);
}

TrainGenerationStats run_training_generation(TrainState& st, const FollowCourse& course, BrainEvaluator& evaluator,
                                             const std::function<void(size_t, size_t)>& on_progress) {
  const TrainSettings& s = st.settings;
  const int generation = st.generation + 1;
  const size_t weight_count = NetworkShape{st.dof, st.hidden}.weight_count();
  std::vector<BrainIndividual> pop =
      generation == 0 ? initial_brains(s, weight_count) : next_brain_generation(st.population, s, generation);

  // Unchanged elites keep their result while t_c holds: the run is deterministic.
  std::vector<size_t> pending;
  std::vector<const std::vector<double>*> weights;
  for (size_t i = 0; i < pop.size(); ++i)
    if (!pop[i].evaluated || pop[i].evaluated_check_time != st.check_time) {
      pending.push_back(i);
      weights.push_back(&pop[i].weights);
    }
  std::function<void(size_t)> progress;
  if (on_progress) progress = [&](size_t done) { on_progress(done, pending.size()); };
  const std::vector<FollowResult> results =
      evaluator.evaluate(weights, course, BrainTrial{st.hidden, s, st.check_time}, progress);
  for (size_t k = 0; k < pending.size(); ++k) {
    BrainIndividual& ind = pop[pending[k]];
    ind.result = results[k];
    ind.evaluated = true;
    ind.evaluated_check_time = st.check_time;
  }

  TrainGenerationStats g;
  g.generation = generation;
  g.check_time = st.check_time;
  g.evaluations = int(pending.size());
  std::vector<double> f;
  for (const BrainIndividual& ind : pop) {
    f.push_back(ind.result.fitness);
    g.mean += ind.result.fitness;
    switch (ind.result.group) {
      case FollowGroup::Normal:
        ++g.normal;
        if (!ind.result.strayed) ++g.stayed;
        break;
      case FollowGroup::HeadingFailure: ++g.heading_failures; break;
      case FollowGroup::BlowUp: ++g.blowups; break;
    }
  }
  g.mean /= double(pop.size());
  std::sort(f.begin(), f.end());
  g.median = f.size() % 2 ? f[f.size() / 2] : 0.5 * (f[f.size() / 2 - 1] + f[f.size() / 2]);
  const BrainIndividual& best = pop[size_t(rank_brains(pop).front())];
  g.best = best.result.fitness;
  g.best_mean_distance_bl = best.result.mean_distance / course.body_length;
  g.best_progress = best.result.progress;

  st.population = std::move(pop);
  st.generation = generation;
  st.check_time = grown_check_time(st.check_time, s.run_seconds(), s.alpha, g.normal, s.population);
  st.history.push_back(g);
  return g;
}

}  // namespace evo
