#pragma once
// Shared by the brain tests: the bundled stage-1 creature and presets, small hand-made paths.
#include <string>

#include "brain/follow.h"
#include "brain/path.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::test {

inline std::string asset(const std::string& rel) { return std::string(EVQ_SOURCE_DIR) + "/assets/" + rel; }

// assets/creatures/darter.creature.json: the stage-1 champion at the paper's scale (3 capsules,
// 2 motors, period 0.608 s, 1.68 m, 0.533 m/s), evolved with mid-step drag and the joint speed
// limit, so its speed holds at finer time steps (tests/evolve TimeStep).
inline BodyPlan darter_plan() { return expand(load_creature(asset("creatures/darter.creature.json")).genome); }

// The darter is a servo-era file: it swims in the physics and water it names (creature_sim),
// as every command swims it. Tests of its measured behaviour use these.
inline SimConfig darter_sim() { return creature_sim(load_creature(asset("creatures/darter.creature.json"))); }
inline FollowParams darter_params() {
  FollowParams p;
  p.sim = darter_sim();
  return p;
}

inline Path preset(const std::string& name) { return load_path(asset("paths/" + name + ".path.json")); }

}  // namespace evo::test
