// The Population table's rows, order and edits after a run.
#include "app/population_table.h"

#include <gtest/gtest.h>

namespace evo {
namespace {

PopulationRow row(int rank, double fitness, int links, std::optional<double> speed = {}) {
  PopulationRow r;
  r.id = uint64_t(100 + rank);
  r.rank = rank;
  r.fitness = fitness;
  r.links = links;
  r.dof = links - 1;
  r.speed_bl = speed;
  return r;
}

std::vector<int> ranks(const std::vector<PopulationRow>& rows) {
  std::vector<int> out;
  for (const PopulationRow& r : rows) out.push_back(r.rank);
  return out;
}

TEST(PopulationTable, SortsByEachColumnWithRankBreakingTies) {
  std::vector<PopulationRow> rows = {row(2, 1.0, 5), row(0, 3.0, 4), row(1, 2.0, 5), row(3, 0.5, 3)};
  sort_rows(rows, PopulationColumn::Fitness, false);
  EXPECT_EQ(ranks(rows), (std::vector<int>{0, 1, 2, 3}));
  sort_rows(rows, PopulationColumn::Links, true);
  EXPECT_EQ(ranks(rows), (std::vector<int>{3, 0, 1, 2}));  // 3, 4, then the two 5s by rank
  sort_rows(rows, PopulationColumn::Links, false);
  EXPECT_EQ(ranks(rows), (std::vector<int>{1, 2, 0, 3}));
  sort_rows(rows, PopulationColumn::Rank, true);
  EXPECT_EQ(ranks(rows), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(find_row(rows, 102), 2);
  EXPECT_EQ(find_row(rows, 7), -1);
}

TEST(PopulationTable, UnmeasuredSpeedsGoLastInEitherDirection) {
  std::vector<PopulationRow> rows = {row(0, 3, 3), row(1, 2, 3, 0.4), row(2, 1, 3, 1.2), row(3, 1, 3)};
  sort_rows(rows, PopulationColumn::Speed, false);
  EXPECT_EQ(ranks(rows), (std::vector<int>{2, 1, 0, 3}));
  sort_rows(rows, PopulationColumn::Speed, true);
  EXPECT_EQ(ranks(rows), (std::vector<int>{1, 2, 0, 3}));
  rows[0].cost_of_transport = 2.5;  // rank 1
  rows[1].cost_of_transport = 0.7;  // rank 2
  sort_rows(rows, PopulationColumn::CostOfTransport, true);
  EXPECT_EQ(ranks(rows), (std::vector<int>{2, 1, 0, 3}));  // the most efficient first
}

TEST(PopulationTable, RowsLeaveOutRemovedIndividualsAndCountLinks) {
  EvolutionSnapshot snap;
  snap.generation = 0;
  for (int i = 0; i < 3; ++i) {
    Individual ind;
    ind.id = uint64_t(i);
    NodeGene n;
    ind.genome.nodes.push_back(n);
    EdgeGene e;
    e.from = 0;
    e.to = 0;
    ind.genome.edges.push_back(e);
    ind.genome.nodes[0].recursion_limit = 2 + i;  // a chain of 2 + i links
    ind.score.fitness = double(i);
    ind.removed = (i == 1);
    snap.population.push_back(ind);
  }
  snap.rank = {1, -1, 0};
  const std::vector<PopulationRow> rows = population_rows(snap);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].id, 2u);  // rank order
  EXPECT_EQ(rows[0].links, 4);
  EXPECT_EQ(rows[0].dof, 3);
  EXPECT_EQ(rows[1].links, 2);
}

// Three individuals with fitness 1, 3, 2 (ids 10, 11, 12), each a 2-link chain.
EvolutionSnapshot three_individuals() {
  EvolutionSnapshot snap;
  snap.generation = 7;
  const double fitness[] = {1.0, 3.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    Individual ind;
    ind.id = uint64_t(10 + i);
    ind.genome.nodes.push_back(NodeGene{});
    EdgeGene e;
    e.from = 0;
    e.to = 0;
    ind.genome.edges.push_back(e);
    ind.genome.nodes[0].recursion_limit = 2;
    ind.score.fitness = fitness[i];
    snap.population.push_back(ind);
  }
  snap.rank = {2, 0, 1};
  return snap;
}

TEST(PopulationTable, AfterARunDiscardTakesARowOffAndRanksTheRestAgain) {
  const EvolutionSnapshot snap = three_individuals();
  const auto edited = edit_population(snap, 11, PopulationEdit::Discard);  // the best
  ASSERT_NE(edited, nullptr);
  EXPECT_FALSE(snap.population[1].removed);  // the shown snapshot is not touched
  EXPECT_TRUE(edited->population[1].removed);
  EXPECT_EQ(edited->rank, (std::vector<int>{1, -1, 0}));
  const std::vector<PopulationRow> rows = population_rows(*edited);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].id, 12u);
  EXPECT_EQ(rows[0].rank, 0);
  EXPECT_EQ(rows[1].id, 10u);
  // Gone from the table: neither a second discard nor a keep finds it.
  EXPECT_EQ(edit_population(*edited, 11, PopulationEdit::Discard), nullptr);
  EXPECT_EQ(edit_population(*edited, 11, PopulationEdit::Keep), nullptr);
  EXPECT_EQ(edit_population(snap, 99, PopulationEdit::Keep), nullptr);
}

TEST(PopulationTable, AfterARunKeepMarksCreaturesForSavingBestFirst) {
  const EvolutionSnapshot snap = three_individuals();
  EXPECT_TRUE(kept_creatures(snap).empty());
  auto edited = edit_population(snap, 10, PopulationEdit::Keep);
  ASSERT_NE(edited, nullptr);
  edited = edit_population(*edited, 11, PopulationEdit::Keep);
  ASSERT_NE(edited, nullptr);
  EXPECT_EQ(edited->rank, snap.rank);  // keeping changes no rank
  const std::vector<PopulationRow> rows = population_rows(*edited);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].pinned);   // id 11
  EXPECT_FALSE(rows[1].pinned);  // id 12
  EXPECT_TRUE(rows[2].pinned);   // id 10
  std::vector<Creature> kept = kept_creatures(*edited);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].name, "gen7_rank1");
  EXPECT_EQ(kept[0].fitness, 3.0);
  EXPECT_EQ(kept[1].name, "gen7_rank3");
  EXPECT_EQ(kept[1].fitness, 1.0);
  EXPECT_EQ(kept[1].genome.nodes.size(), 1u);
  EXPECT_EQ(kept[1].physics, Physics::Muscle);  // the snapshot's
  EXPECT_EQ(kept[1].drag, SimConfig{}.drag_model);
  // Unkeep clears the mark; discarding a kept one drops it from the kept list too.
  edited = edit_population(*edited, 10, PopulationEdit::Unkeep);
  ASSERT_NE(edited, nullptr);
  EXPECT_EQ(kept_creatures(*edited).size(), 1u);
  edited = edit_population(*edited, 11, PopulationEdit::Discard);
  ASSERT_NE(edited, nullptr);
  EXPECT_TRUE(kept_creatures(*edited).empty());
  EXPECT_FALSE(edited->population[1].pinned);
}

// A run's creatures swim in the run's water wherever the sandbox shows or saves them.
TEST(PopulationTable, CreaturesFromARunKeepItsWater) {
  EvolutionSnapshot snap = three_individuals();
  snap.drag = DragModel::OpenEnds;
  const Creature c = snapshot_creature(snap, 1, "gen7_best");
  EXPECT_EQ(c.name, "gen7_best");
  EXPECT_EQ(c.fitness, snap.population[1].fitness());
  EXPECT_EQ(c.drag, DragModel::OpenEnds);
  EXPECT_EQ(c.genome.nodes.size(), snap.population[1].genome.nodes.size());
  auto edited = edit_population(snap, 12, PopulationEdit::Keep);
  ASSERT_NE(edited, nullptr);
  const std::vector<Creature> kept = kept_creatures(*edited);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].drag, DragModel::OpenEnds);
}

}  // namespace
}  // namespace evo
