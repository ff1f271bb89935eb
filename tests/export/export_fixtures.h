#pragma once
// A hand-made finned body for the export tests: branches, a reflected pair and a recursed node,
// which the fish (tests/assets.h, a chain of three) lacks and a rig and its skin must handle.
#include <string>

#include "brain/network.h"
#include "genome/creature.h"
#include "genome/expand.h"
#include "genome/genome.h"
#include "genome/limits.h"

namespace evo::test {

// Torso, a two-segment tapering tail (one node, recursion 2) beating side to side, and a
// mirrored pair of pectoral fins rowing: 5 parts, hinges only.
inline Genome finned_genome() {
  Genome g;
  g.period = 0.6;
  g.phase_offsets = true;
  NodeGene torso;
  torso.length = 0.6;
  torso.radius = 0.16;
  NodeGene tail;
  tail.length = 0.4;
  tail.radius = 0.12;
  tail.joint_range = {0.7, 0.7};
  tail.recursion_limit = 2;
  tail.motor[0].curve.count = 2;
  tail.motor[0].curve.points[0] = 1.0;
  tail.motor[0].curve.points[1] = -1.0;
  tail.motor[0].phase = 0.25;
  NodeGene fin;
  fin.length = 0.35;
  fin.radius = 0.1;
  fin.joint_range = {0.6, 0.6};
  fin.motor[0].curve.count = 3;
  fin.motor[0].curve.points[0] = 1.0;
  fin.motor[0].curve.points[1] = -0.5;
  fin.motor[0].curve.points[2] = -0.5;
  g.nodes = {torso, tail, fin};
  EdgeGene to_tail;
  to_tail.from = 0;
  to_tail.to = 1;
  to_tail.attach = 1.0;
  EdgeGene tail_tail = to_tail;
  tail_tail.from = 1;
  tail_tail.length_scale = 0.8;
  tail_tail.radius_scale = 0.85;
  EdgeGene to_fin;
  to_fin.from = 0;
  to_fin.to = 2;
  to_fin.attach = 0.3;
  to_fin.phi = 0.5 * limits::kPi;
  to_fin.theta = 0.5 * limits::kPi;
  to_fin.reflect = true;
  g.edges = {to_tail, tail_tail, to_fin};
  return g;
}

inline Creature finned_creature() {
  Creature c;
  c.name = "finned";
  c.genome = finned_genome();
  return c;
}

// The finned body with an all-zero brain: it drives exactly the stage-1 gait (brain/network.h).
inline Creature finned_with_brain() {
  Creature c = finned_creature();
  BrainRecord b;
  b.name = "follow";
  b.hidden = 4;
  b.weights.assign(NetworkShape{expand(c.genome).dof(), b.hidden}.weight_count(), 0.0);
  b.trained_on = "none (all-zero weights)";
  c.brains.push_back(b);
  return c;
}

}  // namespace evo::test
