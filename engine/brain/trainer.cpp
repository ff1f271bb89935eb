#include "brain/trainer.h"

#include <algorithm>
#include <cmath>

#include "brain/brain_evaluator.h"
#include "brain/network.h"
#include "brain/train_settings_fields.h"
#include "core/thread_pool.h"
#include "evolve/selection.h"

namespace evo {

std::string validate_train_settings(const TrainSettings& s) {
  // Each field against its bounds (brain/train_settings_fields.h), then the rules that join
  // fields: the curriculum's.
  if (std::string problem = check_setting_fields(train_fields(), s); !problem.empty()) return problem;
  return validate_curriculum(s.curriculum);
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
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](int a, int b) { return pop[size_t(a)].result.fitness < pop[size_t(b)].result.fitness; });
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
  const Network net({course.dof, hidden, s.layout}, weights);
  FollowRunOptions options;
  options.seconds = s.run_seconds();
  options.check_time = check_time;
  return run_follow(course, &net, s.follow, options);
}

FollowResult combine_results(const std::vector<FollowResult>& runs) {
  FollowResult r;
  if (runs.empty()) return r;
  r.reached_end = true;
  for (const FollowResult& x : runs) {
    r.fitness += x.fitness;
    r.group = std::max(r.group, x.group);
    r.seconds += x.seconds;
    r.steps += x.steps;
    r.mean_distance += x.mean_distance;
    r.max_distance = std::max(r.max_distance, x.max_distance);
    r.progress += x.progress;
    r.reached_end = r.reached_end && x.reached_end;
    r.strayed = r.strayed || x.strayed;
  }
  const double n = double(runs.size());
  r.fitness /= n;
  r.mean_distance /= n;
  r.progress /= n;
  return r;
}

std::vector<FollowCourse> generation_courses(const TrainSettings& s, const FollowCourse& course, int generation) {
  if (!s.curriculum.active()) return {course};
  std::vector<FollowCourse> out;
  for (const Path& p : curriculum_paths(s.curriculum, s.seed, generation, course.body_length))
    out.push_back(course_on_path(course, p));
  return out;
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
  const size_t weight_count = NetworkShape{st.dof, st.hidden, s.layout}.weight_count();
  std::vector<BrainIndividual> pop =
      generation == 0 ? initial_brains(s, weight_count) : next_brain_generation(st.population, s, generation);
  const std::vector<FollowCourse> courses = generation_courses(s, course, generation);

  // Unchanged elites keep their result while t_c holds and the path stays: the run is
  // deterministic. With a curriculum the paths change every generation, so all run again.
  std::vector<size_t> pending;
  std::vector<const std::vector<double>*> weights;
  for (size_t i = 0; i < pop.size(); ++i)
    if (s.curriculum.active() || !pop[i].evaluated || pop[i].evaluated_check_time != st.check_time) {
      pending.push_back(i);
      weights.push_back(&pop[i].weights);
    }
  // Every pending individual on each of the generation's paths (one with the paper's form).
  const size_t per = courses.size();
  const size_t total = pending.size() * per;
  std::vector<std::vector<FollowResult>> runs;  // runs[path][individual]
  TrainSettings trial_settings = s;             // this generation's heading failure (curriculum.h)
  trial_settings.follow.heading_failure_bl =
      curriculum_heading_failure_bl(s.curriculum, generation, s.follow.heading_failure_bl);
  for (size_t c = 0; c < per; ++c) {
    std::function<void(size_t)> progress;
    if (on_progress) progress = [&, c](size_t done) { on_progress(c * pending.size() + done, total); };
    runs.push_back(
        evaluator.evaluate(weights, courses[c], BrainTrial{st.hidden, trial_settings, st.check_time}, progress));
  }
  int normal_runs = 0;
  for (const auto& path_runs : runs)
    for (const FollowResult& r : path_runs) normal_runs += r.group == FollowGroup::Normal;
  for (size_t k = 0; k < pending.size(); ++k) {
    BrainIndividual& ind = pop[pending[k]];
    if (per == 1) {
      ind.result = runs[0][k];
    } else {
      std::vector<FollowResult> mine;
      for (size_t c = 0; c < per; ++c) mine.push_back(runs[c][k]);
      ind.result = combine_results(mine);
    }
    ind.evaluated = true;
    ind.evaluated_check_time = st.check_time;
  }

  TrainGenerationStats g;
  g.generation = generation;
  g.check_time = st.check_time;
  g.evaluations = int(total);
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
  st.champion = -1;
  // N_g: normal individuals on one path; on several, normal runs per path (an individual
  // normal on every path is rarer, and t_c is about how long the runs can be checked).
  const int normal_share = per == 1 ? g.normal : int(std::lround(double(normal_runs) / double(per)));
  st.check_time = grown_check_time(st.check_time, s.run_seconds(), s.alpha, normal_share, s.population);
  st.history.push_back(g);
  return g;
}

}  // namespace evo

namespace evo {

std::vector<Path> validation_paths(const TrainSettings& s, double body_length) {
  std::vector<Path> out;
  for (const CoursePath& p : generated_course(s.validation_paths, kValidationSet))
    out.push_back(scale_to_body(p.path, body_length, p.name));
  return out;
}

bool validates_better(const ValidationSummary& a, const ValidationSummary& b) {
  if (a.strays != b.strays) return a.strays < b.strays;
  return follows_better(a.course, b.course);
}

void choose_champion(TrainState& st, const FollowCourse& course, ThreadPool& pool) {
  ThreadBrainEvaluator evaluator(pool);
  choose_champion(st, course, evaluator);
}

void choose_champion(TrainState& st, const FollowCourse& course, BrainEvaluator& evaluator,
                     const std::function<void(size_t, size_t)>& on_progress) {
  st.champion = -1;
  const TrainSettings& s = st.settings;
  if (!s.curriculum.active() || s.validation_paths < 1 || st.population.empty()) return;
  const std::vector<int> ranked = rank_brains(st.population);
  const int elites = std::max(1, elite_count(int(ranked.size()), s.elite_fraction));
  std::vector<const std::vector<double>*> weights;
  for (int e = 0; e < elites; ++e) weights.push_back(&st.population[size_t(ranked[size_t(e)])].weights);
  // The course's rules (sandbox/cmd_course.cpp): its heading-failure distance, no pace line,
  // its time limit, checked all along.
  TrainSettings rules = s;
  rules.follow.heading_failure_bl = FollowParams{}.heading_failure_bl;
  rules.follow.min_pace = 0.0;
  const double bl = course.body_length;
  std::vector<std::vector<FollowResult>> runs;  // runs[path][elite]
  const std::vector<Path> paths = validation_paths(s, bl);
  std::vector<double> limits;  // s, per path
  const size_t total = paths.size() * weights.size();
  for (const Path& p : paths) {
    limits.push_back(follow_seconds_limit(p.length(), course.straight_speed));
    rules.steps = std::max(1, int(std::lround(limits.back() / rules.follow.sim.dt)));
    const size_t before = runs.size() * weights.size();
    runs.push_back(evaluator.evaluate(weights, course_on_path(course, p), BrainTrial{st.hidden, rules, limits.back()},
                                      [&](size_t done) {
                                        if (on_progress) on_progress(before + done, total);
                                      }));
  }
  for (int e = 0; e < elites; ++e) {
    std::vector<FollowResult> mine;
    std::vector<CourseRun> course_runs;  // as run_course reports them
    ValidationSummary v;
    for (size_t i = 0; i < runs.size(); ++i) {
      const FollowResult& r = runs[i][size_t(e)];
      mine.push_back(r);
      CourseRun c;
      c.run.result = r;
      c.run.path_length = paths[i].length();
      c.run.body_length = bl;
      c.run.seconds_limit = limits[i];
      c.run.speed_bl_per_s = speed_along_path_bl(r, c.run.path_length, bl);
      course_runs.push_back(c);
      v.strays += r.max_distance > kValidationStrayBl * bl || r.heading_failure() || r.blew_up();
    }
    v.course = summarise_course(course_runs);
    if (st.champion < 0 || validates_better(v, st.champion_summary)) {  // ties: the better ranked
      st.champion = ranked[size_t(e)];
      st.champion_summary = v;
      st.champion_validation = combine_results(mine);
    }
  }
}

}  // namespace evo
