#include "brain/target_jumps.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/rng.h"

namespace evo {

namespace {

glm::dvec3 random_direction(Rng& rng, bool horizontal) {
  if (horizontal) {
    const double a = rng.uniform(0.0, 6.283185307179586);
    return {std::sin(a), 0.0, std::cos(a)};
  }
  for (;;) {  // a normal vector's direction is uniform on the sphere
    const glm::dvec3 v(rng.normal(), rng.normal(), rng.normal());
    const double len = glm::length(v);
    if (len > 1e-9) return v / len;
  }
}

}  // namespace

TargetJumpResult run_target_jumps(const BodyPlan& rest_plan, const CreatureProbe& probe, const Network* brain,
                                  const FollowParams& params, const TargetJumpOptions& o) {
  Rng rng(o.seed);
  TargetFollower f(rest_plan, probe, brain, params, glm::dvec3(0.0), glm::dvec3(0, 0, 1), o.steering);
  const double bl = f.body_length();
  const int steps = std::max(1, int(std::lround(o.interval / params.sim.dt)));
  TargetJumpResult r;
  for (int j = 0; j < o.jumps && !r.blew_up; ++j) {
    f.set_target(f.centre_of_mass() + random_direction(rng, o.horizontal) * (o.distance_bl * bl));
    double closest = f.distance(), reached_at = -1.0;
    for (int s = 0; s < steps; ++s) {
      if (!f.step()) {
        r.blew_up = true;
        break;
      }
      closest = std::min(closest, f.distance());
      if (reached_at < 0.0 && f.distance() <= o.reach_bl * bl) reached_at = (s + 1) * params.sim.dt;
    }
    r.closest_bl.push_back(closest / bl);
    r.reach_seconds.push_back(reached_at);
    r.reached += reached_at >= 0.0;
  }
  return r;
}

}  // namespace evo
