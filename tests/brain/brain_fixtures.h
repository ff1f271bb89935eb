#pragma once
// Shared by the brain tests: the bundled stage-1 creature and presets, small hand-made paths.
#include <string>

#include "brain/follow.h"
#include "brain/path.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::test {

inline std::string asset(const std::string& rel) { return std::string(EVQ_SOURCE_DIR) + "/assets/" + rel; }

// assets/creatures/darter.creature.json: a stage-1 result (3 capsules, two of them a mirrored
// pair, 2 motors, period 0.305 s, 1.27 m, 0.78 m/s), re-evolved on the final physics (joint
// strength from the thinner part, explicit capped drag, joint stop fudge 0.1).
inline BodyPlan darter_plan() { return expand(load_creature(asset("creatures/darter.creature.json")).genome); }

inline Path preset(const std::string& name) { return load_path(asset("paths/" + name + ".path.json")); }

}  // namespace evo::test
