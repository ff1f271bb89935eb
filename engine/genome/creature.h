#pragma once
// A creature as saved and shared: the stage-1 genome, and any number of stage-2 brains.
// One body can carry several brains (for several paths or behaviours), chosen by name.
#include <string>
#include <vector>

#include "genome/genome.h"
#include "sim/sim_config.h"

namespace evo {

// A stage-2 network's genes: plain numbers, interpreted by brain/ (network layout there).
struct BrainRecord {
  std::string name = "follow";  // unique within the creature
  int hidden = 0;               // H, hidden units
  std::string layout;           // outputs, brain/network.h: "" (absent) or "paper", "bend"
  std::vector<double> weights;  // the chromosome, layout as brain/network.h
  std::string trained_on;       // the path it was trained on (informational)
  double fitness = 0.0;         // stage-2 fitness when saved (lower is better)
};

struct Creature {
  std::string name = "creature";
  Genome genome;
  std::vector<BrainRecord> brains;
  double fitness = 0.0;  // stage-1 fitness when saved (higher is better)
  // The physics and the water it was bred in: a gait tuned to one swims differently in another,
  // so every simulation of this creature (swim, train, follow, export, the sandbox) uses them.
  // A file without a "physics" field is servo-era (its water then defaults to crossflow).
  Physics physics = Physics::Muscle;
  DragModel drag = DragModel::Reactive;
};

// The simulation settings a creature swims in: the defaults, in its physics and water.
inline SimConfig creature_sim(const Creature& c) {
  SimConfig sim;
  sim.physics = c.physics;
  sim.drag_model = c.drag;
  return sim;
}

}  // namespace evo
