#include "evolve/torso_swing.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace evo {

namespace {
constexpr double kPi = 3.14159265358979323846;

// a, continued from `previous` without a jump of more than π.
double unwrap(double a, double previous) {
  while (a - previous > kPi) a -= 2.0 * kPi;
  while (a - previous < -kPi) a += 2.0 * kPi;
  return a;
}

double largest_from_mean(const std::vector<double>& a) {
  if (a.empty()) return 0.0;
  double mean = 0.0;
  for (double x : a) mean += x;
  mean /= double(a.size());
  double worst = 0.0;
  for (double x : a) worst = std::max(worst, std::abs(x - mean));
  return worst * 180.0 / kPi;
}
}  // namespace

TorsoSwing torso_swing(const std::vector<glm::dmat3>& rotations, size_t skip) {
  TorsoSwing out;
  if (rotations.size() <= skip) return out;
  const glm::dmat3 first = rotations[skip];
  const glm::dmat3 to_first = glm::transpose(first);
  std::vector<double> roll, yaw;
  for (size_t i = skip; i < rotations.size(); ++i) {
    const glm::dquat q = glm::quat_cast(to_first * rotations[i]);
    // Twist about z of the swing-twist split: the rotation (w, 0, 0, z) normalised.
    const double twist = 2.0 * std::atan2(q.z, q.w);
    roll.push_back(roll.empty() ? unwrap(twist, 0.0) : unwrap(twist, roll.back()));
    const glm::dvec3 axis = to_first * rotations[i][2];  // the long axis in the first frame
    const double heading = std::atan2(axis.x, axis.z);
    yaw.push_back(yaw.empty() ? unwrap(heading, 0.0) : unwrap(heading, yaw.back()));
  }
  out.roll_deg = largest_from_mean(roll);
  out.yaw_deg = largest_from_mean(yaw);
  return out;
}

}  // namespace evo
