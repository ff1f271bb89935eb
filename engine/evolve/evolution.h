#pragma once
// The stage-1 evolution loop (Shim & Kim 2005, §6; docs/stage1.md): settings, per-generation
// statistics and the state a run carries from one generation to the next. The state is plain
// data and everything the next generation depends on (population with scores, generation
// number, run seed, settings) is in it, so a run saved after generation k and resumed
// continues exactly as if unbroken.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evolve/evaluator.h"
#include "evolve/population.h"
#include "evolve/selection.h"
#include "evolve/swim_fitness.h"
#include "genome/creature.h"

namespace evo {

struct EvolutionSettings {
  int population = 60;
  int generations = 40;
  uint64_t seed = 1;
  bool phase_offsets = false;  // paper §9 phase-shift genes (off: paper-faithful)
  SwimTrial trial;             // steps, physics, fitness weights; the threshold is set per generation
  double cutoff_ratio = 0.2;   // quarter-time cut-off below 1/5 of the reference (paper)
  SelectionSettings selection;
};

// Each field against its row of evolve/settings_fields.h, then the rules that join fields; "" or
// the first problem naming the field ("population: 1 is outside [2, 100000]").
std::string validate_settings(const EvolutionSettings& s);

struct GenerationStats {
  int generation = 0;
  double best = 0.0, mean = 0.0, min = 0.0;  // fitness over the whole population
  int blowups = 0, cutoffs = 0;              // in the population of this generation
  int evaluations = 0;                       // simulations run (unchanged elites are not re-run)
  int reused = 0;                            // offspring scored from an identical earlier body
  // The best's speed as `evoquarium swim` measures it (kSpeedReportSeconds from rest, the
  // run's water), body lengths/s: fitness is distance, this is what a viewer sees.
  double best_bl_per_s = 0.0;
  double evals_per_s = 0.0;  // evaluations / evaluation wall time
  double seconds = 0.0;      // wall time of the generation
};

struct EvolutionState {
  EvolutionSettings settings;
  int generation = -1;                   // last completed generation; -1 before the first
  std::vector<Individual> population;    // that generation, evaluated
  std::vector<GenerationStats> history;  // one entry per completed generation
  // Generation 0 breeds on from these instead of random genomes (evolve --from; selection.h
  // initial_population). Read only for generation 0: after it the population holds them.
  std::vector<Genome> founders;
  bool finished() const { return generation + 1 >= settings.generations; }
};

// The quarter-time cut-off threshold for the generation after `previous` (the paper leaves
// "the previous generation's lowest fitness" open, docs/decisions.md; a lowest of 0 from a
// blow-up would switch the rule off, and a cut-off creature's partial score would ratchet it
// down). Reading chosen:
//   ratio x the lowest fitness among the previous generation's individuals that completed
//   the trial (neither blew up nor were cut off);
// 0 (no cut-off) when there is no previous generation (generation 0) or none completed.
double cutoff_threshold(const std::vector<Individual>& previous, double ratio);

EvolutionState start_evolution(const EvolutionSettings& s);

// Why a creature cannot found a run of `s` (EvolutionState::founders), as "FIELD: problem"
// ("physics: servo, the run breeds in muscle"), or "": it must have been bred in the run's
// physics and water and share its phase-offset switch, or generation 0 would mix worlds.
std::string founder_mismatch(const Creature& c, const EvolutionSettings& s);

// Thrown from an evaluation progress callback to abandon the generation under way; the state
// is left at the last completed generation.
struct EvaluationCancelled {};

// Makes and evaluates the next generation (generation 0: random genomes; later: selection
// and variation of the current one), appends its statistics and returns them. Elites whose
// score is complete keep it (the simulation is deterministic, re-running it would give the
// same bits), and so do offspring whose body is that of an individual of the previous
// generation (score_reuse.h); the rest are evaluated with the cut-off of cutoff_threshold(). Strong
// exception guarantee: if evaluation throws (e.g. EvaluationCancelled) the state is unchanged.
GenerationStats run_generation(EvolutionState& state, Evaluator& evaluator,
                               const std::function<void(size_t done, size_t total)>& on_progress = {});

GenerationStats population_stats(const std::vector<Individual>& pop, int generation);

// GenerationStats::best_bl_per_s of `pop` (its best by rank_population), swum in `sim`.
double best_speed_bl_per_s(const std::vector<Individual>& pop, const SimConfig& sim);

}  // namespace evo
