#include "genome/expand.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <glm/gtc/matrix_transform.hpp>

#include "genome/genome_edit.h"
#include "genome/limits.h"

namespace evo {

namespace {

glm::dmat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
}
glm::dmat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(glm::dvec3(c, 0, -s), glm::dvec3(0, 1, 0), glm::dvec3(s, 0, c));
}

// Reflection across the local xz-plane, as a conjugation: M R M with M = diag(1, -1, 1)
// keeps R a proper rotation while mirroring the child it places.
glm::dmat3 mirrored(const glm::dmat3& r) {
  const glm::dmat3 m(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  return m * r * m;
}

struct Pending {
  int node;
  int parent_part;
  const EdgeGene* edge;
  std::vector<int> counts;  // copies of each node on the path from the root, this one included
  double length_scale;
  double radius_scale;
  bool mirror;
};

}  // namespace

BodyPlan expand(const Genome& g) {
  using namespace limits;
  BodyPlan plan;
  plan.period = g.period;
  plan.phase_offsets = g.phase_offsets;
  if (g.nodes.empty() || g.root < 0 || g.root >= int(g.nodes.size())) return plan;

  std::deque<Pending> queue;
  queue.push_back({g.root, -1, nullptr, std::vector<int>(g.nodes.size(), 0), 1.0, 1.0, false});
  queue.front().counts[size_t(g.root)] = 1;

  while (!queue.empty() && int(plan.parts.size()) < kMaxLinks) {
    Pending cur = std::move(queue.front());
    queue.pop_front();
    const NodeGene& n = g.nodes[size_t(cur.node)];

    PartPlan p;
    p.parent = cur.parent_part;
    p.genome_node = cur.node;
    p.length = std::clamp(n.length * cur.length_scale, kMinLength, kMaxLength);
    p.radius = std::clamp(n.radius * cur.radius_scale, kMinRadius, kMaxRadius);
    p.joint = n.joint;
    p.range = n.joint_range;
    p.motor = n.motor;
    // The wave gene: the k-th copy of a node along its chain runs (k - 1) · copy_phase later.
    if (g.phase_offsets && n.copy_phase != 0.0)
      for (MotorProgram& m : p.motor) m.phase = wrap_phase(m.phase + (cur.counts[size_t(cur.node)] - 1) * n.copy_phase);
    p.mirror_sign = cur.mirror ? -1.0 : 1.0;
    if (cur.parent_part < 0) {
      // The root lies along world z, centred on the origin.
      p.rotation = glm::dmat3(1.0);
      p.start = glm::dvec3(0.0, 0.0, -0.5 * p.length);
    } else {
      const PartPlan& parent = plan.parts[size_t(cur.parent_part)];
      const EdgeGene& e = *cur.edge;
      glm::dmat3 rel = rot_z(e.theta) * rot_y(e.phi) * rot_z(e.delta);
      if (cur.mirror) rel = mirrored(rel);
      p.rotation = parent.rotation * rel;
      p.start = parent.start + parent.rotation[2] * (e.attach * parent.length);
      p.depth = parent.depth + 1;
    }
    const int index = int(plan.parts.size());
    plan.parts.push_back(p);

    const bool at_last_copy = cur.counts[size_t(cur.node)] >= n.recursion_limit;
    for (const EdgeGene& e : g.edges) {
      if (e.from != cur.node || e.to < 0 || e.to >= int(g.nodes.size())) continue;
      if (e.terminal_only && !at_last_copy) continue;
      if (cur.counts[size_t(e.to)] >= g.nodes[size_t(e.to)].recursion_limit) continue;
      Pending next{
          e.to,      index, &e, cur.counts, cur.length_scale * e.length_scale, cur.radius_scale * e.radius_scale,
          cur.mirror};
      next.counts[size_t(e.to)] += 1;
      queue.push_back(next);
      if (e.reflect) {
        next.mirror = !cur.mirror;
        queue.push_back(std::move(next));
      }
    }
  }
  assign_motor_strength(plan);
  return plan;
}

}  // namespace evo
