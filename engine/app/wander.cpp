#include "app/wander.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace evo {

WanderingTarget::WanderingTarget(const glm::dvec3& centre, double radius, double max_speed, uint64_t seed)
    : centre_(centre), radius_(std::max(radius, 0.0)), max_speed_(std::max(max_speed, 0.0)) {
  Rng rng(seed);
  // Per axis, amplitudes summing to radius/sqrt(2): |x| and |z| stay below it, so the point
  // stays in the disc. Frequencies first in relative units, then scaled to the speed.
  const double axis = radius_ / std::sqrt(2.0);
  double fastest = 0.0;  // the larger bound of |dx/dt| and |dz/dt| per unit frequency
  for (std::array<Wave, 3>* waves : {&x_, &z_}) {
    double sum = 0.0;
    for (Wave& w : *waves) {
      w.amplitude = rng.uniform(0.5, 1.0);
      w.omega = rng.uniform(0.6, 1.6);
      w.phase = rng.uniform(0.0, 6.283185307179586);
      sum += w.amplitude;
    }
    double speed = 0.0;
    for (Wave& w : *waves) {
      w.amplitude *= axis / sum;
      speed += w.amplitude * w.omega;
    }
    fastest = std::max(fastest, speed);
  }
  // |v| <= sqrt(vx^2 + vz^2) <= sqrt(2) * the faster axis's bound.
  const double scale = fastest > 0.0 ? max_speed_ / (std::sqrt(2.0) * fastest) : 0.0;
  for (std::array<Wave, 3>* waves : {&x_, &z_})
    for (Wave& w : *waves) w.omega *= scale;
}

glm::dvec3 WanderingTarget::at(double t) const {
  glm::dvec3 p = centre_;
  for (const Wave& w : x_) p.x += w.amplitude * std::sin(w.omega * t + w.phase);
  for (const Wave& w : z_) p.z += w.amplitude * std::sin(w.omega * t + w.phase);
  return p;
}

}  // namespace evo
