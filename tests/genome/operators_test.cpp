// Variation operators: unit behaviour, and a property test (thousands of random
// genomes and operator chains: valid genomes, 3-10 link bodies inside the ranges, that build
// in ODE and swim 2 s without blowing up).
#include "genome/operators.h"

#include <gtest/gtest.h>
#include <chrono>
#include <cstdio>
#include <set>

#include "genome/expand.h"
#include "genome/genome_edit.h"
#include "genome_test_util.h"
#include "sim/swimmer.h"

namespace evo {
namespace {

using test::edge;
using test::node;
using test::same_genome;
using test::same_node;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 2;  // ASan+UBSan run 3-5x slower (ODE itself is not instrumented)
#else
constexpr int kScale = 1;
#endif

// Everything "valid" promises, checked independently of validate_genome.
void expect_valid_body(const Genome& g, const std::string& what) {
  ASSERT_EQ(validate_genome(g), "") << what;
  const BodyPlan p = expand(g);
  ASSERT_GE(int(p.parts.size()), limits::kMinLinks) << what;
  ASSERT_LE(int(p.parts.size()), limits::kMaxLinks) << what;
  ASSERT_EQ(validate_plan(p), "") << what;
  for (const PartPlan& part : p.parts) {
    ASSERT_GE(part.length, limits::kMinLength) << what;
    ASSERT_LE(part.length, limits::kMaxLength) << what;
    ASSERT_GE(part.radius, limits::kMinRadius) << what;
    ASSERT_LE(part.radius, limits::kMaxRadius) << what;
  }
  for (const NodeGene& n : g.nodes)
    for (const MotorProgram& m : n.motor) {
      ASSERT_GE(m.curve.count, 2) << what;
      ASSERT_LE(m.curve.count, 6) << what;
      for (int j = m.curve.count; j < kMaxControlPoints; ++j) ASSERT_EQ(m.curve.points[size_t(j)], 0.0) << what;
    }
  ASSERT_GE(g.period, 0.3) << what;
  ASSERT_LE(g.period, 1.2) << what;
  ASSERT_LE(int(g.nodes.size()), limits::kMaxNodes) << what;
  ASSERT_LE(int(g.edges.size()), limits::kMaxEdges) << what;
}

TEST(ValidateGenome, NamesTheFieldAndTheRange) {
  Genome g;
  g.nodes = {node(0.6, 0.2), node(0.4, 0.15), node(0.3, 0.9)};
  EdgeGene fins = edge(0, 1, 0.5, 0, 1.5, 0);
  fins.reflect = true;
  g.edges = {fins, edge(1, 2)};
  EXPECT_EQ(validate_genome(g), "nodes[2].radius: 0.9 is outside [0.1, 0.4]");
  g.nodes[2].radius = 0.2;
  EXPECT_EQ(validate_genome(g), "");
  g.edges[1].theta = 7.0;
  EXPECT_EQ(validate_genome(g), "edges[1].theta: 7 is outside [0, 6.283185307179586]");
  g.edges[1].theta = std::nan("");
  EXPECT_EQ(validate_genome(g), "edges[1].theta: nan is outside [0, 6.283185307179586]");
  g.edges[1].theta = 0.0;
  g.nodes[1].motor[0].phase = 1.0;  // phases are [0, 1): 1 is 0 again
  EXPECT_EQ(validate_genome(g), "nodes[1].motors[0].phase: 1 is outside [0, 1)");
  g.nodes[1].motor[0].phase = 0.0;
  g.edges[1].to = 3;
  EXPECT_EQ(validate_genome(g), "edges[1].to: 3 is outside [0, 2]");
  g.edges[1].to = 1;
  EXPECT_EQ(validate_genome(g), "nodes[2]: not reachable from the root");
  g.edges.pop_back();
  g.nodes.pop_back();
  g.edges[0].reflect = false;
  EXPECT_EQ(validate_genome(g), "edges: the genome expands to 2 links, need at least 3");
  g.nodes[1].recursion_limit = 9;
  EXPECT_EQ(validate_genome(g), "nodes[1].recursion_limit: 9 is outside [1, 4]");
}

TEST(CollectUnreachable, DropsOrphansRenumbersBreadthFirstAndKeepsTheBody) {
  // Root is node 2; node 0 hangs on node 3; node 1 is an orphan with an edge of its own.
  Genome g;
  g.nodes = {node(0.3, 0.1), node(0.9, 0.4), node(0.6, 0.2), node(0.5, 0.15)};
  EdgeGene fins = edge(2, 3, 0.5, 0, 1.5, 0);
  fins.reflect = true;
  g.edges = {edge(1, 0), fins, edge(3, 0)};
  g.root = 2;
  const BodyPlan before = expand(g);
  collect_unreachable(g);
  ASSERT_EQ(g.nodes.size(), 3u);
  EXPECT_EQ(g.root, 0);
  EXPECT_EQ(g.nodes[0].length, 0.6);  // old 2
  EXPECT_EQ(g.nodes[1].length, 0.5);  // old 3
  EXPECT_EQ(g.nodes[2].length, 0.3);  // old 0
  ASSERT_EQ(g.edges.size(), 2u);
  EXPECT_EQ(g.edges[0].from, 0);
  EXPECT_EQ(g.edges[0].to, 1);
  EXPECT_EQ(g.edges[1].from, 1);
  EXPECT_EQ(g.edges[1].to, 2);
  const BodyPlan after = expand(g);
  ASSERT_EQ(after.parts.size(), before.parts.size());
  for (size_t i = 0; i < after.parts.size(); ++i) {
    EXPECT_EQ(after.parts[i].start, before.parts[i].start);
    EXPECT_EQ(after.parts[i].length, before.parts[i].length);
  }
}

TEST(RepairGenome, MakesAnythingValid) {
  Rng rng(5);
  Genome g;
  g.nodes = {node(7.0, -1.0), node(std::nan(""), 0.2)};
  g.nodes[0].recursion_limit = 100;
  g.nodes[1].motor[0].curve.count = 9;
  g.nodes[1].motor[1].phase = -0.25;
  g.edges = {edge(0, 1, 3.0, -1.0, 20.0, 0), edge(0, 7)};
  g.period = 0.0;
  EXPECT_EQ(repair_genome(g, rng), "");
  EXPECT_EQ(g.nodes[0].length, limits::kMaxLength);
  EXPECT_EQ(g.nodes[0].radius, limits::kMinRadius);
  EXPECT_EQ(g.nodes[0].recursion_limit, limits::kMaxRecursion);
  EXPECT_EQ(g.nodes[1].length, 0.6);  // NaN goes to the middle of [0.2, 1]
  EXPECT_EQ(g.nodes[1].motor[0].curve.count, 6);
  EXPECT_EQ(g.nodes[1].motor[1].phase, 0.75);
  EXPECT_EQ(g.period, limits::kMinPeriod);
  EXPECT_NEAR(g.edges[0].theta, limits::kMaxAngle - 1.0, 1e-12);
  EXPECT_NEAR(g.edges[0].phi, 20.0 - 3.0 * limits::kMaxAngle, 1e-12);
  EXPECT_GE(expand(g).parts.size(), 3u);  // a reflected limb was added
}

TEST(RandomGenome, ValidDeterministicAndVaried) {
  const int n = 3000 / kScale;
  std::set<int> link_counts;
  int reflected = 0, universal = 0, recursive = 0;
  for (int seed = 0; seed < n; ++seed) {
    Rng rng(stream_seed(11, uint64_t(seed)));
    const bool phase = seed % 2 == 1;
    const Genome g = random_genome(rng, phase);
    expect_valid_body(g, "seed " + std::to_string(seed));
    ASSERT_EQ(g.phase_offsets, phase);
    link_counts.insert(int(expand(g).parts.size()));
    bool any_reflect = false, any_self = false;
    for (const EdgeGene& e : g.edges) {
      any_reflect = any_reflect || e.reflect;
      any_self = any_self || (e.from == e.to && g.nodes[size_t(e.from)].recursion_limit > 1);
    }
    reflected += any_reflect;
    recursive += any_self;
    universal += g.nodes.size() > 1 && g.nodes[1].joint == JointType::Universal;
    Rng again(stream_seed(11, uint64_t(seed)));
    ASSERT_TRUE(same_genome(g, random_genome(again, phase)));
  }
  // Every body size occurs, and the choices are mixed rather than stuck.
  EXPECT_EQ(link_counts.size(), 8u);
  EXPECT_GT(reflected, n / 2);
  EXPECT_GT(recursive, n / 20);
  EXPECT_GT(universal, n / 3);
  EXPECT_LT(universal, 2 * n / 3);
  Rng rng(1);
  EXPECT_FALSE(random_genome(rng).phase_offsets);
}

TEST(Mutate, AlwaysChangesSomethingKeepsTheSwitchAndStaysValid) {
  int structural = 0;
  for (int seed = 0; seed < 1000 / kScale; ++seed) {
    Rng rng(stream_seed(12, uint64_t(seed)));
    const Genome parent = random_genome(rng, seed % 2 == 0);
    Genome child = parent;
    mutate(child, rng);
    expect_valid_body(child, "seed " + std::to_string(seed));
    EXPECT_FALSE(same_genome(child, parent)) << seed;
    EXPECT_EQ(child.phase_offsets, parent.phase_offsets);
    structural += child.nodes.size() != parent.nodes.size() || child.edges.size() != parent.edges.size();
  }
  // About a quarter of mutations change the graph (five 5% structural moves), not all.
  EXPECT_GT(structural, 100 / kScale);
  EXPECT_LT(structural, 500 / kScale);
}

// Number of scalar genes that differ (the graphs must have the same shape).
int changed_values(const Genome& a, const Genome& b) {
  int n = (a.period != b.period);
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const NodeGene &x = a.nodes[i], &y = b.nodes[i];
    n += (x.length != y.length) + (x.radius != y.radius) + (x.joint != y.joint) +
         (x.recursion_limit != y.recursion_limit);
    for (int d = 0; d < 2; ++d) {
      n += (x.joint_range[size_t(d)] != y.joint_range[size_t(d)]) +
           (x.motor[size_t(d)].curve.count != y.motor[size_t(d)].curve.count);
      for (int j = 0; j < kMaxControlPoints; ++j)
        n += x.motor[size_t(d)].curve.points[size_t(j)] != y.motor[size_t(d)].curve.points[size_t(j)];
    }
  }
  for (size_t i = 0; i < a.edges.size(); ++i) n += !test::same_edge(a.edges[i], b.edges[i]);
  return n;
}

TEST(Mutate, StrengthScalesHowMuchChanges) {
  auto mean_changes = [](double strength) {
    int total = 0, count = 0;
    for (int seed = 0; seed < 400; ++seed) {
      Rng rng(stream_seed(13, uint64_t(seed)));
      const Genome parent = random_genome(rng);
      Genome child = parent;
      mutate(child, rng, strength);
      if (child.nodes.size() != parent.nodes.size() || child.edges.size() != parent.edges.size()) continue;
      total += changed_values(parent, child);
      ++count;
    }
    return double(total) / count;
  };
  // About kParameterChanges = 1.5 values at strength 1 (at least one is forced), four times
  // as many at strength 4 (fewer only where a probability saturates at 1).
  const double one = mean_changes(1.0), four = mean_changes(4.0);
  EXPECT_GT(one, 1.2);
  EXPECT_LT(one, 2.5);
  EXPECT_GT(four, 2.5 * one);
  Rng rng(3);
  Genome g = random_genome(rng);
  const Genome copy = g;
  mutate(g, rng, 0.0);
  EXPECT_TRUE(same_genome(g, copy));
}

bool has_node(const Genome& g, const NodeGene& n) {
  for (const NodeGene& m : g.nodes)
    if (same_node(m, n)) return true;
  return false;
}

TEST(Crossover, ChildrenAreMadeOfTheParentsNodes) {
  int mixed = 0, foreign = 0;
  const int n = 500 / kScale;
  for (int seed = 0; seed < n; ++seed) {
    Rng rng(stream_seed(14, uint64_t(seed)));
    const Genome a = random_genome(rng, true), b = random_genome(rng, false);
    const Genome c = crossover(a, b, rng);
    expect_valid_body(c, "seed " + std::to_string(seed));
    EXPECT_TRUE(c.phase_offsets);  // the first parent's
    EXPECT_TRUE(c.period == a.period || c.period == b.period);
    bool from_a = false, from_b = false, other = false;
    for (const NodeGene& x : c.nodes) {
      const bool in_a = has_node(a, x), in_b = has_node(b, x);
      from_a |= in_a;
      from_b |= in_b;
      other |= !in_a && !in_b;
    }
    mixed += from_a && from_b;
    foreign += other;  // only the rare repair of a child with under 3 links adds a node
  }
  EXPECT_GT(mixed, n / 4);
  EXPECT_LT(foreign, n / 20);
  // A parent crossed with itself gives itself back.
  Rng rng(15);
  const Genome a = random_genome(rng);
  EXPECT_TRUE(same_genome(crossover(a, a, rng), a));
}

TEST(Graft, GrowsAPieceOfTheSecondParentOnTheFirst) {
  int grafted = 0;
  const int n = 500 / kScale;
  for (int seed = 0; seed < n; ++seed) {
    Rng rng(stream_seed(16, uint64_t(seed)));
    const Genome a = random_genome(rng, false), b = random_genome(rng, true);
    const Genome c = graft(a, b, rng);
    expect_valid_body(c, "seed " + std::to_string(seed));
    EXPECT_FALSE(c.phase_offsets);
    EXPECT_EQ(c.period, a.period);
    EXPECT_TRUE(same_node(c.nodes[0], a.nodes[0]));  // the first parent's body stays the root
    bool from_b = false;
    for (const NodeGene& x : c.nodes) from_b |= has_node(b, x) && !has_node(a, x);
    grafted += from_b;
  }
  EXPECT_GT(grafted, n * 8 / 10);
}

struct SwimStats {
  int simulated = 0, blown_up = 0;
  double seconds = 0.0;
  long steps = 0;
};

// Builds the body in ODE and swims 2 s on its own controllers.
void swim(const Genome& g, SwimStats& s, std::string* reason) {
  const BodyPlan plan = expand(g);
  Swimmer swimmer(plan);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) {
    swimmer.drive_controllers();
    if (!swimmer.step()) break;
  }
  s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.steps += swimmer.steps();
  ++s.simulated;
  if (swimmer.blown_up()) {
    ++s.blown_up;
    if (reason && reason->empty()) *reason = swimmer.blowup_reason();
  }
}

TEST(OperatorProperty, ChainsStayValidAndBodiesSwimWithoutBlowingUp) {
  // A small population varied by random operator chains, as stage 1 does it: mutation at
  // several strengths, crossover and grafting between members.
  constexpr int kPopulation = 24;
  const int rounds = 1500 / kScale;
  Rng rng(2024);
  std::vector<Genome> pop;
  for (int i = 0; i < kPopulation; ++i) pop.push_back(random_genome(rng, i % 3 == 0));
  SwimStats stats;
  std::string first_reason;
  int ops[3] = {0, 0, 0};
  for (int r = 0; r < rounds; ++r) {
    const int i = rng.integer(0, kPopulation - 1), j = rng.integer(0, kPopulation - 1);
    const int op = rng.integer(0, 2);
    ++ops[op];
    Genome child;
    if (op == 0) {
      child = pop[size_t(i)];
      mutate(child, rng, rng.uniform(0.5, 3.0));
    } else if (op == 1) {
      child = crossover(pop[size_t(i)], pop[size_t(j)], rng);
    } else {
      child = graft(pop[size_t(i)], pop[size_t(j)], rng);
    }
    expect_valid_body(child, "round " + std::to_string(r));
    ASSERT_EQ(child.phase_offsets, pop[size_t(i)].phase_offsets);
    // Keep the population turning over; every few rounds a fresh random genome comes in.
    pop[size_t(rng.integer(0, kPopulation - 1))] = r % 50 == 0 ? random_genome(rng, r % 2 == 0) : child;
    if (r % 3 == 0) swim(child, stats, &first_reason);
  }
  // And as many fresh random genomes, the other half of what stage 1 simulates.
  for (int k = 0; k < rounds / 3; ++k) swim(random_genome(rng, k % 2 == 0), stats, &first_reason);

  const double rate = double(stats.blown_up) / stats.simulated;
  std::printf("[ property ] %d operator results (%d mutate, %d crossover, %d graft) all valid\n", rounds, ops[0],
              ops[1], ops[2]);
  std::printf("[ property ] %d bodies swam 2 s: %d blew up (%.2f%%)%s%s; %.0f steps/s\n", stats.simulated,
              stats.blown_up, 100.0 * rate, first_reason.empty() ? "" : ", first: ", first_reason.c_str(),
              stats.steps / stats.seconds);
  // Stage 1 scores a blown-up creature 0 and moves on, so a few are harmless; more than 1%
  // would mean the bodies themselves (not bad luck of the integrator) are at fault, and
  // evolution would start selecting for whatever exploits the failure.
  EXPECT_LT(rate, 0.01) << "first blow-up: " << first_reason
                        << " (ODE's joint stops let a strong motor 'jump' off a stop; see dParamFudgeFactor)";
  EXPECT_EQ(stats.simulated, 2 * (rounds / 3));
}

}  // namespace
}  // namespace evo
