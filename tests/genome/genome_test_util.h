#pragma once
// Helpers shared by the genome tests: exact equality and small hand-made genomes.
#include <gtest/gtest.h>

#include "genome/genome.h"
#include "genome/limits.h"

namespace evo::test {

inline bool same_motor(const MotorProgram& a, const MotorProgram& b) {
  return a.curve.count == b.curve.count && a.curve.points == b.curve.points && a.phase == b.phase;
}

inline bool same_node(const NodeGene& a, const NodeGene& b) {
  return a.length == b.length && a.radius == b.radius && a.joint == b.joint && a.joint_range == b.joint_range &&
         a.recursion_limit == b.recursion_limit && same_motor(a.motor[0], b.motor[0]) &&
         same_motor(a.motor[1], b.motor[1]) && a.copy_phase == b.copy_phase;
}

inline bool same_edge(const EdgeGene& a, const EdgeGene& b) {
  return a.from == b.from && a.to == b.to && a.attach == b.attach && a.theta == b.theta && a.phi == b.phi &&
         a.delta == b.delta && a.length_scale == b.length_scale && a.radius_scale == b.radius_scale &&
         a.reflect == b.reflect && a.terminal_only == b.terminal_only;
}

// Bit-for-bit equality of every gene (doubles compared with ==).
inline bool same_genome(const Genome& a, const Genome& b) {
  if (a.root != b.root || a.period != b.period || a.phase_offsets != b.phase_offsets) return false;
  if (a.nodes.size() != b.nodes.size() || a.edges.size() != b.edges.size()) return false;
  for (size_t i = 0; i < a.nodes.size(); ++i)
    if (!same_node(a.nodes[i], b.nodes[i])) return false;
  for (size_t i = 0; i < a.edges.size(); ++i)
    if (!same_edge(a.edges[i], b.edges[i])) return false;
  return true;
}

inline NodeGene node(double length, double radius, int recursion_limit = 1, JointType joint = JointType::Hinge) {
  NodeGene n;
  n.length = length;
  n.radius = radius;
  n.recursion_limit = recursion_limit;
  n.joint = joint;
  n.joint_range = {0.7, 0.4};
  n.motor[0].curve.count = 3;
  n.motor[0].curve.points = {1.0, -0.5, -0.5, 0.0, 0.0, 0.0};
  n.motor[1].curve.count = 2;
  n.motor[1].curve.points = {0.25, -0.25, 0.0, 0.0, 0.0, 0.0};
  n.motor[1].phase = 0.25;
  return n;
}

inline EdgeGene edge(int from, int to, double attach = 1.0, double theta = 0.0, double phi = 0.0, double delta = 0.0) {
  EdgeGene e;
  e.from = from;
  e.to = to;
  e.attach = attach;
  e.theta = theta;
  e.phi = phi;
  e.delta = delta;
  return e;
}

}  // namespace evo::test
