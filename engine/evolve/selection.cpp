#include "evolve/selection.h"

#include <algorithm>
#include <cmath>

#include "genome/operators.h"

namespace evo {

const char* origin_name(Origin o) {
  switch (o) {
    case Origin::Random: return "random";
    case Origin::Elite: return "elite";
    case Origin::Reproduction: return "reproduction";
    case Origin::Crossover: return "crossover";
    case Origin::Graft: return "graft";
    case Origin::Founder: return "founder";
  }
  return "?";
}

std::vector<int> rank_population(const std::vector<Individual>& pop) {
  std::vector<int> ranked;
  ranked.reserve(pop.size());
  for (size_t i = 0; i < pop.size(); ++i)
    if (!pop[i].removed) ranked.push_back(int(i));
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](int a, int b) { return pop[size_t(a)].fitness() > pop[size_t(b)].fitness(); });
  return ranked;
}

int elite_count(int n, double fraction) {
  if (n <= 0) return 0;
  return std::clamp(int(std::floor(n * fraction + 1e-9)), 1, n);
}

OperatorCounts operator_counts(int m, const SelectionSettings& s) {
  OperatorCounts c;
  c.reproduction = std::clamp(int(std::lround(m * s.reproduction)), 0, m);
  c.crossover = std::clamp(int(std::lround(m * s.crossover)), 0, m - c.reproduction);
  c.graft = m - c.reproduction - c.crossover;
  return c;
}

int tournament(const std::vector<int>& ranked, Rng& rng, double p_win) {
  const int n = int(ranked.size());
  if (n == 1) return ranked[0];
  int a = rng.integer(0, n - 1);
  int b = rng.integer(0, n - 2);
  if (b >= a) ++b;  // two different entries
  const int better = std::min(a, b), worse = std::max(a, b);
  return ranked[size_t(rng.chance(p_win) ? better : worse)];
}

std::vector<Individual> initial_population(int n, uint64_t seed, bool phase_offsets,
                                           const std::vector<Genome>& founders, double mutation_strength) {
  std::vector<Individual> pop(size_t(std::max(n, 0)));
  const size_t f = founders.size();
  for (int i = 0; i < n; ++i) {
    Rng rng(stream_seed(seed, 0, uint64_t(i)));
    Individual& ind = pop[size_t(i)];
    ind.id = make_individual_id(0, i);
    if (f == 0) {
      ind.genome = random_genome(rng);
      ind.genome.phase_offsets = phase_offsets;
      ind.origin = Origin::Random;
      continue;
    }
    ind.genome = founders[size_t(i) % f];
    if (size_t(i) >= f) mutate(ind.genome, rng, mutation_strength);
    ind.origin = Origin::Founder;
  }
  return pop;
}

std::vector<Individual> next_generation(const std::vector<Individual>& pop, uint64_t seed, int generation,
                                        const SelectionSettings& s) {
  const int n = int(pop.size());
  const std::vector<int> ranked = rank_population(pop);

  // Elites: all pinned, then the best of the rest, kept in rank order.
  const int target = std::min(elite_count(n, s.elite_fraction), int(ranked.size()));
  std::vector<int> elites;
  int pinned = 0;
  for (int i : ranked)
    if (pop[size_t(i)].pinned) ++pinned;
  int free_slots = std::max(0, target - pinned);
  for (int i : ranked) {
    if (pop[size_t(i)].pinned) {
      elites.push_back(i);
    } else if (free_slots > 0) {
      elites.push_back(i);
      --free_slots;
    }
  }
  const int n_elite = std::min(int(elites.size()), n);

  std::vector<Individual> next(static_cast<size_t>(n));
  for (int k = 0; k < n_elite; ++k) {
    next[size_t(k)] = pop[size_t(elites[size_t(k)])];
    next[size_t(k)].origin = Origin::Elite;
  }

  const int m = n - n_elite;
  const OperatorCounts counts = operator_counts(m, s);
  for (int k = 0; k < m; ++k) {
    const int slot = n_elite + k;
    Rng rng(stream_seed(seed, uint64_t(generation), uint64_t(slot)));
    Individual& child = next[size_t(slot)];
    child.id = make_individual_id(generation, slot);
    if (ranked.empty()) {
      child.genome = random_genome(rng);
      child.origin = Origin::Random;
      continue;
    }
    const Individual& a = pop[size_t(tournament(ranked, rng, s.tournament_win))];
    child.parent_a = a.id;
    if (k < counts.reproduction) {
      child.origin = Origin::Reproduction;
      child.genome = a.genome;
    } else {
      const Individual& b = pop[size_t(elites[size_t(rng.integer(0, n_elite - 1))])];
      child.parent_b = b.id;
      if (k < counts.reproduction + counts.crossover) {
        child.origin = Origin::Crossover;
        child.genome = crossover(a.genome, b.genome, rng);
      } else {
        child.origin = Origin::Graft;
        child.genome = graft(a.genome, b.genome, rng);
      }
    }
    // One switch for the whole run: a child keeps its first parent's.
    child.genome.phase_offsets = a.genome.phase_offsets;
    mutate(child.genome, rng, s.mutation_strength);
  }
  return next;
}

}  // namespace evo
