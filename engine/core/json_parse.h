#pragma once
// Guarded JSON parsing for the files the program reads. nlohmann's own parser would build any
// nesting depth (a file of a million '[' costs gigabytes) and reports errors by byte offset
// only; this one stops at a nesting limit, rejects duplicate keys, and says where the error
// is both as line/column and as the field being read ("genome.nodes[2].radius"). Every JSON file
// the program reads goes through it, then through JsonField (core/json_fields.h).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace evo {

struct JsonParseResult {
  nlohmann::ordered_json value;
  bool ok = false;
  std::string field;    // e.g. "genome.nodes[2].radius"; empty at the top level
  std::string problem;  // one line, e.g. "syntax error at line 3, column 7: unexpected '}'"
};

inline constexpr int kMaxJsonDepth = 32;

JsonParseResult parse_json_guarded(const std::string& text, int max_depth = kMaxJsonDepth);
// parse_json_guarded, or InputError "SOURCE: FIELD: problem" when the text is no JSON document.
nlohmann::ordered_json parse_json_document(const std::string& text, const std::string& source);

// One printable line: control characters and non-ASCII bytes become '?', long text is cut.
std::string printable(const std::string& s, size_t max_chars = 80);

}  // namespace evo
