#pragma once
// Building blocks of the variation operators (genome/operators.h): random genes, clamping
// into limits.h, removing nodes, collecting unreachable ones, and the repair every operator
// ends with. Plain functions on a Genome; the only randomness comes from the caller's Rng.
#include <string>
#include <vector>

#include "core/rng.h"
#include "genome/genome.h"

namespace evo {

// Shortest text that reads back as the same double ("0.1", "1e-05"), for messages.
std::string format_number(double v);

// Angles wrap into [0, 2π) and phases into [0, 1): both are cyclic, so a step past an end
// comes back at the other.
double wrap_angle(double a);
double wrap_phase(double p);

// A node or an edge with every value drawn inside limits.h. Random bodies should have a fair
// chance to swim, so joint ranges start at 0.3 rad rather than the 0.1 rad floor (mutation
// still reaches it) and edges leaving the root are reflected half the time.
NodeGene random_node(Rng& rng);
EdgeGene random_edge(Rng& rng, int from, int to);

// Nodes reachable from the root along edges (the root itself included).
std::vector<bool> reachable_nodes(const Genome& g);

// Removes node k (not the root) and every edge touching it; later indices shift down.
void remove_node(Genome& g, int k);

// Removes unreachable nodes and renumbers the rest in breadth-first order from the root, so
// the root becomes node 0 and crossover lines up nodes by their distance from the body.
// Edge order is kept, so the expanded body does not change.
void collect_unreachable(Genome& g);

// Every value into its range (non-finite ones to the middle of it), unused controller points
// zeroed, angles and phases wrapped; edges with indices out of range dropped.
void clamp_to_limits(Genome& g);

// Makes any genome valid if it can: clamps, drops bad edges, collects unreachable nodes,
// trims to kMaxNodes (deepest nodes first) and kMaxEdges, and adds a reflected limb to the
// root while the body has fewer than kMinLinks links. Returns validate_genome's verdict.
std::string repair_genome(Genome& g, Rng& rng);

// What a two-parent operator returns: `one_try(a, b, rng)` repaired, up to 8 tries until one
// is valid; else the first parent repaired, as reproduction would give. A parent with no nodes
// gives the other, repaired.
Genome first_valid_child(const Genome& a, const Genome& b, Rng& rng,
                         Genome (*one_try)(const Genome&, const Genome&, Rng&));

}  // namespace evo
