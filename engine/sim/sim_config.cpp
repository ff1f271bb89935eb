#include "sim/sim_config.h"

#include "core/quoted_list.h"
#include "sim/water.h"

namespace evo {

const char* drag_model_name(DragModel m) { return water_model(m).name; }
const char* drag_model_description(DragModel m) { return water_model(m).description; }

bool parse_drag_model(const std::string& name, DragModel* m) {
  for (const WaterModel& w : kWaterModels)
    if (name == w.name) {
      *m = w.model;
      return true;
    }
  return false;
}

std::string water_choices() { return quoted_list(kWaters, drag_model_name); }
std::string drag_model_choices() {
  return quoted_list(kWaterModels, [](const WaterModel& w) { return w.name; });
}

const char* physics_name(Physics p) { return p == Physics::Servo ? "servo" : "muscle"; }

bool parse_physics(const std::string& name, Physics* p) {
  for (Physics q : {Physics::Servo, Physics::Muscle})
    if (name == physics_name(q)) {
      *p = q;
      return true;
    }
  return false;
}

}  // namespace evo
