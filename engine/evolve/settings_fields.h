#pragma once
// Stage 1's settings, field by field (core/settings_table.h): the one place that gives each
// field of EvolutionSettings its checkpoint name, bounds, unit and command-line option. The
// checkpoint's writer and reader (evolve/checkpoint.cpp), validate_settings, `evolve`'s range
// checks and the Evolution panel's clamps all read it (docs/formats.md, docs/decisions.md).
#include "core/settings_table.h"
#include "evolve/evolution.h"

namespace evo {

// In the order the checkpoint's "settings" lists them (sorted by the writer, so the order here
// is for the reader).
const SettingTable<EvolutionSettings>& evolution_fields();

// evolution_fields()'s field `name` ("population", "steer.power"); std::logic_error for another.
inline const SettingField<EvolutionSettings>& evolution_field(const char* name) {
  return setting_field(evolution_fields(), name);
}

}  // namespace evo
