#include "sim/sim_config.h"

#include <iterator>

namespace evo {

namespace {
constexpr DragModel kAllDragModels[] = {DragModel::Reactive, DragModel::Paper, DragModel::Water, DragModel::CrossFlow,
                                        DragModel::OpenEnds};

template <size_t N>
std::string quoted_list(const DragModel (&models)[N]) {
  std::string out;
  for (size_t i = 0; i < N; ++i)
    out += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string("\"") + drag_model_name(models[i]) + "\"";
  return out;
}
}  // namespace

const char* drag_model_name(DragModel m) {
  switch (m) {
    case DragModel::Paper: return "paper";
    case DragModel::CrossFlow: return "crossflow";
    case DragModel::OpenEnds: return "open-ends";
    case DragModel::Water: return "water";
    case DragModel::Reactive: return "reactive";
  }
  return "water";
}

bool parse_drag_model(const std::string& name, DragModel* m) {
  for (DragModel d : kAllDragModels)
    if (name == drag_model_name(d)) {
      *m = d;
      return true;
    }
  return false;
}

std::string water_choices() { return quoted_list(kWaters); }
std::string drag_model_choices() { return quoted_list(kAllDragModels); }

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
