#pragma once
// Stage-1 fitness (Shim & Kim 2005, §6; docs/stage1.md): how far and how straight a creature
// swims.
//   f = k_a Σ_i |p_i - p_{i-1}| + k_b |p_end - p_start|,  p_i the centre of mass after step i
// The first term rewards any motion, the second moving away from the start (straightness).
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "evolve/steer_probe.h"
#include "sim/body_plan.h"
#include "sim/swimmer.h"

namespace evo {

struct SwimFitnessParams {
  double k_a = 0.5;  // weight of the path length (paper)
  double k_b = 1.0;  // weight of the net displacement (paper)
  // Distances in body lengths instead of metres (f divided by the body length). Not the
  // paper's: in metres a big body outswims a small one that is faster for its size, and what
  // a viewer sees and the aims ask for is body lengths a second (docs/stage1.md, Fitness).
  bool in_body_lengths = false;
  // Cost-of-transport budget C (not the paper's; docs/stage1.md, Cost budget): f multiplied by
  // min(1, C / CoT), CoT = W⁺ / (m g d) of the swim so far (d the net displacement), as
  // `evoquarium swim` reports it. With distance rewarded and CoT growing about as v² for a
  // body, the best gait of a body sits at CoT = C. Muscle physics only (servo motors report no
  // work). <= 0: off, the paper's fitness.
  double max_cost_of_transport = 0.0;
};

// The budget's factor min(1, C / CoT) = min(1, C m g d / W⁺): 1 with the budget off, under it,
// or with no work done; 0 for work done without moving away.
double cost_budget_factor(double max_cost_of_transport, double positive_work_j, double mass_kg, double distance_m);

// Standard gravity, m/s²: the cost of transport's weight (W⁺ / (m g d)) is the creature's
// weight on land, the usual yardstick across animals.
inline constexpr double kGravity = 9.81;

// Accumulates f along a trajectory, one centre-of-mass sample at a time (without the cost
// budget, which needs the work: swim_trial applies it).
class SwimFitnessMeter {
 public:
  explicit SwimFitnessMeter(const glm::dvec3& start, SwimFitnessParams params = {});
  void add(const glm::dvec3& p);
  double value() const;  // f for the samples so far
  double path_length() const { return path_; }
  const glm::dvec3& start() const { return start_; }
  const glm::dvec3& last() const { return last_; }

 private:
  SwimFitnessParams params_;
  glm::dvec3 start_, last_;
  double path_ = 0.0;
};

// f of a whole trajectory p_0..p_n (p_0 the start); 0 for fewer than two points.
double swim_fitness(const std::vector<glm::dvec3>& trajectory, SwimFitnessParams params = {});

struct SwimTrial {
  int steps = 600;  // simulation steps (paper: 1000-2000)
  SimConfig sim;    // time step, stepper, blow-up limits
  SwimFitnessParams params;
  // Quarter-time cut-off (paper §6, docs/stage1.md): once cutoff_fraction of the steps are
  // done, a creature whose fitness so far is below `cutoff_threshold` stops there. <= 0
  // disables it.
  double cutoff_threshold = 0.0;
  double cutoff_fraction = 0.25;
  // Steering term (not the paper's; evolve/steer_probe.h, docs/stage1.md Steering): a swim
  // that ran to the end has its fitness multiplied by steer_factor of its probe (how tight and
  // how fast it turns each way under held commands). Off (radius 0) by default.
  SteerTrial steer;
};

struct SwimScore {
  double fitness = 0.0;  // 0 after a blow-up; the fitness so far when cut off (cost budget included)
  bool blew_up = false;
  bool cut_off = false;
  int steps = 0;  // steps actually simulated
  // f after cutoff_step() steps, the value the cut-off compares (NaN if the run ended before);
  // recorded whatever the threshold, so a later generation can replay the cut-off (score_reuse.h).
  double check_fitness = std::numeric_limits<double>::quiet_NaN();
  // A "normal" result ran the whole trial; only those set the next generation's cut-off.
  bool completed() const { return !blew_up && !cut_off; }
};

// The step at which the cut-off is checked: after this many steps (at least 1).
int cutoff_step(const SwimTrial& trial);

// Swims `plan` straight from rest in still water, driven by its motor programs.
SwimScore swim_trial(const BodyPlan& plan, const SwimTrial& trial);

// How long a speed report swims a creature from rest: `evoquarium swim` by default, and each
// generation's best in the evolution's statistics, so the two give the same number.
inline constexpr double kSpeedReportSeconds = 10.0;

// How fast a creature swims (evoquarium swim): net displacement of the centre of mass over
// `seconds` from rest (start-up included, as a viewer sees it), and that in body lengths.

struct SwimReport {
  double seconds = 0.0;        // simulated (less than asked if it blew up)
  double distance_m = 0.0;     // |p_end - p_start|
  double path_m = 0.0;         // Σ |p_i - p_{i-1}|
  double speed_m_per_s = 0.0;  // distance_m / seconds
  double body_length_m = 0.0;  // body_length(plan)
  double speed_bl_per_s = 0.0;
  double fitness = 0.0;  // stage-1 f over the same run, cost budget included (0 after a blow-up)
  bool blew_up = false;
  glm::dvec3 displacement_m{0.0};  // p_end - p_start in the root part's starting frame
  double mass_kg = 0.0;
  // Muscle physics only (servo motors do not report their work): the muscles' positive work,
  // J; cost of transport W⁺ / (m g d); mean positive power per kilogram, W/kg.
  bool has_work = false;
  double positive_work_j = 0.0;
  double cost_of_transport = 0.0;
  double power_w_per_kg = 0.0;
  // The torso's largest roll and heading swing from their means after the first period.
  double torso_roll_deg = 0.0;
  double torso_yaw_deg = 0.0;
};
SwimReport measure_swim(const BodyPlan& plan, double seconds, const SimConfig& sim = {}, SwimFitnessParams params = {});

// The words for the fitness terms beyond the paper's (", cost of transport budget 0.26,
// steering aim 2 BL at 1 BL/s over 8 commands"; the power when not the default), empty for
// the paper's fitness: the command line's start line and the sandbox's say the same.
std::string fitness_terms_text(const SwimTrial& t);

}  // namespace evo
