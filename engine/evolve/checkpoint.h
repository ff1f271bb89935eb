#pragma once
// Saving and resuming a stage-1 run, and its result files.
//   checkpoint.json: {"format": "evoquarium-evolution-checkpoint", "version": 1,
//     "settings": {...every EvolutionSettings field...}, "generation": k,
//     "population": [{"id", "pinned", "removed", "origin", "parent_a", "parent_b",
//                     "evaluated", "fitness", "blew_up", "cut_off", "steps",
//                     "creature": <a creature file object, genome inside>}],
//     "history": [{"generation", "best", ...}]}
// No generator state is stored: every random draw comes from stream_seed(seed, generation,
// slot), so the settings, the generation number and the scored population determine the rest
// of the run. Doubles are written so they read back bit for bit.
#include <cstdint>
#include <string>

#include "evolve/evolution.h"
#include "genome/creature.h"

namespace evo {

inline constexpr int kCheckpointVersion = 1;

std::string checkpoint_to_json_text(const EvolutionState& st);
// Throws InputError "SOURCE: FIELD: problem" for anything malformed.
EvolutionState checkpoint_from_json_text(const std::string& text, const std::string& source_name);

void save_checkpoint(const std::string& path, const EvolutionState& st);  // atomic
EvolutionState load_checkpoint(const std::string& path);

// generations.csv: the header line, then one row per completed generation. `evaluations` are
// the simulations run, `reused` the offspring scored from an identical body (score_reuse.h),
// `best_bl_per_s` the best's speed in body lengths per second (GenerationStats).
inline constexpr const char* kGenerationsCsvHeader =
    "generation,best,mean,min,blowups,cutoffs,evals_per_s,seconds,evaluations,reused,best_bl_per_s";
std::string generations_csv(const std::vector<GenerationStats>& history);

// An individual as a Creature: name "gen<G>-<B>-<S>" (generation G of the file, and the
// generation B and slot S it was born in, its id), genome and fitness set, in the run's
// physics and water.
Creature individual_creature(const Individual& ind, int generation, const SimConfig& sim);

// Files of a run directory after each generation: DIR/checkpoint.json, DIR/generations.csv,
// DIR/best.creature.json (all atomic). Creates DIR if needed.
void write_generation_files(const std::string& dir, const EvolutionState& st);
// DIR/population/000.creature.json ...: the `count` best (not removed), best first.
void write_population_files(const std::string& dir, const EvolutionState& st, int count);

// FNV-1a over every genome (as its creature JSON) and the bits of every score: equal hashes
// mean the same population, bit for bit.
uint64_t population_hash(const std::vector<Individual>& pop);

}  // namespace evo
