#pragma once
// The bundled files the sandbox ships (assets/), as every test reads them: the one fish and
// the one darter the tests share (tests/sim/sim_fixtures.h spells the fish out as a BodyPlan
// for the sim tests, which link no genome; tests/genome checks the two agree).
#include <string>

#include "genome/creature.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::test {

inline std::string asset(const std::string& rel) { return std::string(EVQ_SOURCE_DIR) + "/assets/" + rel; }

// assets/creatures/fish.creature.json: hand-made, a body and a two-segment tail beating side to
// side with a quarter-period lag (3 links, hinges, period 0.4 s).
inline Creature fish_creature() { return load_creature(asset("creatures/fish.creature.json")); }

// assets/creatures/darter.creature.json: the stage-1 champion at the paper's scale (3 capsules,
// 2 motors, period 0.608 s, 1.68 m, 0.533 m/s), evolved with mid-step drag and the joint speed
// limit, so its speed holds at finer time steps (tests/evolve TimeStep).
inline Creature darter_creature() { return load_creature(asset("creatures/darter.creature.json")); }
inline BodyPlan darter_plan() { return expand(darter_creature().genome); }

// The darter is a servo-era file: it swims in the physics and water it names (creature_sim),
// as every command swims it. Tests of its measured behaviour use these.
inline SimConfig darter_sim() { return creature_sim(darter_creature()); }

}  // namespace evo::test
