#include "core/json_fields.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "core/error.h"
#include "core/json_parse.h"
#include "core/number_text.h"

namespace evo {

namespace {

// What a value is, for "must be X, not WHAT": "a string", "null", "true", "an array".
template <class Json>
std::string what_it_is(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return v.template get<bool>() ? "true" : "false";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "binary data";
}

std::string outside(const std::string& x, const std::string& lo, const std::string& hi) {
  return x + " is outside [" + lo + ", " + hi + "]";
}

}  // namespace

std::string in_quotes(const std::string& s) { return '"' + printable(s, 40) + '"'; }

template <class Json>
void JsonField<Json>::fail(const std::string& problem) const {
  throw InputError(input_message(source_, path_, problem));
}

template <class Json>
void JsonField<Json>::fail_member(const std::string& field_and_problem) const {
  throw InputError(input_message(source_, "", path_.empty() ? field_and_problem : path_ + "." + field_and_problem));
}

template <class Json>
std::optional<JsonField<Json>> JsonField<Json>::find(const char* key) const {
  if (!value_.is_object()) fail("must be an object, not " + what_it_is(value_));
  const auto it = value_.find(key);
  if (it == value_.end()) return std::nullopt;
  return JsonField(*it, path_.empty() ? key : path_ + "." + key, source_);
}

template <class Json>
JsonField<Json> JsonField<Json>::operator[](const char* key) const {
  if (std::optional<JsonField> member = find(key)) return *member;
  JsonField(value_, path_.empty() ? key : path_ + "." + key, source_).fail("missing");
}

template <class Json>
void JsonField<Json>::only_fields(std::initializer_list<const char*> known) const {
  if (!value_.is_object()) fail("must be an object, not " + what_it_is(value_));
  for (const auto& [key, member] : value_.items()) {
    bool found = false;
    for (const char* name : known) found = found || key == name;
    if (!found) {
      const std::string shown = printable(key, 40);
      JsonField(member, path_.empty() ? shown : path_ + "." + shown, source_).fail("unknown field");
    }
  }
}

template <class Json>
int JsonField<Json>::format_and_version(const char* format, int oldest, int newest) const {
  const JsonField format_field = (*this)["format"];
  if (const std::string name = format_field.string(); name != format)
    format_field.fail(in_quotes(name) + " is not " + in_quotes(format));
  const JsonField version_field = (*this)["version"];
  const int version = version_field.integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  if (version < oldest || version > newest)
    version_field.fail(std::to_string(version) + " is not supported (this program reads " +
                       (oldest == newest ? "version " + std::to_string(newest)
                                         : "versions " + std::to_string(oldest) + " to " + std::to_string(newest)) +
                       ")");
  return version;
}

template <class Json>
size_t JsonField<Json>::array_size() const {
  if (!value_.is_array()) fail("must be an array, not " + what_it_is(value_));
  return value_.size();
}

template <class Json>
size_t JsonField<Json>::array_size(size_t lo, size_t hi, const char* noun) const {
  const size_t n = array_size();
  if (n >= lo && n <= hi) return n;
  const std::string count = std::to_string(n) + " " + noun;
  if (lo == 0) fail(count + ", at most " + std::to_string(hi));
  fail(count + ", need " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)));
}

template <class Json>
JsonField<Json> JsonField<Json>::operator[](size_t i) const {
  const JsonField entry(value_, path_ + "[" + std::to_string(i) + "]", source_);
  if (i >= array_size()) entry.fail("missing");
  return JsonField(value_[i], entry.path_, source_);
}

template <class Json>
double JsonField<Json>::number() const {
  if (!value_.is_number()) fail("must be a number, not " + what_it_is(value_));
  const double x = value_.template get<double>();
  if (!std::isfinite(x)) fail("must be a finite number");
  return x;
}

template <class Json>
double JsonField<Json>::number(double lo, double hi) const {
  const double x = number();
  if (x < lo || x > hi) fail(outside(shortest_decimal(x), shortest_decimal(lo), shortest_decimal(hi)));
  return x;
}

template <class Json>
int JsonField<Json>::integer(int lo, int hi) const {
  if (!value_.is_number_integer())
    fail("must be a whole number, not " + (value_.is_number() ? value_.dump() : what_it_is(value_)));
  // An unsigned value beyond int64 is out of any int range too; it is shown as written.
  const bool huge = value_.is_number_unsigned() && value_.template get<uint64_t>() > uint64_t(INT64_MAX);
  const int64_t x = huge ? INT64_MAX : value_.template get<int64_t>();
  if (x < lo || x > hi) fail(outside(value_.dump(), std::to_string(lo), std::to_string(hi)));
  return int(x);
}

template <class Json>
uint64_t JsonField<Json>::unsigned_integer() const {
  if (!value_.is_number_unsigned() && !(value_.is_number_integer() && value_.template get<int64_t>() >= 0))
    fail("must be a non-negative whole number, not " + (value_.is_number() ? value_.dump() : what_it_is(value_)));
  return value_.template get<uint64_t>();
}

template <class Json>
bool JsonField<Json>::boolean() const {
  if (!value_.is_boolean()) fail("must be true or false, not " + what_it_is(value_));
  return value_.template get<bool>();
}

template <class Json>
std::string JsonField<Json>::string() const {
  if (!value_.is_string()) fail("must be a string, not " + what_it_is(value_));
  return value_.template get<std::string>();
}

template class JsonField<nlohmann::json>;
template class JsonField<nlohmann::ordered_json>;

}  // namespace evo
