#pragma once
// Reading a parsed JSON document field by field. A JsonField is a value together with its path
// from the root ("population[3].result.steps"), so every read that fails throws one InputError
// line "SOURCE: PATH: problem", e.g. "c.json: settings.population: 1 is outside [2, 100000]".
// The checkpoint readers of both stages use it; it works on nlohmann::json (keys sorted) and
// nlohmann::ordered_json (keys in file order, as parse_json_guarded gives).
#include <cstddef>
#include <cstdint>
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

  // A member that must be there: "PATH: expected an object" when this is no object,
  // "PATH.key: missing" when it is absent.
  JsonField operator[](const char* key) const;
  // A member that may be left out: nullopt when absent; "expected an object" as above.
  std::optional<JsonField> find(const char* key) const;

  // The entry count of an array: "expected an array", "N entries, at most MAX".
  size_t array_size(size_t max = std::numeric_limits<size_t>::max()) const;
  // Entry i of an array, at "PATH[i]": "expected an array", "PATH[i]: missing" past the end.
  JsonField operator[](size_t i) const;

  double number() const;                      // "expected a number", "not finite"
  double number(double lo, double hi) const;  // also "X is outside [LO, HI]"
  // "expected an integer", "too large" (beyond int64), "X is outside [LO, HI]".
  int integer(int lo, int hi) const;
  uint64_t unsigned_integer() const;  // "expected a non-negative integer"
  bool boolean() const;               // "expected true or false"
  std::string string() const;         // "expected a string"

 private:
  JsonField(const Json& value, std::string path, const std::string& source)
      : value_(value), path_(std::move(path)), source_(source) {}

  const Json& value_;
  std::string path_;
  const std::string& source_;
};

extern template class JsonField<nlohmann::json>;
extern template class JsonField<nlohmann::ordered_json>;

}  // namespace evo
