#pragma once
// The stage-2 genetic algorithm (Shim & Kim 2005, §7.2 and §8; docs/stage2.md): a population
// of network chromosomes (brain/network.h) evaluated on one course (creature + path,
// brain/follow.h).
//
// As the paper's stage 1, adapted to weight vectors:
// - the best 20% are copied unchanged (elites);
// - the other 80%: the first parent wins a size-2 tournament (the better wins with
//   probability 0.9), 40% are its mutated copies, 60% a crossover with an elite at 1-4 cut
//   points (the paper's 30% grafting joins graphs and means nothing for a fixed-length
//   vector, so it goes to crossover);
// - every offspring is mutated: each weight with probability `mutation_rate` gets Gaussian
//   noise of deviation `mutation_sigma`;
// - generation 0: slot 0 is the all-zero chromosome, the unmodulated stage-1 gait (the search
//   starts from "swim straight" and never ranks below it), the rest N(0, init_sigma).
// - Failures are checked while t <= t_c, t_c(0) = α T. t_c follows the paper's formula of the
//   normal survivors N_g (brain/follow_fitness.h), but moves at most kMaxCheckTimeGrowth T
//   per generation, up or down: the bare formula oscillates, and a t_c that may only grow
//   traps a run past a turn it cannot take yet (measured: docs/stage2.md, Check time).
// - Heading failure in training at kTrainHeadingFailureBl body lengths, tighter than the 2 BL
//   at which `follow` reports one: the fitness weighs distance lightly (k1 = 0.1 against
//   k2 = 2.0), so the threshold is what keeps the brain close to the path, and a margin is
//   left for paths it never saw.
// Deterministic: slot i of generation g draws only from stream_seed(seed, g, i), and every
// evaluation is a pure function of (chromosome, course, t_c), so the thread count and the
// order of evaluation change nothing.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "brain/course.h"
#include "brain/curriculum.h"
#include "brain/follow.h"
#include "core/rng.h"

namespace evo {

class ThreadPool;
class BrainEvaluator;  // brain/brain_evaluator.h

inline constexpr double kTrainHeadingFailureBl = 1.5;
inline constexpr double kMaxCheckTimeGrowth = 0.05;  // of T per generation: αT to T in 15 generations at best

// The t_c rule above:
//   t_c(g+1) = clamp(next_check_time(T, α, N_g, P_size),
//                    t_c(g) - kMaxCheckTimeGrowth T, t_c(g) + kMaxCheckTimeGrowth T)
double grown_check_time(double current, double run_time, double alpha, int normal_count, int population);

inline FollowParams training_follow_params() {
  FollowParams f;
  f.heading_failure_bl = kTrainHeadingFailureBl;
  return f;
}

struct TrainSettings {
  // Defaults: fewer networks and generations than the paper's 200-300 x 100-200, but longer
  // runs than its 1000-2000 steps: a 15 s run ends before the training path's second turn,
  // so it has few turns to learn from (measured: docs/stage2.md, Defaults).
  int population = 120;
  int generations = 40;
  int steps = 4000;  // 40 s at dt = 0.01 s
  uint64_t seed = 1;
  int hidden = 0;       // H; 0 means N (the body's degrees of freedom)
  double alpha = 0.25;  // t_c(0) = α T
  double elite_fraction = 0.2;
  double tournament_win = 0.9;
  double reproduction = 0.4;  // share of the offspring; the rest is crossover
  int max_crossover_points = 4;
  double mutation_rate = 0.1;  // per weight
  double mutation_sigma = 0.2;
  double init_sigma = 0.1;  // small: generation 0 stays near the stage-1 gait (fewer instant heading failures)
  FollowParams follow = training_follow_params();
  // Beyond the paper (brain/curriculum.h, brain/network.h): generated paths instead of the
  // one given, and the bend outputs. Off here (the paper's form); `train` turns them on.
  CurriculumSettings curriculum;
  BrainLayout layout = BrainLayout::Paper;
  // With a curriculum: the paths the saved brain is chosen on (choose_champion); 0: the last
  // generation's best is saved.
  int validation_paths = 50;

  double run_seconds() const { return steps * follow.sim.dt; }
};

// "" or the first problem, naming the setting, e.g. "population: 1 is outside [2, 100000]": every
// field against its bounds (brain/train_settings_fields.h), then the curriculum's rules.
std::string validate_train_settings(const TrainSettings& s);

struct BrainIndividual {
  std::vector<double> weights;
  FollowResult result;
  bool evaluated = false;
  double evaluated_check_time = -1.0;  // t_c of `result`; elites keep it while t_c holds
};

struct TrainGenerationStats {
  int generation = 0;
  double best = 0.0, mean = 0.0, median = 0.0;  // fitness (lower is better)
  int normal = 0, heading_failures = 0, blowups = 0;
  int stayed = 0;                      // normal and never farther than the threshold: N_g
  double check_time = 0.0;             // t_c this generation ran with, s
  double best_mean_distance_bl = 0.0;  // the best individual's, in body lengths
  double best_progress = 0.0;
  int evaluations = 0;  // simulations actually run
};

// An elite's runs on the validation paths (choose_champion): as `course` summarises them,
// and how many strayed.
struct ValidationSummary {
  CourseSummary course;
  int strays = 0;  // runs farther than kValidationStrayBl from the path at some time
};
// Whether a validates better than b: fewer strays, then follows_better (choose_champion's
// order, ties excluded).
bool validates_better(const ValidationSummary& a, const ValidationSummary& b);

struct TrainState {
  TrainSettings settings;
  int dof = 0, hidden = 0;
  int generation = -1;                      // last completed generation; -1 before the first
  double check_time = 0.0;                  // t_c for the next generation
  std::vector<BrainIndividual> population;  // the last completed generation, evaluated
  std::vector<TrainGenerationStats> history;
  // The brain to save: set by choose_champion (not stored: recomputed), -1 means best().
  int champion = -1;
  FollowResult champion_validation;    // its runs on the validation paths, combined
  ValidationSummary champion_summary;  // and as `course` summarises them
  bool finished() const { return generation + 1 >= settings.generations; }
  const BrainIndividual& best() const;  // of the last completed generation
  const BrainIndividual& saved() const { return champion >= 0 ? population[size_t(champion)] : best(); }
};

TrainState start_training(const TrainSettings& s, int dof);

// Operators (pure functions of their inputs and rng).
std::vector<double> crossover_weights(const std::vector<double>& a, const std::vector<double>& b, Rng& rng,
                                      int max_points);
void mutate_weights(std::vector<double>& w, Rng& rng, double rate, double sigma);
// Indices sorted best first: lower fitness first, ties by index.
std::vector<int> rank_brains(const std::vector<BrainIndividual>& pop);
std::vector<BrainIndividual> initial_brains(const TrainSettings& s, size_t weight_count);
std::vector<BrainIndividual> next_brain_generation(const std::vector<BrainIndividual>& pop, const TrainSettings& s,
                                                   int generation);

// One chromosome on the course with check time t_c.
FollowResult evaluate_brain(const std::vector<double>& weights, int hidden, const FollowCourse& course,
                            const TrainSettings& s, double check_time);

// One result for runs on several paths: fitness, mean distance and progress averaged (the
// mean fitness ranks a brain failing one path of three between one failing none and one
// failing two), the worst group, max distance the largest, reached_end and strayed over all.
FollowResult combine_results(const std::vector<FollowResult>& runs);

// The courses generation g trains on: `course` itself (the paper), or the creature of
// `course` placed on each of the generation's curriculum paths.
std::vector<FollowCourse> generation_courses(const TrainSettings& s, const FollowCourse& course, int generation);

// Makes (generation 0: initial_brains; later: next_brain_generation) and evaluates the next
// generation with `evaluator`, updates t_c, appends and returns its statistics. `on_progress(done,
// total)` after each evaluation, never concurrently with itself. If evaluation throws, the
// state is unchanged.
TrainGenerationStats run_training_generation(TrainState& st, const FollowCourse& course, BrainEvaluator& evaluator,
                                             const std::function<void(size_t, size_t)>& on_progress = {});
// The same on this machine's `pool` (ThreadBrainEvaluator).
TrainGenerationStats run_training_generation(TrainState& st, const FollowCourse& course, ThreadPool& pool,
                                             const std::function<void(size_t, size_t)>& on_progress = {});

// Beyond the paper, with a curriculum: the last generation's best is best on that
// generation's few short paths, partly by luck. The brain saved is the elite (best 20 %) that
// follows best the `validation_paths` paths of the course generator's set kValidationSet
// (brain/course.h: 40-60 BL, every piece the benchmark has; set 0 is the benchmark's, set 1
// the one `--restarts` ranks seeds by), each run as `course` runs it: for the path's time
// limit, heading failures at 2 BL checked all along, no pace line. Better is: fewer runs that
// stray beyond kValidationStrayBl (failures included), then fewer heading failures, then fewer
// blow-ups, then the smaller median mean distance, then the better ranked. Strays come before
// failures because they are the commoner event of the same kind: on one skipper run's elites
// the stray count predicted the benchmark's failures where the failure count could not tell
// the elites apart (on 50 paths, 0 for nine elites, four of which failed the benchmark;
// docs/training.md, Choosing the brain to save). Sets st.champion and the figures; a pure
// function of the state, so a resumed run chooses the same. Without a curriculum, or with
// no validation paths, it leaves best().
inline constexpr int kValidationSet = 2;
inline constexpr double kValidationStrayBl = 1.5;
std::vector<Path> validation_paths(const TrainSettings& s, double body_length);
// `on_progress(done, total)` (optional) after each validation run, never concurrently with
// itself: the choice runs every elite on every path, a minute or more on a slow body.
void choose_champion(TrainState& st, const FollowCourse& course, BrainEvaluator& evaluator,
                     const std::function<void(size_t, size_t)>& on_progress = {});
void choose_champion(TrainState& st, const FollowCourse& course, ThreadPool& pool);

}  // namespace evo
