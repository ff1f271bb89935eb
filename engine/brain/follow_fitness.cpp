#include "brain/follow_fitness.h"

#include <algorithm>

namespace evo {

const char* group_name(FollowGroup g) {
  switch (g) {
    case FollowGroup::Normal: return "normal";
    case FollowGroup::HeadingFailure: return "heading_failure";
    case FollowGroup::BlowUp: return "blow_up";
  }
  return "?";
}

FitnessScale fitness_scale(double body_length, double straight_speed) {
  return {body_length, std::max(straight_speed, kMinReferenceSpeedBl * body_length)};
}

double instantaneous_fitness(const FollowFitnessParams& k, double d_min, double v_t, double a_t,
                             const FitnessScale& scale) {
  const double bl = scale.body_length;
  if (k.relative) {
    d_min /= bl;
    v_t /= scale.speed;
    a_t *= bl / (scale.speed * scale.speed);
  }
  const double paper = k.k1 * d_min - k.k2 * v_t - k.k3 * a_t;
  if (k.k4 == 0.0) return paper;
  const double d_bl = k.relative ? d_min : d_min / bl;
  return paper + k.k4 * std::max(v_t, 0.0) * std::min(d_bl, 1.0);
}

void FollowFitnessMeter::add(double d_min, double v_t, double a_t, double dt) {
  integral_ += instantaneous_fitness(k_, d_min, v_t, a_t, scale_) * dt;
  time_ += dt;
}

double FollowFitnessMeter::score(FollowGroup group, double run_time) const {
  const double m = std::clamp(mean(), -kFailureMeanClamp, kFailureMeanClamp);
  switch (group) {
    case FollowGroup::HeadingFailure: {
      const double early = run_time > 0.0 ? std::clamp(1.0 - time_ / run_time, 0.0, 1.0) : 0.0;
      return k_.heading_penalty + m + k_.early_failure_weight * early;
    }
    case FollowGroup::BlowUp: return k_.blowup_penalty + m;
    case FollowGroup::Normal: break;
  }
  if (time_ > 0.0 && time_ < run_time) return integral_ * (run_time / time_);
  return integral_;
}

double next_check_time(double run_time, double alpha, int normal_count, int population) {
  const double share = population > 0 ? std::clamp(double(normal_count) / population, 0.0, 1.0) : 0.0;
  return run_time * ((1.0 - alpha) * share + alpha);
}

}  // namespace evo
