#include "evolve/swim_fitness.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/number_text.h"
#include "evolve/torso_swing.h"

namespace evo {

SwimFitnessMeter::SwimFitnessMeter(const glm::dvec3& start, SwimFitnessParams params)
    : params_(params), start_(start), last_(start) {}

void SwimFitnessMeter::add(const glm::dvec3& p) {
  path_ += glm::length(p - last_);
  last_ = p;
}

double SwimFitnessMeter::value() const { return params_.k_a * path_ + params_.k_b * glm::length(last_ - start_); }

double swim_fitness(const std::vector<glm::dvec3>& trajectory, SwimFitnessParams params) {
  if (trajectory.size() < 2) return 0.0;
  SwimFitnessMeter m(trajectory.front(), params);
  for (size_t i = 1; i < trajectory.size(); ++i) m.add(trajectory[i]);
  return m.value();
}

double cost_budget_factor(double max_cot, double positive_work_j, double mass_kg, double distance_m) {
  if (max_cot <= 0.0 || positive_work_j <= 0.0) return 1.0;
  // C m g d / W⁺ rather than C / CoT: no division by a distance of 0.
  return std::min(1.0, max_cot * mass_kg * kGravity * distance_m / positive_work_j);
}

int cutoff_step(const SwimTrial& trial) { return std::max(1, int(std::ceil(trial.steps * trial.cutoff_fraction))); }

SwimScore swim_trial(const BodyPlan& plan, const SwimTrial& trial) {
  Swimmer swimmer(plan, trial.sim);
  SwimFitnessMeter meter(swimmer.centre_of_mass(), trial.params);
  const double unit = trial.params.in_body_lengths ? body_length(plan) : 1.0;
  SwimScore score;
  const int check_at = cutoff_step(trial);
  const bool cutting = trial.cutoff_threshold > 0.0;
  // f so far, in the trial's unit and under its cost budget: what the cut-off compares and
  // the score.
  auto fitness_so_far = [&] {
    const double f = meter.value() / unit;
    if (trial.params.max_cost_of_transport <= 0.0) return f;
    return f * cost_budget_factor(trial.params.max_cost_of_transport, swimmer.positive_work(), swimmer.total_mass(),
                                  glm::length(meter.last() - meter.start()));
  };
  for (int i = 0; i < trial.steps; ++i) {
    swimmer.drive_controllers();
    if (!swimmer.step()) {
      // A blown-up simulation says nothing about swimming: it scores 0 and stops now.
      score.blew_up = true;
      score.fitness = 0.0;
      score.steps = i + 1;
      return score;
    }
    meter.add(swimmer.centre_of_mass());
    if (i + 1 != check_at) continue;
    score.check_fitness = fitness_so_far();
    if (cutting && score.check_fitness < trial.cutoff_threshold) {
      score.cut_off = true;
      score.fitness = score.check_fitness;
      score.steps = i + 1;
      return score;
    }
  }
  score.fitness = fitness_so_far();
  if (trial.steer.radius_bl > 0.0) {
    const SteerScore steer = steer_probe(plan, trial.sim, meter.last() - meter.start(), trial.steer);
    score.fitness *= steer_factor(steer, trial.steer);
  }
  score.steps = trial.steps;
  return score;
}

SwimReport measure_swim(const BodyPlan& plan, double seconds, const SimConfig& sim, SwimFitnessParams params) {
  Swimmer swimmer(plan, sim);
  SwimFitnessMeter meter(swimmer.centre_of_mass(), params);
  SwimReport r;
  r.body_length_m = body_length(plan);
  r.mass_kg = swimmer.total_mass();
  const glm::dmat3 root_start = swimmer.part(0).rotation;
  const int steps = std::max(1, int(std::lround(seconds / sim.dt)));
  // Every part's orientation, and its distance to the centre of mass summed, to find the
  // torso afterwards (a few hundred kilobytes for the longest swims).
  std::vector<std::vector<glm::dmat3>> rotations(plan.parts.size());
  std::vector<double> distance(plan.parts.size(), 0.0);
  for (int i = 0; i < steps; ++i) {
    swimmer.drive_controllers();
    if (!swimmer.step()) {
      r.blew_up = true;
      break;
    }
    const glm::dvec3 com = swimmer.centre_of_mass();
    meter.add(com);
    for (size_t p = 0; p < plan.parts.size(); ++p) {
      const PartState s = swimmer.part(int(p));
      rotations[p].push_back(s.rotation);
      distance[p] += glm::length(s.position - com);
    }
  }
  r.seconds = swimmer.time();
  r.distance_m = glm::length(meter.last() - meter.start());
  r.path_m = meter.path_length();
  r.speed_m_per_s = r.seconds > 0.0 ? r.distance_m / r.seconds : 0.0;
  r.speed_bl_per_s = r.body_length_m > 0.0 ? r.speed_m_per_s / r.body_length_m : 0.0;
  r.displacement_m = glm::transpose(root_start) * (meter.last() - meter.start());
  r.has_work = sim.physics == Physics::Muscle;
  if (r.has_work) {
    r.positive_work_j = swimmer.positive_work();
    r.cost_of_transport = r.distance_m > 0.0 ? r.positive_work_j / (r.mass_kg * kGravity * r.distance_m) : 0.0;
    r.power_w_per_kg = r.seconds > 0.0 ? r.positive_work_j / r.seconds / r.mass_kg : 0.0;
  }
  r.fitness = r.blew_up ? 0.0
                        : meter.value() / (params.in_body_lengths ? r.body_length_m : 1.0) *
                              cost_budget_factor(params.max_cost_of_transport, swimmer.positive_work(), r.mass_kg,
                                                 r.distance_m);
  const int torso = torso_from_distances(distance);
  const size_t first_period = size_t(std::lround(plan.period / sim.dt));
  const TorsoSwing swing = torso_swing(rotations[size_t(torso)], first_period);
  r.torso_roll_deg = swing.roll_deg;
  r.torso_yaw_deg = swing.yaw_deg;
  return r;
}

std::string fitness_terms_text(const SwimTrial& t) {
  std::string text;
  if (t.params.max_cost_of_transport > 0.0)
    text += ", cost of transport budget " + shortest_decimal(t.params.max_cost_of_transport);
  if (t.steer.radius_bl > 0.0)
    text += ", steering aim " + shortest_decimal(t.steer.radius_bl) + " BL at " + shortest_decimal(t.steer.speed_bl) +
            " BL/s over " + std::to_string(t.steer.samples) + " commands" +
            (t.steer.power != SteerTrial{}.power ? ", power " + shortest_decimal(t.steer.power) : "");
  return text;
}

}  // namespace evo
