#pragma once
// The rows of the sandbox's Population table and their sorting, apart from ImGui so the
// order can be tested: rank, fitness, links, degrees of freedom and speed per individual.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "evolve/evolution_run.h"
#include "genome/creature.h"

namespace evo {

struct PopulationRow {
  uint64_t id = 0;
  int slot = 0;  // index in the snapshot's population
  int rank = 0;  // 0 = best; removed individuals are not listed
  double fitness = 0.0;
  int links = 0;
  int dof = 0;
  std::optional<double> speed_bl;           // body lengths per second, once measured
  std::optional<double> cost_of_transport;  // W⁺ / (m g d), once measured (muscle physics)
  bool pinned = false;
  bool blew_up = false;
};

enum class PopulationColumn { Rank, Fitness, Links, Dof, Speed, CostOfTransport };

// One row per individual of the snapshot that is not removed, in rank order.
std::vector<PopulationRow> population_rows(const EvolutionSnapshot& snapshot);

// Sorts by `column`; ties (and unmeasured speeds, which always go last) fall back to rank.
void sort_rows(std::vector<PopulationRow>& rows, PopulationColumn column, bool ascending);

// Index of the row with `id`, or -1.
int find_row(const std::vector<PopulationRow>& rows, uint64_t id);

enum class PopulationEdit { Keep, Unkeep, Discard };

// The shown population edited when no run takes requests (after Stop, or once the run has
// ended): Discard takes the individual off the table (and unkeeps it), Keep marks it kept
// (`*`; kept_creatures() gives them for saving), Unkeep clears the mark. A new snapshot,
// ranked again (rank_snapshot); nullptr when no individual shown has `id` (a discarded
// one is no longer shown).
std::shared_ptr<const EvolutionSnapshot> edit_population(const EvolutionSnapshot& shown, uint64_t id,
                                                         PopulationEdit edit);

// Individual `slot` as a creature named `name`: its genome, fitness and the run's water.
Creature snapshot_creature(const EvolutionSnapshot& shown, int slot, const std::string& name);

// The kept individuals as creatures, best first, named gen<G>_rank<R> (R from 1).
std::vector<Creature> kept_creatures(const EvolutionSnapshot& shown);

}  // namespace evo
