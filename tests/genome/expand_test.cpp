// Golden tests of genome expansion (Shim & Kim 2005, §3, Fig. 3; docs/genome.md): poses worked
// out by hand.
#include "genome/expand.h"

#include <gtest/gtest.h>
#include <cmath>

#include "assets.h"
#include "genome/operators.h"
#include "genome_test_util.h"
#include "sim/sim_fixtures.h"

namespace evo {
namespace {

using test::edge;
using test::node;
constexpr double kHalfPi = limits::kPi / 2.0;
constexpr double kTol = 1e-12;

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, const char* what) {
  EXPECT_NEAR(got.x, want.x, kTol) << what;
  EXPECT_NEAR(got.y, want.y, kTol) << what;
  EXPECT_NEAR(got.z, want.z, kTol) << what;
}

// Columns of a part's rotation are its x, y, z axes in the world.
void expect_axes(const PartPlan& p, const glm::dvec3& x, const glm::dvec3& y, const glm::dvec3& z) {
  expect_vec(p.rotation[0], x, "x axis");
  expect_vec(p.rotation[1], y, "y axis");
  expect_vec(p.rotation[2], z, "z axis");
}

Genome two_nodes(const EdgeGene& e, double l0 = 0.6, double l1 = 0.4) {
  Genome g;
  g.nodes = {node(l0, 0.2), node(l1, 0.15)};
  g.edges = {e};
  return g;
}

TEST(Expand, RootLiesAlongWorldZCentredOnTheOrigin) {
  const BodyPlan p = expand(two_nodes(edge(0, 1)));
  ASSERT_EQ(p.parts.size(), 2u);
  expect_vec(p.parts[0].start, {0, 0, -0.3}, "root start");
  expect_vec(p.parts[0].end(), {0, 0, 0.3}, "root end");
  expect_axes(p.parts[0], {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_EQ(p.parts[0].parent, -1);
}

TEST(Expand, AttachPlacesTheChildsStartOnTheParentsAxis) {
  for (const double attach : {0.0, 0.25, 1.0}) {
    const BodyPlan p = expand(two_nodes(edge(0, 1, attach)));
    ASSERT_EQ(p.parts.size(), 2u);
    // start = root start + attach * L0 along z: -0.3 + 0.6 attach.
    expect_vec(p.parts[1].start, {0, 0, -0.3 + 0.6 * attach}, "child start");
    expect_axes(p.parts[1], {1, 0, 0}, {0, 1, 0}, {0, 0, 1});  // all angles 0: the parent's frame
    EXPECT_EQ(p.parts[1].parent, 0);
    EXPECT_EQ(p.parts[1].depth, 1);
    EXPECT_EQ(p.parts[1].genome_node, 1);
    EXPECT_DOUBLE_EQ(p.parts[1].length, 0.4);
    EXPECT_DOUBLE_EQ(p.parts[1].radius, 0.15);
  }
}

TEST(Expand, ThetaTurnsAboutTheParentsZ) {
  // Rz(π/2): x -> y, y -> -x, z stays; the child keeps pointing along the parent.
  const BodyPlan p = expand(two_nodes(edge(0, 1, 1.0, kHalfPi, 0, 0)));
  expect_axes(p.parts[1], {0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
  expect_vec(p.parts[1].end(), {0, 0, 0.7}, "end");
}

TEST(Expand, PhiTurnsAboutY) {
  // Ry(π/2): z -> x, x -> -z. The child sticks out sideways along +x from the root's end.
  const BodyPlan p = expand(two_nodes(edge(0, 1, 1.0, 0, kHalfPi, 0)));
  expect_axes(p.parts[1], {0, 0, -1}, {0, 1, 0}, {1, 0, 0});
  expect_vec(p.parts[1].start, {0, 0, 0.3}, "start");
  expect_vec(p.parts[1].end(), {0.4, 0, 0.3}, "end");
}

TEST(Expand, ThetaPhiDeltaComposeAsZYZ) {
  // R = Rz(π/2) Ry(π/2) Rz(π/2): x = Rz Ry (0,1,0) = (-1,0,0); y = Rz Ry (-1,0,0) = (0,0,1);
  // z = Rz Ry (0,0,1) = Rz (1,0,0) = (0,1,0).
  const BodyPlan p = expand(two_nodes(edge(0, 1, 0.5, kHalfPi, kHalfPi, kHalfPi)));
  expect_axes(p.parts[1], {-1, 0, 0}, {0, 0, 1}, {0, 1, 0});
  expect_vec(p.parts[1].start, {0, 0, 0}, "start");
  expect_vec(p.parts[1].end(), {0, 0.4, 0}, "end");
}

TEST(Expand, PoseComposesDownAChain) {
  // 0 -> 1 -> 2, each turned by φ = π/2 at the parent's end. Part 1 runs along +x from
  // (0,0,0.3); part 2 is turned once more about y: its z is part 1's x, i.e. -z (world).
  Genome g;
  g.nodes = {node(0.6, 0.2), node(0.4, 0.15), node(0.5, 0.1)};
  g.edges = {edge(0, 1, 1.0, 0, kHalfPi, 0), edge(1, 2, 1.0, 0, kHalfPi, 0)};
  const BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), 3u);
  expect_vec(p.parts[2].start, {0.4, 0, 0.3}, "part 2 start");
  expect_axes(p.parts[2], {-1, 0, 0}, {0, 1, 0}, {0, 0, -1});
  expect_vec(p.parts[2].end(), {0.4, 0, -0.2}, "part 2 end");
  EXPECT_EQ(p.parts[2].parent, 1);
  EXPECT_EQ(p.parts[2].depth, 2);
}

TEST(Expand, ReflectionMirrorsTheLimbAcrossTheParentsXZPlane) {
  // The fish of assets/creatures: a body and one reflected fin.
  Genome g;
  g.nodes = {node(0.7, 0.12), node(0.6, 0.1)};
  EdgeGene e = edge(0, 1, 0.3, kHalfPi, kHalfPi, kHalfPi);
  e.reflect = true;
  g.edges = {e};
  g.period = 0.5;
  const BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), 3u);
  const PartPlan& fin = p.parts[1];
  const PartPlan& mirror = p.parts[2];
  // Both start at the attach point, 0.3 of the way along the 0.7 m body from z = -0.35.
  expect_vec(fin.start, {0, 0, -0.14}, "fin start");
  expect_vec(mirror.start, {0, 0, -0.14}, "mirror start");
  // The fin points along +y (see ZYZ above); the mirror, M R M with M = diag(1,-1,1), keeps x,
  // flips the direction of z, and its y is -M R e_y so the frame stays right-handed.
  expect_axes(fin, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0});
  expect_axes(mirror, {-1, 0, 0}, {0, 0, -1}, {0, -1, 0});
  expect_vec(mirror.end(), {0, -0.6, -0.14}, "mirror end");
  EXPECT_EQ(fin.mirror_sign, 1.0);
  EXPECT_EQ(mirror.mirror_sign, -1.0);
  EXPECT_EQ(mirror.genome_node, 1);
  EXPECT_EQ(mirror.parent, 0);
  // Fin tip to fin tip, 1.2 m, plus both radii.
  EXPECT_NEAR(body_length(p), 1.4, 1e-12);
  EXPECT_EQ(p.dof(), 2);
  // Expansion applies the strength rule of sim/body_plan.h; mirrored limbs are as strong.
  BodyPlan again = p;
  assign_motor_strength(again);
  EXPECT_GT(fin.max_torque, 0.0);
  EXPECT_EQ(fin.max_torque, again.parts[1].max_torque);
  EXPECT_EQ(mirror.max_torque, fin.max_torque);
}

TEST(Expand, AReflectedSubtreeIsTheMirrorImageOfTheOriginal) {
  // Arbitrary angles, two levels below a reflected edge: each part of the mirrored subtree is
  // the original's image under y -> -y (the root's frame is the world's), and a reflected
  // edge inside the mirrored subtree flips the mirror sign back.
  Genome g;
  g.nodes = {node(0.8, 0.2), node(0.5, 0.15), node(0.4, 0.1)};
  EdgeGene a = edge(0, 1, 0.37, 0.4, 1.1, 2.3);
  a.reflect = true;
  EdgeGene b = edge(1, 2, 0.81, 2.9, 0.7, 5.1);
  b.reflect = true;
  g.edges = {a, b};
  const BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), 7u);
  // Breadth first: 0 root; 1 = A, 2 = A'; 3, 4 = A's children (B, B'); 5, 6 = A''s.
  const glm::dvec3 flip(1, -1, 1);
  const std::pair<int, int> pairs[] = {{1, 2}, {3, 5}, {4, 6}};
  for (const auto& [o, m] : pairs) {
    expect_vec(p.parts[size_t(m)].start, p.parts[size_t(o)].start * flip, "mirrored start");
    expect_vec(p.parts[size_t(m)].end(), p.parts[size_t(o)].end() * flip, "mirrored end");
    EXPECT_EQ(p.parts[size_t(m)].mirror_sign, -p.parts[size_t(o)].mirror_sign);
  }
  EXPECT_EQ(p.parts[3].parent, 1);
  EXPECT_EQ(p.parts[5].parent, 2);
  EXPECT_EQ(p.parts[3].mirror_sign, 1.0);
  EXPECT_EQ(p.parts[4].mirror_sign, -1.0);
  EXPECT_EQ(p.parts[5].mirror_sign, -1.0);
  EXPECT_EQ(p.parts[6].mirror_sign, 1.0);  // mirrored twice
  for (const PartPlan& part : p.parts) EXPECT_NEAR(glm::determinant(part.rotation), 1.0, 1e-12);
}

// Node 1 copies itself along a self-edge, three copies at most, each 0.8 as long and 0.9 as
// thick as the one before (Sims' segmented tail).
Genome tail(bool with_fin, bool terminal_only) {
  Genome g;
  g.nodes = {node(0.6, 0.25), node(0.5, 0.2, 3)};
  EdgeGene self = edge(1, 1);
  self.length_scale = 0.8;
  self.radius_scale = 0.9;
  g.edges = {edge(0, 1), self};
  if (with_fin) {
    g.nodes.push_back(node(0.3, 0.1));
    EdgeGene fin = edge(1, 2, 0.5, 0, kHalfPi, 0);
    fin.terminal_only = terminal_only;
    g.edges.push_back(fin);
  }
  return g;
}

TEST(Expand, RecursionLimitCountsCopiesAndScalesMultiply) {
  const BodyPlan p = expand(tail(false, false));
  ASSERT_EQ(p.parts.size(), 4u);  // the root and three copies of node 1
  const double lengths[] = {0.6, 0.5, 0.4, 0.32};
  const double radii[] = {0.25, 0.2, 0.18, 0.162};
  double z = 0.3;  // each copy starts at its parent's end
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.parts[size_t(i)].length, lengths[i], 1e-12) << i;
    EXPECT_NEAR(p.parts[size_t(i)].radius, radii[i], 1e-12) << i;
    EXPECT_EQ(p.parts[size_t(i)].parent, i - 1);
    if (i > 0) {
      expect_vec(p.parts[size_t(i)].start, {0, 0, z}, "copy start");
      z += lengths[i];
    }
  }
  Genome shorter = tail(false, false);
  shorter.nodes[1].recursion_limit = 1;
  EXPECT_EQ(expand(shorter).parts.size(), 2u);
}

// The wave gene: copy k of a recursive node (k = 1 the first) runs (k - 1) copy_phase later.
TEST(Expand, TheWaveGeneDelaysEachFurtherCopyOfARecursiveNode) {
  Genome g = tail(false, false);
  g.phase_offsets = true;
  g.nodes[1].copy_phase = 0.3;
  BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), 4u);
  const double dof0[] = {0.0, 0.3, 0.6}, dof1[] = {0.25, 0.55, 0.85};  // node() sets phases 0 and 0.25
  for (int i = 1; i < 4; ++i) {
    EXPECT_NEAR(p.parts[size_t(i)].motor[0].phase, dof0[i - 1], 1e-12) << i;
    EXPECT_NEAR(p.parts[size_t(i)].motor[1].phase, dof1[i - 1], 1e-12) << i;
  }
  g.nodes[1].copy_phase = 0.7;  // wraps: 0, 0.7, 1.4 -> 0.4
  p = expand(g);
  EXPECT_NEAR(p.parts[3].motor[0].phase, 0.4, 1e-12);
  EXPECT_NEAR(p.parts[3].motor[1].phase, 0.65, 1e-12);
  // Without phase offsets the gene is silent: every copy keeps its node's phases.
  g.phase_offsets = false;
  p = expand(g);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(p.parts[size_t(i)].motor[1].phase, 0.25) << i;
}

TEST(Expand, TerminalOnlyEdgesAreFollowedAtTheLastCopyOnly) {
  // Breadth first: root 0, copies 1-3 of node 1; the fin hangs on copy 3 only.
  const BodyPlan terminal = expand(tail(true, true));
  ASSERT_EQ(terminal.parts.size(), 5u);
  EXPECT_EQ(terminal.parts[4].genome_node, 2);
  EXPECT_EQ(terminal.parts[4].parent, 3);
  // The fin sits half-way along copy 3 (start 1.2, length 0.32) and points along +x. The
  // tail's scales reach it too: 0.3 m x 0.64 = 0.192 m, clamped to 0.2 m.
  expect_vec(terminal.parts[4].start, {0, 0, 1.2 + 0.16}, "fin start");
  EXPECT_DOUBLE_EQ(terminal.parts[4].length, limits::kMinLength);
  expect_vec(terminal.parts[4].end(), {0.2, 0, 1.36}, "fin end");

  // Without the flag every copy gets a fin: 1 + 3 + 3 parts, in breadth-first order
  // root, c1, c2, fin(c1), c3, fin(c2), fin(c3).
  const BodyPlan every = expand(tail(true, false));
  ASSERT_EQ(every.parts.size(), 7u);
  const int node_of[] = {0, 1, 1, 2, 1, 2, 2};
  const int parent_of[] = {-1, 0, 1, 1, 2, 2, 4};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(every.parts[size_t(i)].genome_node, node_of[i]) << i;
    EXPECT_EQ(every.parts[size_t(i)].parent, parent_of[i]) << i;
  }
}

TEST(Expand, ACycleStopsAtTheRecursionLimits) {
  // 0 -> 1 -> 0: the root may appear twice, node 1 once; the second root copy gets no node 1.
  Genome g;
  g.nodes = {node(0.6, 0.2, 2), node(0.4, 0.15, 1)};
  g.edges = {edge(0, 1), edge(1, 0)};
  const BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), 3u);
  EXPECT_EQ(p.parts[2].genome_node, 0);
  EXPECT_EQ(p.parts[2].parent, 1);
  g.nodes[0].recursion_limit = 1;
  EXPECT_EQ(expand(g).parts.size(), 2u);
}

TEST(Expand, SizesAreClampedToTable1ButScalesKeepAccumulating) {
  // Growing tail: length 0.8, 1.2 -> 1.0, 1.8 -> 1.0; radius 0.3, 0.45 -> 0.4.
  Genome g;
  g.nodes = {node(0.5, 0.2), node(0.8, 0.3, 3)};
  EdgeGene grow = edge(1, 1);
  grow.length_scale = 1.5;
  grow.radius_scale = 1.5;
  g.edges = {edge(0, 1), grow};
  BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), 4u);
  EXPECT_DOUBLE_EQ(p.parts[1].length, 0.8);
  EXPECT_DOUBLE_EQ(p.parts[2].length, limits::kMaxLength);
  EXPECT_DOUBLE_EQ(p.parts[3].length, limits::kMaxLength);
  EXPECT_DOUBLE_EQ(p.parts[2].radius, limits::kMaxRadius);

  // Shrinking: 0.3 m and 0.15 m halve to 0.15 -> 0.2 (floor) and 0.075 -> 0.1 (floor), then
  // keep halving below the floors (0.075 and 0.0375): a clamp, not a reset of the scale.
  g.nodes[1] = node(0.3, 0.15, 3);
  g.edges[1].length_scale = 0.5;
  g.edges[1].radius_scale = 0.5;
  g.edges.push_back(edge(1, 0));  // never followed: the root's limit is 1
  p = expand(g);
  ASSERT_EQ(p.parts.size(), 4u);
  EXPECT_DOUBLE_EQ(p.parts[1].length, 0.3);
  EXPECT_DOUBLE_EQ(p.parts[2].length, limits::kMinLength);
  EXPECT_DOUBLE_EQ(p.parts[3].length, limits::kMinLength);
  EXPECT_DOUBLE_EQ(p.parts[2].radius, limits::kMinRadius);
}

TEST(Expand, StopsAtTenLinksBreadthFirst) {
  // Two reflected edges to a node that repeats four times: 1 + 4 chains x 4 = 17 parts
  // wanted; breadth first keeps the root, the four first copies, the four second copies and
  // one third copy.
  Genome g;
  g.nodes = {node(0.6, 0.3), node(0.3, 0.1, 4)};
  EdgeGene left = edge(0, 1, 0.2, 0, kHalfPi, 0);
  left.reflect = true;
  EdgeGene right = edge(0, 1, 0.8, 0, kHalfPi, 0);
  right.reflect = true;
  g.edges = {left, right, edge(1, 1)};
  const BodyPlan p = expand(g);
  ASSERT_EQ(p.parts.size(), size_t(limits::kMaxLinks));
  const int depth_of[] = {0, 1, 1, 1, 1, 2, 2, 2, 2, 3};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(p.parts[size_t(i)].depth, depth_of[i]) << i;
  EXPECT_EQ(validate_genome(g), "");  // a capped body is a valid body
  EXPECT_EQ(p.dof(), 9);
}

TEST(Expand, CopiesJointsMotorsAndRanges) {
  Genome g = two_nodes(edge(0, 1));
  g.nodes[1].joint = JointType::Universal;
  g.period = 1.1;
  g.phase_offsets = true;
  const BodyPlan p = expand(g);
  EXPECT_EQ(p.parts[1].joint, JointType::Universal);
  EXPECT_EQ(p.parts[1].range, g.nodes[1].joint_range);
  EXPECT_EQ(p.parts[1].motor[0].curve.count, 3);
  EXPECT_EQ(p.parts[1].motor[0].curve.points, g.nodes[1].motor[0].curve.points);
  EXPECT_EQ(p.parts[1].motor[1].phase, 0.25);
  EXPECT_EQ(p.period, 1.1);
  EXPECT_TRUE(p.phase_offsets);
  EXPECT_EQ(p.dof(), 2);
}

// The sim tests' fish (tests/sim/sim_fixtures.h, a BodyPlan: they link no genome) is the bundled
// fish's body, part for part, to the bit: one fish, spelled twice.
TEST(Expand, TheBundledFishIsTheSimTestsFish) {
  const BodyPlan file = expand(test::fish_creature().genome), spelled = test_fish();
  ASSERT_EQ(file.parts.size(), spelled.parts.size());
  EXPECT_EQ(file.period, spelled.period);
  EXPECT_EQ(file.phase_offsets, spelled.phase_offsets);
  for (size_t i = 0; i < file.parts.size(); ++i) {
    const PartPlan &a = file.parts[i], &b = spelled.parts[i];
    EXPECT_EQ(a.parent, b.parent) << i;
    EXPECT_EQ(a.depth, b.depth) << i;
    EXPECT_EQ(a.length, b.length) << i;
    EXPECT_EQ(a.radius, b.radius) << i;
    EXPECT_EQ(a.start, b.start) << i;
    EXPECT_EQ(a.rotation, b.rotation) << i;
    EXPECT_EQ(a.mirror_sign, b.mirror_sign) << i;
    EXPECT_EQ(a.max_torque, b.max_torque) << i;
    if (i == 0) continue;  // the root has no joint
    EXPECT_EQ(a.joint, b.joint) << i;
    for (int k = 0; k < dof_count(a.joint); ++k) {
      EXPECT_EQ(a.range[size_t(k)], b.range[size_t(k)]) << i;
      EXPECT_EQ(a.motor[size_t(k)].curve.count, b.motor[size_t(k)].curve.count) << i;
      EXPECT_EQ(a.motor[size_t(k)].curve.points, b.motor[size_t(k)].curve.points) << i;
      EXPECT_EQ(a.motor[size_t(k)].phase, b.motor[size_t(k)].phase) << i;
    }
  }
}

}  // namespace
}  // namespace evo
