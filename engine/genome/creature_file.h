#pragma once
// The creature file: versioned JSON (see README "File formats").
//   {"format": "evoquarium-creature", "version": 1, "name": ..., "fitness": ..., ["drag": ...,]
//    "genome": {"root", "period", "phase_offsets", "nodes": [...], "edges": [...]},
//    "brains": [{"name", "hidden", "weights": [...], "trained_on", "fitness"}]}
// Saving then loading gives back exactly the same values (doubles round-trip).
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "genome/creature.h"

namespace evo {

inline constexpr int kCreatureFormatVersion = 1;

// Throws InputError "FILE: FIELD: problem" for anything malformed: not JSON, wrong types,
// missing fields, values outside limits.h, non-finite numbers, unknown version, a genome that
// does not expand to 3-10 links, absurd sizes, deep nesting, binary garbage.
Creature load_creature(const std::string& path);
Creature creature_from_json_text(const std::string& text, const std::string& source_name);

// Atomic write (temporary file, then rename). Throws InputError on an unwritable path.
void save_creature(const std::string& path, const Creature& c);
std::string creature_to_json_text(const Creature& c);
// The document creature_to_json_text prints, for files that embed creatures (checkpoints):
// they take it as it is instead of printing and parsing a text per creature.
nlohmann::ordered_json creature_to_json(const Creature& c);

}  // namespace evo
