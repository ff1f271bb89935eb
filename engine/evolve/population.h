#pragma once
// The population of the stage-1 search: plain data, owned by the evolution loop and copied
// into snapshots for the sandbox. pagmo2 style: the population holds genomes, their fitness
// records and ids; the algorithm (selection.h) and the evaluator (evaluator.h) are apart.
#include <cstdint>
#include <vector>

#include "evolve/swim_fitness.h"
#include "genome/genome.h"

namespace evo {

enum class Origin : uint8_t {
  Random,        // generation 0 (or a refill when every individual was removed)
  Elite,         // copied unchanged from the previous generation
  Reproduction,  // mutated copy of a tournament winner
  Crossover,     // crossover of a tournament winner and an elite, then mutated
  Graft,         // grafting of a tournament winner and an elite, then mutated
  Founder,       // generation 0 of a run bred on from a creature (evolve --from): its genome or a mutant
};

const char* origin_name(Origin o);

// Stable id of an individual: the generation and slot where it was born. An elite keeps its id
// from generation to generation, so the sandbox can follow (keep, remove) the same creature.
inline uint64_t make_individual_id(int generation, int slot) {
  return (uint64_t(uint32_t(generation)) << 32) | uint32_t(slot);
}

struct Individual {
  uint64_t id = 0;
  Genome genome;
  SwimScore score;
  bool evaluated = false;
  bool pinned = false;   // kept by the user: an elite every generation, never mutated
  bool removed = false;  // discarded by the user: no parent, no elite, replaced next generation
  Origin origin = Origin::Random;
  uint64_t parent_a = 0, parent_b = 0;  // ids (meaningful for the variation origins)

  double fitness() const { return score.fitness; }
};

}  // namespace evo
