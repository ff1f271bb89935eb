#include "evolve/selection.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "genome/creature_file.h"
#include "genome/operators.h"

namespace evo {
namespace {

std::string genome_text(const Genome& g) {
  Creature c;
  c.genome = g;
  return creature_to_json_text(c);
}

// A scored population with distinct, shuffled fitness values (slot i has fitness f[i]).
std::vector<Individual> scored_population(int n, uint64_t seed) {
  std::vector<Individual> pop = initial_population(n, seed, false);
  for (int i = 0; i < n; ++i) {
    pop[size_t(i)].evaluated = true;
    pop[size_t(i)].score.fitness = double((i * 7) % n) + 0.5;  // a permutation of 0.5..n-0.5
  }
  return pop;
}

TEST(Selection, CountsFollowThePaper) {
  EXPECT_EQ(elite_count(300, 0.2), 60);
  EXPECT_EQ(elite_count(12, 0.2), 2);
  EXPECT_EQ(elite_count(3, 0.2), 1);  // at least one elite
  const OperatorCounts c = operator_counts(240, SelectionSettings{});
  EXPECT_EQ(c.reproduction, 96);
  EXPECT_EQ(c.crossover, 72);
  EXPECT_EQ(c.graft, 72);
  const OperatorCounts small = operator_counts(10, SelectionSettings{});
  EXPECT_EQ(small.reproduction + small.crossover + small.graft, 10);
  EXPECT_EQ(small.reproduction, 4);
  EXPECT_EQ(small.crossover, 3);
}

TEST(Selection, RankIsBestFirstAndSkipsRemoved) {
  std::vector<Individual> pop = scored_population(10, 1);
  pop[3].removed = true;
  const std::vector<int> r = rank_population(pop);
  ASSERT_EQ(r.size(), 9u);
  for (size_t k = 1; k < r.size(); ++k) EXPECT_GT(pop[size_t(r[k - 1])].fitness(), pop[size_t(r[k])].fitness());
  EXPECT_EQ(std::count(r.begin(), r.end(), 3), 0);
}

TEST(Selection, TournamentBetterWinsNineTimesInTen) {
  Rng rng(7);
  const std::vector<int> two = {4, 9};  // 4 is the better (ranked first)
  const int trials = 40000;
  int better = 0;
  for (int t = 0; t < trials; ++t) better += tournament(two, rng, 0.9) == 4;
  // Binomial(40000, 0.9): sd 0.0015; 0.006 is four sd.
  EXPECT_NEAR(double(better) / trials, 0.9, 0.006);

  // Among n entries the best is drawn with probability 2/n and then wins 90% of the time,
  // the worst wins only when drawn and the better loses: 2/n · 0.1.
  const std::vector<int> ten = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  int best = 0, worst = 0;
  for (int t = 0; t < trials; ++t) {
    const int w = tournament(ten, rng, 0.9);
    best += w == 0;
    worst += w == 9;
  }
  EXPECT_NEAR(double(best) / trials, 0.2 * 0.9, 0.008);
  EXPECT_NEAR(double(worst) / trials, 0.2 * 0.1, 0.004);
  EXPECT_EQ(tournament({5}, rng, 0.9), 5);
}

TEST(Selection, ElitesAreCopiedBitForBit) {
  const int n = 20;
  const std::vector<Individual> pop = scored_population(n, 3);
  const std::vector<Individual> next = next_generation(pop, 99, 1, SelectionSettings{});
  ASSERT_EQ(next.size(), size_t(n));
  const std::vector<int> ranked = rank_population(pop);
  const int e = elite_count(n, 0.2);
  ASSERT_EQ(e, 4);
  for (int k = 0; k < e; ++k) {
    const Individual& was = pop[size_t(ranked[size_t(k)])];
    const Individual& is = next[size_t(k)];
    EXPECT_EQ(is.origin, Origin::Elite);
    EXPECT_EQ(is.id, was.id);
    EXPECT_EQ(genome_text(is.genome), genome_text(was.genome));
    EXPECT_EQ(std::memcmp(&is.score.fitness, &was.score.fitness, sizeof(double)), 0);
    EXPECT_TRUE(is.evaluated);
  }
}

TEST(Selection, OffspringFollowTheOperatorSharesAndAreMutated) {
  const int n = 50;
  const std::vector<Individual> pop = scored_population(n, 5);
  const std::vector<Individual> next = next_generation(pop, 11, 1, SelectionSettings{});
  const int e = elite_count(n, 0.2);
  const OperatorCounts want = operator_counts(n - e, SelectionSettings{});
  std::set<uint64_t> elite_ids;
  for (int k = 0; k < e; ++k) elite_ids.insert(next[size_t(k)].id);
  std::map<uint64_t, const Individual*> by_id;
  for (const Individual& i : pop) by_id[i.id] = &i;
  int rep = 0, cross = 0, graft_n = 0, changed = 0;
  for (int k = e; k < n; ++k) {
    const Individual& c = next[size_t(k)];
    EXPECT_EQ(c.id, make_individual_id(1, k));
    EXPECT_FALSE(c.evaluated);
    EXPECT_EQ(validate_genome(c.genome), "") << "slot " << k;
    ASSERT_TRUE(by_id.count(c.parent_a));
    if (c.origin == Origin::Reproduction) {
      ++rep;
      changed += genome_text(c.genome) != genome_text(by_id[c.parent_a]->genome);
    } else {
      // The second parent comes from the top 20%.
      EXPECT_TRUE(elite_ids.count(c.parent_b)) << "slot " << k;
      cross += c.origin == Origin::Crossover;
      graft_n += c.origin == Origin::Graft;
    }
  }
  EXPECT_EQ(rep, want.reproduction);
  EXPECT_EQ(cross, want.crossover);
  EXPECT_EQ(graft_n, want.graft);
  // Mutation never hands back an unchanged copy (mutate() may, very rarely, fall back).
  EXPECT_GE(changed, rep - 1);
}

TEST(Selection, IsAPureFunctionOfPopulationSeedAndGeneration) {
  const std::vector<Individual> pop = scored_population(16, 8);
  const auto a = next_generation(pop, 5, 3, SelectionSettings{});
  const auto b = next_generation(pop, 5, 3, SelectionSettings{});
  const auto c = next_generation(pop, 5, 4, SelectionSettings{});
  int same_as_b = 0, same_as_c = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    same_as_b += genome_text(a[i].genome) == genome_text(b[i].genome);
    same_as_c += genome_text(a[i].genome) == genome_text(c[i].genome);
  }
  EXPECT_EQ(same_as_b, 16);
  EXPECT_LT(same_as_c, 16);  // another generation draws other streams (elites aside)
}

// evolve --from: the founders fill the first slots unchanged, every other slot is a mutant of
// founder i mod F drawn from slot i's stream, so the generation is the same on any host.
TEST(Selection, FoundersStartGenerationZeroUnchangedAndTheirMutantsFillTheRest) {
  Rng ra(stream_seed(11, 0, 0)), rb(stream_seed(12, 0, 0));
  const std::vector<Genome> founders = {random_genome(ra, true), random_genome(rb, true)};
  const auto pop = initial_population(9, 4, true, founders);
  ASSERT_EQ(pop.size(), 9u);
  EXPECT_EQ(genome_text(pop[0].genome), genome_text(founders[0]));
  EXPECT_EQ(genome_text(pop[1].genome), genome_text(founders[1]));
  std::set<std::string> mutants;
  for (size_t i = 0; i < pop.size(); ++i) {
    EXPECT_EQ(pop[i].origin, Origin::Founder);
    EXPECT_EQ(pop[i].id, make_individual_id(0, int(i)));
    EXPECT_TRUE(pop[i].genome.phase_offsets);
    EXPECT_EQ(validate_genome(pop[i].genome), "");
    if (i < 2) continue;
    const std::string text = genome_text(pop[i].genome);
    EXPECT_NE(text, genome_text(founders[i % 2])) << "slot " << i << " is not mutated";
    mutants.insert(text);
    // The mutant of slot i is founder i mod 2 mutated from slot i's stream, nothing else.
    Genome expected = founders[i % 2];
    Rng rng(stream_seed(4, 0, uint64_t(i)));
    mutate(expected, rng);
    EXPECT_EQ(text, genome_text(expected));
  }
  EXPECT_EQ(mutants.size(), 7u);
  // Without founders generation 0 is random, as before.
  const auto random = initial_population(9, 4, true);
  for (const Individual& ind : random) EXPECT_EQ(ind.origin, Origin::Random);
  EXPECT_NE(genome_text(random[0].genome), genome_text(founders[0]));
}

TEST(Selection, RemovedAreReplacedAndPinnedSurvive) {
  const int n = 15;
  std::vector<Individual> pop = scored_population(n, 9);
  const std::vector<int> ranked = rank_population(pop);
  const int best = ranked[0], worst = ranked.back();
  pop[size_t(best)].removed = true;  // the user discards the best
  pop[size_t(worst)].pinned = true;  // and keeps the worst
  const auto next = next_generation(pop, 3, 1, SelectionSettings{});
  std::set<uint64_t> parents;
  for (const Individual& c : next) {
    EXPECT_NE(c.id, pop[size_t(best)].id);
    if (c.origin != Origin::Elite) {
      parents.insert(c.parent_a);
      parents.insert(c.parent_b);
    }
  }
  EXPECT_FALSE(parents.count(pop[size_t(best)].id));
  // Elites: the pinned one plus the best non-removed, together elite_count (3) slots.
  ASSERT_EQ(elite_count(n, 0.2), 3);
  std::set<uint64_t> elites = {next[0].id, next[1].id, next[2].id};
  EXPECT_TRUE(elites.count(pop[size_t(worst)].id));
  EXPECT_TRUE(elites.count(pop[size_t(ranked[1])].id));
  EXPECT_TRUE(elites.count(pop[size_t(ranked[2])].id));
  EXPECT_EQ(next[3].origin, Origin::Reproduction);
  EXPECT_TRUE(next[2].pinned);  // the worst ranks last among the elites and stays pinned

  // Everyone removed: random newcomers fill the slots.
  for (Individual& i : pop) i.removed = true, i.pinned = false;
  const auto fresh = next_generation(pop, 3, 1, SelectionSettings{});
  for (const Individual& c : fresh) {
    EXPECT_EQ(c.origin, Origin::Random);
    EXPECT_EQ(validate_genome(c.genome), "");
  }
}

}  // namespace
}  // namespace evo
