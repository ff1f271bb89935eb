#pragma once
// Variation operators on genomes (Shim & Kim 2005, §6; Sims 1994, §5; docs/genome.md). Pure
// functions of their inputs and a seeded generator; every one returns a valid genome
// (validate_genome(g) == "").
#include <string>

#include "core/rng.h"
#include "genome/genome.h"

namespace evo {

// A random genome that expands to 3-10 links, every value inside limits.h.
Genome random_genome(Rng& rng);
// The same, with the creature-level phase-offset switch (paper §9) set as given; mutation,
// crossover and grafting never flip it (the children take the first parent's).
Genome random_genome(Rng& rng, bool phase_offsets);

// Mutation: parameter steps scaled to each value's range, controller points and period,
// structural changes (add/remove a node or an edge, redirect an edge); unreachable nodes are
// collected. `strength` scales how many genes change (1 = the default rate).
void mutate(Genome& g, Rng& rng, double strength = 1.0);

// Crossover (Sims): the nodes of both parents lined up, copied from one then the other
// at crossover points; edges travel with their source nodes.
Genome crossover(const Genome& a, const Genome& b, Rng& rng);

// Grafting (Sims): a copy of `a` with one of its edges redirected into a copy of `b`'s graph.
Genome graft(const Genome& a, const Genome& b, Rng& rng);

// "" when g is valid: sizes and every value inside limits.h, indices in range, root
// reachable, and the body it expands to has 3-10 links. Otherwise the first problem, naming
// the field, e.g. "nodes[2].radius: 0.9 is outside [0.1, 0.4]".
std::string validate_genome(const Genome& g);

}  // namespace evo
