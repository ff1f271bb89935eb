#pragma once
// What a short stage-1 swim tells about a creature before stage 2 (Shim & Kim 2005, §7):
// - the torso: the part that stays, on average, closest to the centre of mass. The network
//   sees velocity and target in its frame (the paper: an arbitrary body has no labelled
//   trunk, so one must be chosen);
// - the forward direction: where its stage-1 gait takes it, measured, not assumed from the
//   rest pose (a creature may swim tail first or sideways).
#include <glm/vec3.hpp>

#include "sim/body_plan.h"
#include "sim/swimmer.h"

namespace evo {

// Long enough for a few strokes of the slowest gait (D = 1.2 s).
inline constexpr double kProbeSeconds = 4.0;

struct CreatureProbe {
  int torso = 0;
  glm::dvec3 forward{0.0, 0.0, 1.0};  // unit, in the rest pose's frame
  double speed = 0.0;                 // mean speed along forward after the first cycle, m/s
  double body_length = 0.0;           // m (sim/body_plan.h)
  bool blew_up = false;
};

// Runs `plan` from rest with its own controllers for `seconds`. The torso averages every
// step; forward and speed come from the centre of mass displacement between the end of the
// first cycle (the start-up transient left out) and the end. A creature that does not move
// (displacement under 1 mm) gets its root's axis as forward. If the swim blows up, what was
// measured until then is used.
CreatureProbe probe_creature(const BodyPlan& plan, const SimConfig& sim = {}, double seconds = kProbeSeconds);

}  // namespace evo
