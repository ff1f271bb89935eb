// crossover: Sims 1994 §5. The two parents' nodes are lined up by index; the child copies
// nodes from one parent, switching to the other at each crossover point. Every node brings
// the edges that leave it; an edge pointing past the child's last node is sent to a random
// node of the child instead.
#include <algorithm>
#include <vector>

#include "genome/genome_edit.h"
#include "genome/limits.h"
#include "genome/operators.h"

namespace evo {

namespace {

Genome cross_once(const Genome& a, const Genome& b, Rng& rng) {
  const Genome* parents[2] = {&a, &b};
  const int longest = int(std::max(a.nodes.size(), b.nodes.size()));
  // One or two crossover points in [1, longest - 1], so a single point always switches
  // parents inside the longer genome (two equal points switch there and straight back).
  const int last = std::max(1, longest - 1);
  std::vector<int> points = {rng.integer(1, last)};
  if (rng.chance(0.5)) points.push_back(rng.integer(1, last));
  std::sort(points.begin(), points.end());

  Genome child;
  child.phase_offsets = a.phase_offsets;  // a creature-level choice, not a gene
  child.period = rng.chance(0.5) ? a.period : b.period;
  child.root = a.root;
  std::vector<int> source;  // which parent each child node came from
  for (int i = 0, side = 0, next = 0;; ++i) {
    while (next < int(points.size()) && points[size_t(next)] == i) {
      side ^= 1;
      ++next;
    }
    const Genome& p = *parents[side];
    // The child ends where the parent being copied runs out of nodes.
    if (i >= int(p.nodes.size())) break;
    child.nodes.push_back(p.nodes[size_t(i)]);
    source.push_back(side);
  }
  const int n = int(child.nodes.size());
  for (int i = 0; i < n; ++i)
    for (const EdgeGene& e : parents[source[size_t(i)]]->edges) {
      if (e.from != i) continue;
      EdgeGene c = e;
      if (c.to >= n) c.to = rng.integer(0, n - 1);
      child.edges.push_back(c);
    }
  if (child.root >= n) child.root = 0;
  return child;
}

}  // namespace

Genome crossover(const Genome& a, const Genome& b, Rng& rng) { return first_valid_child(a, b, rng, cross_once); }

}  // namespace evo
