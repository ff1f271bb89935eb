#pragma once
// The genotype (Shim & Kim 2005, §3; Sims 1994, §3; docs/genome.md): a directed graph whose
// nodes describe capsules and whose edges say where and how a copy of the target node is
// attached to the source node. Expanded into a body tree by genome/expand.h. Plain data; every
// value lives inside the ranges of genome/limits.h (Table 1 of the paper, plus the choices
// documented there).
#include <array>
#include <cstdint>
#include <vector>

#include "sim/body_plan.h"
#include "sim/controller.h"

namespace evo {

struct NodeGene {
  double length = 0.5;                                     // cylinder length L, m
  double radius = 0.15;                                    // radius R, m
  JointType joint = JointType::Hinge;                      // joint to the parent copy
  std::array<double, kMaxJointDof> joint_range{0.6, 0.6};  // ± stop per degree of freedom, rad
  int recursion_limit = 1;                                 // how many copies of this node one chain may hold
  std::array<MotorProgram, kMaxJointDof> motor{};          // controller (and phase gene) per degree of freedom
  // The wave gene, periods in [0, 1): each further copy of this node along one chain runs its
  // motors this much later in the period (the k-th copy adds (k - 1) · copy_phase to their
  // phase genes), so a recursive tail can carry a travelling wave. Used only with phase
  // offsets; 0, a tail's copies in step, is what files without the field mean (docs/genome.md).
  double copy_phase = 0.0;
};

struct EdgeGene {
  int from = 0;                // source node (the parent)
  int to = 0;                  // target node (the child); from == to makes a recursion
  double attach = 1.0;         // where on the parent's axis the child's start goes, [0, 1]
  double theta = 0.0;          // rotation about the parent's z, rad
  double phi = 0.0;            // then about the (rotated) y, rad
  double delta = 0.0;          // then about the child's own z, rad
  double length_scale = 1.0;   // child's length multiplier
  double radius_scale = 1.0;   // child's radius multiplier
  bool reflect = false;        // also attach a mirror image (bilateral symmetry)
  bool terminal_only = false;  // followed only at the last copy of a recursion (Sims)
};

struct Genome {
  std::vector<NodeGene> nodes;  // nodes[root] is the torso's gene
  std::vector<EdgeGene> edges;
  int root = 0;
  double period = 0.8;         // controller period D shared by all joints, s
  bool phase_offsets = false;  // creature-level switch: false = paper-faithful synchrony
};

}  // namespace evo
