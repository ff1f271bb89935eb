// graft: Sims 1994 §5. The second parent's graph is appended to a copy of the first; one
// edge of the first is redirected into the second's nodes, so a piece of one body grows on
// the other; what no longer hangs on the root is collected.
#include "genome/genome_edit.h"
#include "genome/limits.h"
#include "genome/operators.h"

namespace evo {

namespace {

Genome graft_once(const Genome& a, const Genome& b, Rng& rng) {
  Genome child = a;
  const int offset = int(a.nodes.size());
  const int own_edges = int(a.edges.size());
  child.nodes.insert(child.nodes.end(), b.nodes.begin(), b.nodes.end());
  for (EdgeGene e : b.edges) {
    e.from += offset;
    e.to += offset;
    child.edges.push_back(e);
  }
  const int target = offset + rng.integer(0, int(b.nodes.size()) - 1);
  if (own_edges > 0) {
    child.edges[size_t(rng.integer(0, own_edges - 1))].to = target;
  } else {
    // A one-node first parent has no edge to redirect: a new edge does the grafting.
    child.edges.push_back(random_edge(rng, rng.integer(0, offset - 1), target));
  }
  return child;
}

}  // namespace

// repair_genome trims a graft that would pass kMaxNodes, farthest nodes first.
Genome graft(const Genome& a, const Genome& b, Rng& rng) { return first_valid_child(a, b, rng, graft_once); }

}  // namespace evo
