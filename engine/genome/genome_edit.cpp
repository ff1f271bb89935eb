#include "genome/genome_edit.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>

#include "genome/expand.h"
#include "genome/limits.h"
#include "genome/operators.h"

namespace evo {

namespace {

double clamp_real(double v, double lo, double hi) {
  if (!std::isfinite(v)) return 0.5 * (lo + hi);
  return std::clamp(v, lo, hi);
}

// Breadth-first order of the nodes reachable from the root, following edges in their order.
std::vector<int> bfs_order(const Genome& g, std::vector<int>* depth = nullptr) {
  const int n = int(g.nodes.size());
  std::vector<int> order;
  std::vector<int> d(size_t(n), -1);
  if (g.root < 0 || g.root >= n) return order;
  std::deque<int> queue{g.root};
  d[size_t(g.root)] = 0;
  while (!queue.empty()) {
    const int cur = queue.front();
    queue.pop_front();
    order.push_back(cur);
    for (const EdgeGene& e : g.edges)
      if (e.from == cur && e.to >= 0 && e.to < n && d[size_t(e.to)] < 0) {
        d[size_t(e.to)] = d[size_t(cur)] + 1;
        queue.push_back(e.to);
      }
  }
  if (depth) *depth = std::move(d);
  return order;
}

int link_count(const Genome& g) { return int(expand(g).parts.size()); }

}  // namespace

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double wrap_angle(double a) {
  if (!std::isfinite(a)) return 0.0;
  double w = std::fmod(a, limits::kMaxAngle);
  if (w < 0.0) w += limits::kMaxAngle;
  return w >= limits::kMaxAngle ? 0.0 : w;  // -tiny + 2π rounds to 2π
}

double wrap_phase(double p) {
  if (!std::isfinite(p)) return 0.0;
  const double w = p - std::floor(p);
  return w >= 1.0 ? 0.0 : w;
}

NodeGene random_node(Rng& rng) {
  using namespace limits;
  NodeGene n;
  n.length = rng.uniform(kMinLength, kMaxLength);
  n.radius = rng.uniform(kMinRadius, kMaxRadius);
  // Every kind of the table alike (for two kinds the draw is the old coin flip, u < 1/2).
  n.joint = kJointKinds[std::min(size_t(rng.uniform() * double(kJointKindCount)), kJointKindCount - 1)].type;
  for (double& r : n.joint_range) r = rng.uniform(0.3, kMaxJointRange);
  // Most nodes appear once; a few repeat into segmented tails or chains.
  n.recursion_limit = rng.chance(0.6) ? 1 : rng.integer(2, kMaxRecursion);
  for (MotorProgram& m : n.motor) {
    m.curve.count = rng.integer(kMinControlPoints, kMaxControlPoints);
    m.curve.points.fill(0.0);
    for (int j = 0; j < m.curve.count; ++j) m.curve.points[size_t(j)] = rng.uniform(-1.0, 1.0);
    m.phase = rng.uniform();
  }
  return n;
}

EdgeGene random_edge(Rng& rng, int from, int to) {
  using namespace limits;
  EdgeGene e;
  e.from = from;
  e.to = to;
  e.attach = rng.uniform();
  e.theta = rng.uniform(0.0, kMaxAngle);
  e.phi = rng.uniform(0.0, kMaxAngle);
  e.delta = rng.uniform(0.0, kMaxAngle);
  e.length_scale = rng.uniform(kMinScale, kMaxScale);
  e.radius_scale = rng.uniform(kMinScale, kMaxScale);
  // Paired fins on the body are what most swimmers use first.
  e.reflect = rng.chance(from == 0 ? 0.5 : 0.25);
  e.terminal_only = rng.chance(0.15);
  return e;
}

std::vector<bool> reachable_nodes(const Genome& g) {
  std::vector<bool> r(g.nodes.size(), false);
  for (int i : bfs_order(g)) r[size_t(i)] = true;
  return r;
}

void remove_node(Genome& g, int k) {
  g.nodes.erase(g.nodes.begin() + k);
  std::erase_if(g.edges, [k](const EdgeGene& e) { return e.from == k || e.to == k; });
  for (EdgeGene& e : g.edges) {
    if (e.from > k) --e.from;
    if (e.to > k) --e.to;
  }
  if (g.root > k) --g.root;
}

void collect_unreachable(Genome& g) {
  const std::vector<int> order = bfs_order(g);
  if (order.empty()) return;
  std::vector<int> index(g.nodes.size(), -1);
  std::vector<NodeGene> nodes;
  nodes.reserve(order.size());
  for (int old : order) {
    index[size_t(old)] = int(nodes.size());
    nodes.push_back(g.nodes[size_t(old)]);
  }
  std::vector<EdgeGene> edges;
  for (const EdgeGene& e : g.edges) {
    if (e.from < 0 || e.from >= int(index.size()) || index[size_t(e.from)] < 0) continue;
    EdgeGene c = e;
    c.from = index[size_t(e.from)];
    c.to = index[size_t(e.to)];  // reachable: its source is
    edges.push_back(c);
  }
  g.nodes = std::move(nodes);
  g.edges = std::move(edges);
  g.root = 0;
}

void clamp_to_limits(Genome& g) {
  using namespace limits;
  g.period = clamp_real(g.period, kMinPeriod, kMaxPeriod);
  for (NodeGene& n : g.nodes) {
    n.length = clamp_real(n.length, kMinLength, kMaxLength);
    n.radius = clamp_real(n.radius, kMinRadius, kMaxRadius);
    if (!is_joint_type(n.joint)) n.joint = kJointKinds[0].type;
    for (double& r : n.joint_range) r = clamp_real(r, kMinJointRange, kMaxJointRange);
    n.recursion_limit = std::clamp(n.recursion_limit, kMinRecursion, kMaxRecursion);
    for (MotorProgram& m : n.motor) {
      m.curve.count = std::clamp(m.curve.count, kMinControlPoints, kMaxControlPoints);
      for (int j = 0; j < kMaxControlPoints; ++j) {
        double& p = m.curve.points[size_t(j)];
        p = j < m.curve.count ? clamp_real(p, -1.0, 1.0) : 0.0;
      }
      m.phase = wrap_phase(m.phase);
    }
    n.copy_phase = wrap_phase(n.copy_phase);
  }
  const int count = int(g.nodes.size());
  std::erase_if(g.edges,
                [count](const EdgeGene& e) { return e.from < 0 || e.from >= count || e.to < 0 || e.to >= count; });
  for (EdgeGene& e : g.edges) {
    e.attach = clamp_real(e.attach, 0.0, 1.0);
    e.theta = wrap_angle(e.theta);
    e.phi = wrap_angle(e.phi);
    e.delta = wrap_angle(e.delta);
    e.length_scale = clamp_real(e.length_scale, kMinScale, kMaxScale);
    e.radius_scale = clamp_real(e.radius_scale, kMinScale, kMaxScale);
  }
  if (g.root < 0 || g.root >= count) g.root = 0;
}

std::string repair_genome(Genome& g, Rng& rng) {
  using namespace limits;
  if (g.nodes.empty()) g.nodes.push_back(random_node(rng));
  clamp_to_limits(g);
  collect_unreachable(g);
  while (int(g.nodes.size()) > kMaxNodes) {
    // Trim what lies farthest from the body: the least established part of the design.
    std::vector<int> depth;
    bfs_order(g, &depth);
    int worst = 1;
    for (int i = 1; i < int(depth.size()); ++i)
      if (depth[size_t(i)] >= depth[size_t(worst)]) worst = i;
    remove_node(g, worst);
    collect_unreachable(g);
  }
  while (int(g.edges.size()) > kMaxEdges) {
    g.edges.erase(g.edges.begin() + rng.integer(0, int(g.edges.size()) - 1));
    collect_unreachable(g);
  }
  // Too small a body: give the root a reflected limb (two more links at once). The target
  // is a new node when there is room, so the rest of the design stays as it was.
  for (int tries = 0; tries < 4 && link_count(g) < kMinLinks; ++tries) {
    if (int(g.edges.size()) >= kMaxEdges) {
      g.edges.erase(g.edges.begin() + rng.integer(0, int(g.edges.size()) - 1));
      collect_unreachable(g);
      continue;
    }
    const int n = int(g.nodes.size());
    int target;
    if (n < kMaxNodes && (n == 1 || rng.chance(0.5))) {
      g.nodes.push_back(random_node(rng));
      target = n;
    } else {
      target = rng.integer(1, n - 1);
    }
    EdgeGene e = random_edge(rng, g.root, target);
    e.reflect = true;
    e.terminal_only = false;
    g.edges.push_back(e);
  }
  return validate_genome(g);
}

Genome first_valid_child(const Genome& a, const Genome& b, Rng& rng,
                         Genome (*one_try)(const Genome&, const Genome&, Rng&)) {
  if (a.nodes.empty() || b.nodes.empty()) {
    Genome c = a.nodes.empty() ? b : a;
    repair_genome(c, rng);
    return c;
  }
  for (int attempt = 0; attempt < 8; ++attempt) {
    Genome child = one_try(a, b, rng);
    if (repair_genome(child, rng).empty()) return child;
  }
  Genome c = a;
  repair_genome(c, rng);
  return c;
}

}  // namespace evo
