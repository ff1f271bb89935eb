#pragma once
// Reading a parsed JSON document field by field: the one reader of every JSON file the program
// reads (creatures, paths, both stages' checkpoints; docs/formats.md). A JsonField is a value
// together with its path from the root ("population[3].result.steps"), so every read that fails
// throws one InputError line "SOURCE: PATH: problem", e.g.
// "fish.creature.json: genome.nodes[0].radius: must be a number, not a string". Each kind of
// failure has one wording, given below. It works on nlohmann::json (keys sorted) and
// nlohmann::ordered_json (keys in file order, as parse_json_guarded gives).
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace evo {

// Holds references: the document and the source name must outlive every field read from them.
template <class Json>
class JsonField {
 public:
  // The root of a document read from `source` (a file name); its path is empty, so a problem
  // with the root itself names only the file.
  JsonField(const Json& root, const std::string& source) : JsonField(root, std::string(), source) {}

  const Json& value() const { return value_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }

  // Throws InputError "SOURCE: PATH: problem".
  [[noreturn]] void fail(const std::string& problem) const;
  // For a validator's "FIELD: problem" about a member of this object:
  // throws "SOURCE: PATH.FIELD: problem".
  [[noreturn]] void fail_member(const std::string& field_and_problem) const;

  // A member that must be there: "PATH: must be an object, not a number" when this is no
  // object, "PATH.key: missing" when it is absent.
  JsonField operator[](const char* key) const;
  // A member that may be left out: nullopt when absent; "must be an object" as above.
  std::optional<JsonField> find(const char* key) const;
  // This is an object with no members but `known`: "PATH.key: unknown field" for the first
  // other one (a misspelt key would otherwise be ignored and the real one reported missing, or
  // worse, defaulted).
  void only_fields(std::initializer_list<const char*> known) const;

  // The "format" and "version" members every file read back carries (docs/formats.md), read
  // first so that another kind of file or a newer version says so: "format: \"gltf\" is not
  // \"evoquarium-creature\"", "version: 4 is not supported (this program reads version 3)" (or
  // "versions 2 to 3"). Returns the version.
  int format_and_version(const char* format, int oldest, int newest) const;

  // The entry count of an array: "PATH: must be an array, not an object".
  size_t array_size() const;
  // Also "PATH: N NOUN, need LO to HI" ("need LO" when LO == HI, "at most HI" when LO is 0),
  // NOUN what the entries are ("nodes", "points").
  size_t array_size(size_t lo, size_t hi, const char* noun) const;
  // Entry i of an array, at "PATH[i]": "must be an array" as above, "PATH[i]: missing" past the end.
  JsonField operator[](size_t i) const;

  double number() const;                      // "must be a number, not a string", "must be a finite number"
  double number(double lo, double hi) const;  // also "X is outside [LO, HI]" (shortest round-trip digits)
  // "must be a whole number, not 1.5", "X is outside [LO, HI]" (X as written, even beyond int64).
  int integer(int lo, int hi) const;
  uint64_t unsigned_integer() const;  // "must be a non-negative whole number, not -4"
  bool boolean() const;               // "must be true or false, not a number"
  std::string string() const;         // "must be a string, not a number"

 private:
  JsonField(const Json& value, std::string path, const std::string& source)
      : value_(value), path_(std::move(path)), source_(source) {}

  const Json& value_;
  std::string path_;
  const std::string& source_;
};

// A string from a file as a message shows it: quoted, one printable line, at most 40 characters.
std::string in_quotes(const std::string& s);

extern template class JsonField<nlohmann::json>;
extern template class JsonField<nlohmann::ordered_json>;

}  // namespace evo
