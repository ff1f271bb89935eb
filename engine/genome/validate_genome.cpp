// validate_genome: the one rule every operator and the file loader enforce. Field names are
// those of the creature file (genome/creature_file.h), so a loader can prefix "genome.".
#include <cmath>
#include <string>
#include <vector>

#include "genome/expand.h"
#include "genome/genome_edit.h"
#include "genome/limits.h"
#include "genome/operators.h"

namespace evo {

namespace {

std::string outside(const std::string& field, double v, double lo, double hi, bool hi_open = false) {
  return field + ": " + format_number(v) + " is outside [" + format_number(lo) + ", " + format_number(hi) +
         (hi_open ? ")" : "]");
}

// NaN fails every comparison, so !(lo <= v && v <= hi) also rejects it.
bool inside(double v, double lo, double hi) { return lo <= v && v <= hi; }

std::string check_node(const NodeGene& n, const std::string& at) {
  using namespace limits;
  if (!inside(n.length, kMinLength, kMaxLength)) return outside(at + ".length", n.length, kMinLength, kMaxLength);
  if (!inside(n.radius, kMinRadius, kMaxRadius)) return outside(at + ".radius", n.radius, kMinRadius, kMaxRadius);
  if (!is_joint_type(n.joint)) return at + ".joint: " + std::to_string(int(n.joint)) + " is not a joint type";
  for (int k = 0; k < 2; ++k)
    if (!inside(n.joint_range[k], kMinJointRange, kMaxJointRange))
      return outside(at + ".joint_range[" + std::to_string(k) + "]", n.joint_range[k], kMinJointRange, kMaxJointRange);
  if (n.recursion_limit < kMinRecursion || n.recursion_limit > kMaxRecursion)
    return outside(at + ".recursion_limit", n.recursion_limit, kMinRecursion, kMaxRecursion);
  for (int k = 0; k < 2; ++k) {
    const std::string m = at + ".motors[" + std::to_string(k) + "]";
    const ControllerCurve& c = n.motor[k].curve;
    if (c.count < kMinControlPoints || c.count > kMaxControlPoints)
      return m + ".points: " + std::to_string(c.count) + " points, need " + std::to_string(kMinControlPoints) + " to " +
             std::to_string(kMaxControlPoints);
    for (int j = 0; j < c.count; ++j)
      if (!inside(c.points[size_t(j)], -1.0, 1.0))
        return outside(m + ".points[" + std::to_string(j) + "]", c.points[size_t(j)], -1.0, 1.0);
    // Phases are stored (and kept in range) even when the creature does not use them.
    const double ph = n.motor[k].phase;
    if (!(ph >= 0.0 && ph < 1.0)) return outside(m + ".phase", ph, 0.0, 1.0, true);
  }
  if (!(n.copy_phase >= 0.0 && n.copy_phase < 1.0)) return outside(at + ".copy_phase", n.copy_phase, 0.0, 1.0, true);
  return "";
}

std::string check_edge(const EdgeGene& e, const std::string& at, int node_count) {
  using namespace limits;
  if (e.from < 0 || e.from >= node_count) return outside(at + ".from", e.from, 0, node_count - 1);
  if (e.to < 0 || e.to >= node_count) return outside(at + ".to", e.to, 0, node_count - 1);
  if (!inside(e.attach, 0.0, 1.0)) return outside(at + ".attach", e.attach, 0.0, 1.0);
  if (!inside(e.theta, 0.0, kMaxAngle)) return outside(at + ".theta", e.theta, 0.0, kMaxAngle);
  if (!inside(e.phi, 0.0, kMaxAngle)) return outside(at + ".phi", e.phi, 0.0, kMaxAngle);
  if (!inside(e.delta, 0.0, kMaxAngle)) return outside(at + ".delta", e.delta, 0.0, kMaxAngle);
  if (!inside(e.length_scale, kMinScale, kMaxScale))
    return outside(at + ".length_scale", e.length_scale, kMinScale, kMaxScale);
  if (!inside(e.radius_scale, kMinScale, kMaxScale))
    return outside(at + ".radius_scale", e.radius_scale, kMinScale, kMaxScale);
  return "";
}

}  // namespace

std::string validate_genome(const Genome& g) {
  using namespace limits;
  const int n = int(g.nodes.size());
  if (n < 1) return "nodes: the genome has no nodes";
  if (n > kMaxNodes) return "nodes: " + std::to_string(n) + " nodes, at most " + std::to_string(kMaxNodes);
  if (int(g.edges.size()) > kMaxEdges)
    return "edges: " + std::to_string(g.edges.size()) + " edges, at most " + std::to_string(kMaxEdges);
  if (g.root < 0 || g.root >= n) return outside("root", g.root, 0, n - 1);
  if (!inside(g.period, kMinPeriod, kMaxPeriod)) return outside("period", g.period, kMinPeriod, kMaxPeriod);
  for (int i = 0; i < n; ++i)
    if (std::string p = check_node(g.nodes[size_t(i)], "nodes[" + std::to_string(i) + "]"); !p.empty()) return p;
  for (size_t i = 0; i < g.edges.size(); ++i)
    if (std::string p = check_edge(g.edges[i], "edges[" + std::to_string(i) + "]", n); !p.empty()) return p;
  // Every node must be reachable from the root: the operators collect the others, and a
  // node no edge leads to is dead weight that crossover would still line up.
  const std::vector<bool> reach = reachable_nodes(g);
  for (int i = 0; i < n; ++i)
    if (!reach[size_t(i)]) return "nodes[" + std::to_string(i) + "]: not reachable from the root";
  const BodyPlan plan = expand(g);
  if (int(plan.parts.size()) < kMinLinks)
    return "edges: the genome expands to " + std::to_string(plan.parts.size()) + " links, need at least " +
           std::to_string(kMinLinks);
  if (std::string p = validate_plan(plan); !p.empty()) return "body: " + p;
  return "";
}

}  // namespace evo
