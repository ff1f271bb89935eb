#include "brain/torso.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "brain/placement.h"

namespace evo {

CreatureProbe probe_creature(const BodyPlan& plan, const SimConfig& sim, double seconds) {
  CreatureProbe probe;
  probe.body_length = body_length(plan);
  Swimmer swimmer(plan, sim);
  const int n = swimmer.part_count();
  const int steps = std::max(1, int(std::lround(seconds / sim.dt)));
  const int transient = std::min(steps - 1, int(std::lround(plan.period / sim.dt)));
  std::vector<double> sum(size_t(n), 0.0);
  glm::dvec3 from = swimmer.centre_of_mass(), to = from;
  int measured = 0;
  for (int s = 0; s < steps; ++s) {
    swimmer.drive_controllers();
    if (!swimmer.step()) {
      probe.blew_up = true;
      break;
    }
    const glm::dvec3 com = swimmer.centre_of_mass();
    for (int i = 0; i < n; ++i) sum[size_t(i)] += glm::length(swimmer.part(i).position - com);
    ++measured;
    if (s + 1 == transient) from = com;
    to = com;
  }
  if (measured == 0) {
    // Nothing simulated: rest-pose distances decide.
    const glm::dvec3 com = rest_centre_of_mass(plan);
    for (int i = 0; i < n; ++i) sum[size_t(i)] = glm::length(plan.parts[size_t(i)].centre() - com);
  }
  probe.torso = torso_from_distances(sum);
  const glm::dvec3 d = to - from;
  const double len = glm::length(d);
  const double t = (measured - std::max(transient, 0)) * sim.dt;
  if (len > 1e-3) {
    probe.forward = d / len;
    probe.speed = t > 0.0 ? len / t : 0.0;
  } else {
    probe.forward = plan.parts[0].axis();
  }
  return probe;
}

}  // namespace evo
