#pragma once
// A target that wanders the tank by itself, for the unattended demo's follow-the-pointer
// phase: a smooth random path in a horizontal disc, as a hand moving a pointer about would
// give. Each horizontal axis is a sum of three sinusoids of random frequency and phase
// (seeded), scaled so that the point never leaves the disc and never moves faster than
// `max_speed`: a creature can keep up, and the path never repeats within a demo.
#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

namespace evo {

class WanderingTarget {
 public:
  // A disc of `radius` m around `centre` (its height is the target's), moving at most
  // `max_speed` m/s.
  WanderingTarget(const glm::dvec3& centre, double radius, double max_speed, uint64_t seed);
  glm::dvec3 at(double seconds) const;
  double radius() const { return radius_; }
  double max_speed() const { return max_speed_; }

 private:
  struct Wave {
    double amplitude, omega, phase;
  };
  glm::dvec3 centre_;
  double radius_, max_speed_;
  std::array<Wave, 3> x_{}, z_{};
};

}  // namespace evo
