#pragma once
// Stage 2's settings, field by field (core/settings_table.h): the one place that gives each
// field of TrainSettings its checkpoint name, bounds, unit and command-line option. The brain
// checkpoint's writer and reader (brain/train_files.cpp), validate_train_settings, `train`'s range
// checks and the Training panel's clamps all read it (docs/formats.md, docs/decisions.md).
#include <string>

#include "brain/trainer.h"
#include "core/settings_table.h"

namespace evo {

// The tightest heading-failure distance a run trains with, final or at a curriculum's start, BL.
inline constexpr double kMinHeadingFailureBl = 0.1;

// In the order the checkpoint's "settings" lists them (the writer keeps this order).
const SettingTable<TrainSettings>& train_fields();

// train_fields()'s field `name` ("population", "k4"); std::logic_error for another.
inline const SettingField<TrainSettings>& train_field(const char* name) { return setting_field(train_fields(), name); }

}  // namespace evo
