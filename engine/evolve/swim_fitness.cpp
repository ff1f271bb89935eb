#include "evolve/swim_fitness.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace evo {

SwimFitnessMeter::SwimFitnessMeter(const glm::dvec3& start, SwimFitnessParams params)
    : params_(params), start_(start), last_(start) {}

void SwimFitnessMeter::add(const glm::dvec3& p) {
  path_ += glm::length(p - last_);
  last_ = p;
}

double SwimFitnessMeter::value() const {
  return params_.k_a * path_ + params_.k_b * glm::length(last_ - start_);
}

double swim_fitness(const std::vector<glm::dvec3>& trajectory, SwimFitnessParams params) {
  if (trajectory.size() < 2) return 0.0;
  SwimFitnessMeter m(trajectory.front(), params);
  for (size_t i = 1; i < trajectory.size(); ++i) m.add(trajectory[i]);
  return m.value();
}

int cutoff_step(const SwimTrial& trial) {
  return std::max(1, int(std::ceil(trial.steps * trial.cutoff_fraction)));
}

SwimScore swim_trial(const BodyPlan& plan, const SwimTrial& trial) {
  Swimmer swimmer(plan, trial.sim);
  SwimFitnessMeter meter(swimmer.centre_of_mass(), trial.params);
  SwimScore score;
  const int check_at = cutoff_step(trial);
  const bool cutting = trial.cutoff_threshold > 0.0;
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
    score.check_fitness = meter.value();
    if (cutting && meter.value() < trial.cutoff_threshold) {
      score.cut_off = true;
      score.fitness = meter.value();
      score.steps = i + 1;
      return score;
    }
  }
  score.fitness = meter.value();
  score.steps = trial.steps;
  return score;
}

SwimReport measure_swim(const BodyPlan& plan, double seconds, const SimConfig& sim, SwimFitnessParams params) {
  Swimmer swimmer(plan, sim);
  SwimFitnessMeter meter(swimmer.centre_of_mass(), params);
  SwimReport r;
  r.body_length_m = body_length(plan);
  const int steps = std::max(1, int(std::lround(seconds / sim.dt)));
  for (int i = 0; i < steps; ++i) {
    swimmer.drive_controllers();
    if (!swimmer.step()) {
      r.blew_up = true;
      break;
    }
    meter.add(swimmer.centre_of_mass());
  }
  r.seconds = swimmer.time();
  r.distance_m = glm::length(meter.last() - meter.start());
  r.path_m = meter.path_length();
  r.speed_m_per_s = r.seconds > 0.0 ? r.distance_m / r.seconds : 0.0;
  r.speed_bl_per_s = r.body_length_m > 0.0 ? r.speed_m_per_s / r.body_length_m : 0.0;
  r.fitness = r.blew_up ? 0.0 : meter.value();
  return r;
}

}  // namespace evo
