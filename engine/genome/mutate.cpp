// mutate: Sims 1994 §5 "mutation", parameter and structure changes, then repair.
#include <algorithm>
#include <cmath>

#include "genome/genome_edit.h"
#include "genome/limits.h"
#include "genome/operators.h"

namespace evo {

namespace {

// Gaussian step of a tenth of a value's range: big enough to move a design in a few
// generations, small enough that most children resemble their parent.
constexpr double kStepFraction = 0.1;
// Expected number of parameter changes per mutation at strength 1 (Sims scales the rate by
// the genome size so that a big genome does not change more than a small one).
constexpr double kParameterChanges = 1.5;
// Chance of each structural change at strength 1.
constexpr double kAddNode = 0.05, kRemoveNode = 0.05, kAddEdge = 0.05, kRemoveEdge = 0.05, kRedirectEdge = 0.05;

// Visits every parameter in a fixed order. In counting mode it only counts; otherwise each
// parameter changes with probability p, or exactly the parameter number `forced`.
class ParameterPass {
 public:
  ParameterPass(Rng& rng, double p, int forced = -1) : rng_(rng), p_(p), forced_(forced) {}
  int visited() const { return index_; }
  int changes() const { return changes_; }

  void real(double& v, double lo, double hi) {
    if (!hit()) return;
    double x = v + kStepFraction * (hi - lo) * rng_.normal();
    if (x > hi) x = 2.0 * hi - x;  // reflect off the bounds, so the ends are not sticky
    if (x < lo) x = 2.0 * lo - x;
    v = std::clamp(x, lo, hi);
  }
  void angle(double& a) {
    if (hit()) a = wrap_angle(a + kStepFraction * limits::kMaxAngle * rng_.normal());
  }
  void phase(double& ph) {
    if (hit()) ph = wrap_phase(ph + kStepFraction * rng_.normal());
  }
  void integer(int& v, int lo, int hi) {
    if (!hit()) return;
    const int step = (v == lo) ? 1 : (v == hi) ? -1 : (rng_.chance(0.5) ? 1 : -1);
    v = std::clamp(v + step, lo, hi);
  }
  void flag(bool& b) {
    if (hit()) b = !b;
  }
  // Another kind of the table, each alike. With two kinds there is one other and no draw, so
  // genomes bred before the table keep their random streams.
  void joint(JointType& j) {
    if (!hit()) return;
    size_t step = 1;
    if (kJointKindCount > 2) step += size_t(rng_.integer(0, int(kJointKindCount) - 2));
    j = kJointKinds[(joint_kind_index(j) + step) % kJointKindCount].type;
  }
  // One more control point (a new random value at the end) or one fewer.
  void point_count(ControllerCurve& c) {
    if (!hit()) return;
    const bool grow = c.count == kMinControlPoints || (c.count < kMaxControlPoints && rng_.chance(0.5));
    if (grow) {
      c.points[size_t(c.count)] = rng_.uniform(-1.0, 1.0);
      ++c.count;
    } else {
      --c.count;
      c.points[size_t(c.count)] = 0.0;
    }
  }

 private:
  bool hit() {
    const int i = index_++;
    const bool h = p_ <= 0.0 && forced_ < 0 ? false : forced_ >= 0 ? i == forced_ : rng_.chance(p_);
    changes_ += h;
    return h;
  }
  Rng& rng_;
  double p_;
  int forced_;
  int index_ = 0;
  int changes_ = 0;
};

void visit_parameters(Genome& g, ParameterPass& pass) {
  using namespace limits;
  pass.real(g.period, kMinPeriod, kMaxPeriod);
  for (int i = 0; i < int(g.nodes.size()); ++i) {
    NodeGene& n = g.nodes[size_t(i)];
    pass.real(n.length, kMinLength, kMaxLength);
    pass.real(n.radius, kMinRadius, kMaxRadius);
    pass.integer(n.recursion_limit, kMinRecursion, kMaxRecursion);
    // The root's joint and motors are used only if some edge copies the root as a child;
    // otherwise changing them would be a mutation that changes nothing.
    const bool has_joint =
        i != g.root || std::any_of(g.edges.begin(), g.edges.end(), [&](const EdgeGene& e) { return e.to == i; });
    if (!has_joint) continue;
    pass.joint(n.joint);
    for (int d = 0; d < dof_count(n.joint); ++d) {
      pass.real(n.joint_range[size_t(d)], kMinJointRange, kMaxJointRange);
      MotorProgram& m = n.motor[size_t(d)];
      pass.point_count(m.curve);
      for (int j = 0; j < m.curve.count; ++j) pass.real(m.curve.points[size_t(j)], -1.0, 1.0);
      if (g.phase_offsets) pass.phase(m.phase);  // unused genes are not worth a mutation
    }
    // The wave gene shows only where the node repeats along a chain.
    if (g.phase_offsets && n.recursion_limit > 1) pass.phase(n.copy_phase);
  }
  for (EdgeGene& e : g.edges) {
    pass.real(e.attach, 0.0, 1.0);
    pass.angle(e.theta);
    pass.angle(e.phi);
    pass.angle(e.delta);
    pass.real(e.length_scale, kMinScale, kMaxScale);
    pass.real(e.radius_scale, kMinScale, kMaxScale);
    pass.flag(e.reflect);
    pass.flag(e.terminal_only);
  }
}

// Structural changes; returns how many were made.
int mutate_structure(Genome& g, Rng& rng, double strength) {
  using namespace limits;
  auto chance = [&](double p) { return rng.chance(std::min(1.0, p * strength)); };
  int changes = 0;
  const auto node_count = [&] { return int(g.nodes.size()); };
  if (chance(kAddNode) && node_count() < kMaxNodes && int(g.edges.size()) < kMaxEdges) {
    const int from = rng.integer(0, node_count() - 1);
    g.nodes.push_back(random_node(rng));
    g.edges.push_back(random_edge(rng, from, node_count() - 1));
    ++changes;
  }
  if (chance(kRemoveNode) && node_count() > 1) {
    int k = rng.integer(0, node_count() - 2);
    if (k >= g.root) ++k;  // any node but the root
    remove_node(g, k);
    ++changes;
  }
  if (chance(kAddEdge) && int(g.edges.size()) < kMaxEdges) {
    g.edges.push_back(random_edge(rng, rng.integer(0, node_count() - 1), rng.integer(0, node_count() - 1)));
    ++changes;
  }
  if (chance(kRemoveEdge) && !g.edges.empty()) {
    g.edges.erase(g.edges.begin() + rng.integer(0, int(g.edges.size()) - 1));
    ++changes;
  }
  if (chance(kRedirectEdge) && !g.edges.empty() && node_count() > 1) {
    EdgeGene& e = g.edges[size_t(rng.integer(0, int(g.edges.size()) - 1))];
    int to = rng.integer(0, node_count() - 2);
    if (to >= e.to) ++to;  // a different target, or it would change nothing
    e.to = to;
    ++changes;
  }
  return changes;
}

}  // namespace

void mutate(Genome& g, Rng& rng, double strength) {
  if (!(strength > 0.0)) return;
  const bool phase_offsets = g.phase_offsets;
  Genome original = g;
  if (!repair_genome(original, rng).empty()) return;  // cannot happen for a valid input
  for (int attempt = 0; attempt < 8; ++attempt) {
    Genome child = original;
    ParameterPass counting(rng, 0.0);
    visit_parameters(child, counting);
    const double p = std::min(1.0, strength * kParameterChanges / std::max(1, counting.visited()));
    ParameterPass pass(rng, p);
    visit_parameters(child, pass);
    int changes = pass.changes() + mutate_structure(child, rng, strength);
    if (changes == 0) {
      // Never hand back an unchanged copy: it would cost an evaluation and teach nothing.
      ParameterPass one(rng, 0.0, rng.integer(0, counting.visited() - 1));
      visit_parameters(child, one);
    }
    child.phase_offsets = phase_offsets;
    if (repair_genome(child, rng).empty()) {
      g = std::move(child);
      return;
    }
  }
  g = std::move(original);  // every attempt broke the body (e.g. fewer than 3 links)
}

}  // namespace evo
