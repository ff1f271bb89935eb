#include "sim/muscle.h"

#include <algorithm>
#include <cmath>

namespace evo {

double force_velocity(double omega_along, double max_speed) {
  const double u = omega_along / max_speed;
  if (u >= 1.0) return 0.0;
  if (u >= 0.0) return (1.0 - u) / (1.0 + u / kHillCurvature);  // Hill: (1-u)/(1+u/a)
  // Lengthening: rises from 1 towards the plateau. The rate is chosen so the slope at u = 0
  // equals Hill's, -(1 + 1/a), so the curve has no kink where the joint reverses.
  const double x = -u, rise = kEccentricPlateau - 1.0, k = rise / (1.0 + 1.0 / kHillCurvature);
  return 1.0 + rise * x / (x + k);
}

double available_torque(const MuscleSpec& m, double command_speed, double joint_speed) {
  return std::min(m.max_torque * force_velocity(command_speed, m.max_speed),
                  m.max_power / std::max({command_speed, joint_speed, 1e-9}));
}

}  // namespace evo
