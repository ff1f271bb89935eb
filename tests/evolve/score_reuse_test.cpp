#include "evolve/score_reuse.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "evolve/evolution.h"
#include "genome/expand.h"
#include "genome/operators.h"
#include "sim/sim_fixtures.h"

namespace evo {
namespace {

uint64_t bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

void expect_same_score(const SwimScore& a, const SwimScore& b) {
  EXPECT_EQ(bits(a.fitness), bits(b.fitness));
  EXPECT_EQ(a.blew_up, b.blew_up);
  EXPECT_EQ(a.cut_off, b.cut_off);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(std::isnan(a.check_fitness), std::isnan(b.check_fitness));
  if (!std::isnan(a.check_fitness)) {
    EXPECT_EQ(bits(a.check_fitness), bits(b.check_fitness));
  }
}

TEST(PhenotypeKey, GenesTheBodyDoesNotExpressDoNotChangeIt) {
  Rng rng(7);
  const Genome g = random_genome(rng);
  const std::string key = phenotype_key(expand(g));
  EXPECT_EQ(phenotype_key(expand(g)), key);

  // A control point beyond the curve's N and a phase gene with phase offsets off: unread.
  Genome unread = g;
  MotorProgram& m = unread.nodes[0].motor[0];
  if (m.curve.count < kMaxControlPoints) m.curve.points[size_t(m.curve.count)] += 0.5;
  m.phase = 0.5 - m.phase;
  unread.nodes[0].motor[1].phase = 0.25;
  EXPECT_EQ(phenotype_key(expand(unread)), key);

  // A node that no edge reaches grows no part.
  Genome orphan = g;
  orphan.nodes.push_back(orphan.nodes[0]);
  orphan.nodes.back().length = 0.9;
  EXPECT_EQ(phenotype_key(expand(orphan)), key);

  // What the body is made of does change it.
  Genome longer = g;
  longer.nodes[size_t(g.root)].length = g.nodes[size_t(g.root)].length == 0.3 ? 0.4 : 0.3;
  EXPECT_NE(phenotype_key(expand(longer)), key);
  Genome slower = g;
  slower.period = g.period == 0.5 ? 0.6 : 0.5;
  EXPECT_NE(phenotype_key(expand(slower)), key);
  // The phase gene counts once phase offsets are on.
  BodyPlan a = expand(g), b = a;
  a.phase_offsets = b.phase_offsets = true;
  ASSERT_GT(b.parts.size(), 1u);
  b.parts[1].motor[0].phase = 0.5 - a.parts[1].motor[0].phase;
  EXPECT_NE(phenotype_key(a), phenotype_key(b));
}

// Whatever the threshold the earlier run had, rescore() gives what swim_trial() gives now.
TEST(Rescore, ReplaysTheCutOffOfAnyThreshold) {
  const BodyPlan fish = test_fish();
  SwimTrial trial;
  trial.steps = 200;
  const SwimScore free_run = swim_trial(fish, trial);
  ASSERT_FALSE(std::isnan(free_run.check_fitness));
  const double at_check = free_run.check_fitness;
  EXPECT_LT(at_check, free_run.fitness);
  SwimTrial quarter = trial;
  quarter.steps = cutoff_step(trial);
  EXPECT_EQ(bits(at_check), bits(swim_trial(fish, quarter).fitness));

  const double thresholds[] = {0.0, at_check * 0.5, at_check * 0.9999, at_check * 1.0001, at_check * 2.0};
  for (double earlier_threshold : thresholds) {
    SwimTrial then = trial;
    then.cutoff_threshold = earlier_threshold;
    const SwimScore earlier = swim_trial(fish, then);
    for (double now_threshold : thresholds) {
      SCOPED_TRACE(testing::Message() << "then " << earlier_threshold << ", now " << now_threshold);
      SwimTrial now = trial;
      now.cutoff_threshold = now_threshold;
      SwimScore told;
      const bool known = rescore(earlier, now, &told);
      const SwimScore direct = swim_trial(fish, now);
      if (earlier.cut_off && !direct.cut_off) {
        EXPECT_FALSE(known);  // it would swim on past where the earlier run stopped
        continue;
      }
      ASSERT_TRUE(known);
      expect_same_score(told, direct);
    }
  }
}

TEST(Rescore, ABlowUpBeforeTheCheckStandsAndAScoreWithoutTheCheckIsUnknown) {
  SwimTrial trial;
  trial.steps = 300;
  trial.sim.max_speed = 1e-6;  // the first stroke trips it
  const SwimScore blown = swim_trial(test_fish(), trial);
  ASSERT_TRUE(blown.blew_up);
  EXPECT_TRUE(std::isnan(blown.check_fitness));
  trial.cutoff_threshold = 1.0;
  SwimScore told;
  ASSERT_TRUE(rescore(blown, trial, &told));
  expect_same_score(told, swim_trial(test_fish(), trial));

  SwimScore unrecorded;  // e.g. read from a checkpoint written before check_fitness
  unrecorded.fitness = 3.0;
  unrecorded.steps = 300;
  EXPECT_FALSE(rescore(unrecorded, trial, &told));
}

// Every offspring's score, reused or simulated, is what a fresh simulation under that
// generation's threshold gives; and every slot is kept, reused or simulated exactly once.
TEST(Rescore, OffspringWithAnEarlierBodyGetTheScoreASimulationWouldGive) {
  EvolutionSettings s;
  s.population = 40;
  s.generations = 4;
  s.trial.steps = 120;
  s.seed = 11;
  // The reuse path does not depend on the water; this seed breeds earlier bodies again within
  // these four generations in the drag-only water (in the reactive one it happens not to).
  s.trial.sim.drag_model = DragModel::Water;
  ThreadEvaluator ev(2);
  EvolutionState st = start_evolution(s);
  int reused = 0;
  while (!st.finished()) {
    const EvolutionState before = st;
    const GenerationStats g = run_generation(st, ev);
    reused += g.reused;
    if (g.generation == 0) {
      EXPECT_EQ(g.reused, 0);
      continue;
    }
    SwimTrial trial = s.trial;
    trial.cutoff_threshold = cutoff_threshold(before.population, s.cutoff_ratio);
    int kept = 0;  // elites whose complete score was carried over
    for (const Individual& ind : st.population) {
      ASSERT_TRUE(ind.evaluated);
      if (ind.origin == Origin::Elite) {
        for (const Individual& old : before.population)
          if (old.id == ind.id) kept += !old.score.cut_off;
        continue;
      }
      expect_same_score(ind.score, evaluate_genome(ind.genome, trial));
    }
    EXPECT_EQ(kept + g.reused + g.evaluations, s.population) << "generation " << g.generation;
  }
  EXPECT_GT(reused, 0);
}

}  // namespace
}  // namespace evo
