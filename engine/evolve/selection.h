#pragma once
// Selection and variation of stage 1 (Shim & Kim 2005, §6; docs/stage1.md) as a pure function:
// (population, run seed, generation) -> next population, no hidden state. Every offspring slot
// draws from its own random stream stream_seed(seed, generation, slot), so the result is the
// same whichever thread or machine computes it.
#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "evolve/population.h"

namespace evo {

struct SelectionSettings {
  double elite_fraction = 0.2;     // top 20% copied unchanged (paper)
  double tournament_win = 0.9;     // size-2 tournament: the better wins with this probability
  double reproduction = 0.4;       // shares of the offspring (paper: 40/30/30); grafting gets
  double crossover = 0.3;          //   the rest
  double mutation_strength = 1.0;  // passed to mutate()
};

// Eligible individuals (not removed), best first: higher fitness first, ties by lower index,
// so the order is total and reproducible.
std::vector<int> rank_population(const std::vector<Individual>& pop);

// Elite slots for a population of n: floor(n · fraction), at least 1 (for n >= 1).
int elite_count(int n, double fraction);

// Offspring counts per operator for m slots: reproduction round(0.4 m), crossover
// round(0.3 m), grafting the rest. Exact counts (not a random draw per child) keep the
// paper's proportions in every generation, even a small one.
struct OperatorCounts {
  int reproduction = 0, crossover = 0, graft = 0;
};
OperatorCounts operator_counts(int m, const SelectionSettings& s);

// A size-2 tournament over `ranked` (indices, best first): two different entries uniformly at
// random; the better-ranked wins with probability p_win. Returns an entry of `ranked`.
int tournament(const std::vector<int>& ranked, Rng& rng, double p_win);

// The next generation, same size as `pop`:
//   1. elites: every pinned individual, then the best of the rest until elite_count slots are
//      filled; copied unchanged (genome, score, id) into the first slots, best first;
//   2. the remaining slots, in order: reproduction, crossover, grafting (operator_counts).
//      The first parent wins a tournament among all eligible individuals, the second is drawn
//      uniformly from the elites (paper: "from the top 20%");
//   3. every offspring is mutated; elites are not.
// Removed individuals are neither elites nor parents. If every individual was removed, the
// offspring slots get random genomes. Offspring ids are make_individual_id(generation, slot)
// and their scores are unset (evaluated = false).
std::vector<Individual> next_generation(const std::vector<Individual>& pop, uint64_t seed, int generation,
                                        const SelectionSettings& s);

// Generation 0: n random genomes, slot i from stream_seed(seed, 0, i). With founders (a run bred
// on from creatures, `evolve --from`): the first slots hold each founder unchanged and slot i
// after them a mutant of founder i mod F, mutated from the same stream. A founder's own
// phase-offset switch is kept (the caller checks it against the run's).
std::vector<Individual> initial_population(int n, uint64_t seed, bool phase_offsets,
                                           const std::vector<Genome>& founders = {}, double mutation_strength = 1.0);

}  // namespace evo
