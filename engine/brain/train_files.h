#pragma once
// Files of a stage-2 training run directory:
//   DIR/checkpoint.json      {"format": "evoquarium-brain-checkpoint", "version": 1,
//                             "course_hash", "dof", "hidden", "settings": {...},
//                             "generation", "check_time",
//                             "population": [{"weights", "evaluated", "evaluated_check_time",
//                                             "result": {...}}], "history": [{...}]}
//   DIR/generations.csv      one row per completed generation (kTrainCsvHeader)
//   DIR/best.creature.json   the input creature with the best brain added (or replacing the
//                            brain of the same name): one body carries several brains.
// No generator state is stored: every draw comes from stream_seed(seed, generation, slot),
// so the settings, the generation number and the scored population determine the rest of the
// run, and a resumed run ends bit for bit where an unbroken one would. Doubles are written so
// they read back exactly. All writes are atomic.
#include <cstdint>
#include <string>
#include <vector>

#include "brain/trainer.h"
#include "genome/creature.h"

namespace evo {

// 2: results say "strayed", rows "stayed"; 3: settings say curriculum_* and layout (a version
// 2 checkpoint still loads, as the paper's form).
inline constexpr int kBrainCheckpointVersion = 3;

// FNV-1a over everything of a course a run depends on (placed body, torso, body length,
// path): resuming on another creature or path is refused.
uint64_t course_hash(const FollowCourse& course);

// FNV-1a over every chromosome's weights and every result's bits: equal hashes mean the same
// population, bit for bit (the stage-2 twin of evolve/checkpoint.h's population_hash).
uint64_t brain_population_hash(const std::vector<BrainIndividual>& pop);

std::string train_checkpoint_to_json_text(const TrainState& st, uint64_t course_hash);
// Throws InputError "SOURCE: FIELD: problem". `course_hash` receives the stored hash.
TrainState train_checkpoint_from_json_text(const std::string& text, const std::string& source, uint64_t* course_hash);
TrainState load_train_checkpoint(const std::string& file, uint64_t* course_hash);

inline constexpr const char* kTrainCsvHeader =
    "generation,best,mean,median,normal,heading_failures,blowups,check_time_s,best_mean_distance_bl,"
    "best_progress,evaluations,stayed";
std::string train_generations_csv(const std::vector<TrainGenerationStats>& history);

// The chromosome to save (TrainState::saved(): the champion, else the best of the last
// completed generation) as a brain record.
BrainRecord best_brain_record(const TrainState& st, const std::string& name, const std::string& trained_on);

// `base` with `brain` appended, or replacing the brain of the same name (kept in place).
Creature creature_with_brain(Creature base, const BrainRecord& brain);

// Index of the brain called `name` in c.brains, -1 if none.
int find_brain(const Creature& c, const std::string& name);

// Writes DIR/checkpoint.json, DIR/generations.csv and DIR/best.creature.json (creating DIR).
void write_train_files(const std::string& dir, const TrainState& st, uint64_t course_hash, const Creature& base,
                       const std::string& brain_name, const std::string& trained_on);

}  // namespace evo
