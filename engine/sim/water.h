#pragma once
// The waters, in one table (kWaterModels): each DragModel's name, what it is, and the forces it
// applies. The forces are sim/drag.h's pure functions; the Swimmer calls them through the row of
// its SimConfig::drag_model (docs/physics.md, Drag). A new water: a DragModel value
// (sim/sim_config.h), its force functions in their own file, a row below; in kWaters too if new
// runs may choose it (docs/decisions.md, Modules).
#include <glm/vec3.hpp>

#include "sim/drag.h"
#include "sim/sim_config.h"

namespace evo {

struct WaterModel {
  DragModel model;
  const char* name;         // on the command line and in files
  const char* description;  // for --help and the UI, a phrase
  // Drag on each part for its centre-of-mass velocity v; `axis` is the part's unit axis.
  glm::dvec3 (*drag_force)(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho);
  // Drag torque coefficients about the part's local axes (drag_torque_local).
  glm::dvec3 (*torque_coefficients)(const CapsuleShape& c, double rho);
  // Whether an end inside a neighbour meets no water (CapsuleShape's open shares from
  // open_end_fractions); otherwise every end counts as open.
  bool covered_ends;
  // Whether trailing ends shed a wake and feel its reaction (wake_force; Swimmer::apply_wake).
  bool wake;
  // The physics a creature file may swim it in (docs/physics.md, Generations): the servo-era
  // waters only under servos, the measured ones only under muscles, the paper's under both.
  bool servo, muscle;
};

// Every water, in the order error messages list them: those new runs may choose first (kWaters).
// Each row: model, name, description; drag force, torque coefficients; covered ends, wake;
// servo, muscle.
inline constexpr WaterModel kWaterModels[] = {
    {DragModel::Reactive, "reactive",
     "cross-flow drag with measured coefficients (a side-on cylinder, rounded open ends, skin "
     "friction) plus the thrust of the water shed at trailing ends (Lighthill 1971)",
     drag_force_water, drag_torque_coefficients_water, true, true, false, true},
    {DragModel::Paper, "paper", "Shim & Kim's force, always straight against the motion",  //
     drag_force, drag_torque_coefficients, false, false, true, true},
    {DragModel::Water, "water", "the reactive water's drag without the wake, for muscle files bred before it",
     drag_force_water, drag_torque_coefficients_water, true, false, false, true},
    {DragModel::CrossFlow, "crossflow",
     "the servo era's default: the paper's areas, flow along and across the axis dragged apart", drag_force_crossflow,
     drag_torque_coefficients, false, false, true, false},
    {DragModel::OpenEnds, "open-ends", "the servo era's crossflow where an end inside a neighbour meets no water",
     drag_force_open_ends, drag_torque_coefficients, true, false, true, false},
};

// The row of `m`.
constexpr const WaterModel& water_model(DragModel m) {
  for (const WaterModel& w : kWaterModels)
    if (w.model == m) return w;
  return kWaterModels[0];  // not reached: every DragModel has a row (tests/sim/water_test.cpp)
}

}  // namespace evo
