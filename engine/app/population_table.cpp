#include "app/population_table.h"

#include <algorithm>

#include "genome/expand.h"

namespace evo {

std::vector<PopulationRow> population_rows(const EvolutionSnapshot& snapshot) {
  std::vector<PopulationRow> rows;
  for (size_t i = 0; i < snapshot.population.size(); ++i) {
    const Individual& ind = snapshot.population[i];
    const int rank = i < snapshot.rank.size() ? snapshot.rank[i] : int(i);
    if (ind.removed || rank < 0) continue;
    PopulationRow r;
    r.id = ind.id;
    r.slot = int(i);
    r.rank = rank;
    r.fitness = ind.fitness();
    const BodyPlan plan = expand(ind.genome);
    r.links = int(plan.parts.size());
    r.dof = plan.dof();
    r.pinned = ind.pinned;
    r.blew_up = ind.score.blew_up;
    rows.push_back(std::move(r));
  }
  sort_rows(rows, PopulationColumn::Rank, true);
  return rows;
}

void sort_rows(std::vector<PopulationRow>& rows, PopulationColumn column, bool ascending) {
  auto key_less = [&](const PopulationRow& a, const PopulationRow& b) -> int {
    // -1: a before b, 1: b before a, 0: tie (by this column).
    auto cmp = [&](double x, double y) { return x < y ? -1 : (y < x ? 1 : 0); };
    int c = 0;
    switch (column) {
      case PopulationColumn::Rank: c = cmp(a.rank, b.rank); break;
      case PopulationColumn::Fitness: c = cmp(a.fitness, b.fitness); break;
      case PopulationColumn::Links: c = cmp(a.links, b.links); break;
      case PopulationColumn::Dof: c = cmp(a.dof, b.dof); break;
      case PopulationColumn::Speed:
        if (a.speed_bl.has_value() != b.speed_bl.has_value()) return a.speed_bl ? -1 : 1;
        if (a.speed_bl) c = cmp(*a.speed_bl, *b.speed_bl);
        break;
      case PopulationColumn::CostOfTransport:  // unmeasured last, as speeds
        if (a.cost_of_transport.has_value() != b.cost_of_transport.has_value()) return a.cost_of_transport ? -1 : 1;
        if (a.cost_of_transport) c = cmp(*a.cost_of_transport, *b.cost_of_transport);
        break;
    }
    return ascending ? c : -c;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const PopulationRow& a, const PopulationRow& b) {
    const int c = key_less(a, b);
    if (c != 0) return c < 0;
    return a.rank < b.rank;
  });
}

int find_row(const std::vector<PopulationRow>& rows, uint64_t id) {
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].id == id) return int(i);
  return -1;
}

std::shared_ptr<const EvolutionSnapshot> edit_population(const EvolutionSnapshot& shown, uint64_t id,
                                                         PopulationEdit edit) {
  auto found = std::find_if(shown.population.begin(), shown.population.end(),
                            [&](const Individual& i) { return i.id == id && !i.removed; });
  if (found == shown.population.end()) return nullptr;
  auto edited = std::make_shared<EvolutionSnapshot>(shown);
  Individual& ind = edited->population[size_t(found - shown.population.begin())];
  ind.pinned = edit == PopulationEdit::Keep;
  ind.removed = edit == PopulationEdit::Discard;
  rank_snapshot(*edited);
  return edited;
}

Creature snapshot_creature(const EvolutionSnapshot& shown, int slot, const std::string& name) {
  const Individual& ind = shown.population[size_t(slot)];
  Creature c;
  c.name = name;
  c.genome = ind.genome;
  c.fitness = ind.fitness();
  c.physics = shown.physics;
  c.drag = shown.drag;
  return c;
}

std::vector<Creature> kept_creatures(const EvolutionSnapshot& shown) {
  std::vector<Creature> out;
  for (const PopulationRow& r : population_rows(shown))
    if (r.pinned)
      out.push_back(snapshot_creature(shown, r.slot,
                                      "gen" + std::to_string(shown.generation) + "_rank" + std::to_string(r.rank + 1)));
  return out;
}

}  // namespace evo
