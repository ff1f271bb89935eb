#include "core/json_fields.h"

#include <cmath>

#include "core/error.h"

namespace evo {

namespace {

template <class T>
std::string outside(T x, T lo, T hi) {
  return std::to_string(x) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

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
  if (!value_.is_object()) fail("expected an object");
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
size_t JsonField<Json>::array_size(size_t max) const {
  if (!value_.is_array()) fail("expected an array");
  if (value_.size() > max) fail(std::to_string(value_.size()) + " entries, at most " + std::to_string(max));
  return value_.size();
}

template <class Json>
JsonField<Json> JsonField<Json>::operator[](size_t i) const {
  const JsonField entry(value_, path_ + "[" + std::to_string(i) + "]", source_);
  if (i >= array_size()) entry.fail("missing");
  return JsonField(value_[i], entry.path_, source_);
}

template <class Json>
double JsonField<Json>::number() const {
  if (!value_.is_number()) fail("expected a number");
  const double x = value_.template get<double>();
  if (!std::isfinite(x)) fail("not finite");
  return x;
}

template <class Json>
double JsonField<Json>::number(double lo, double hi) const {
  const double x = number();
  if (x < lo || x > hi) fail(outside(x, lo, hi));
  return x;
}

template <class Json>
int JsonField<Json>::integer(int lo, int hi) const {
  if (!value_.is_number_integer()) fail("expected an integer");
  if (value_.is_number_unsigned() && value_.template get<uint64_t>() > uint64_t(INT64_MAX)) fail("too large");
  const int64_t x = value_.template get<int64_t>();
  if (x < lo || x > hi) fail(outside(x, int64_t(lo), int64_t(hi)));
  return int(x);
}

template <class Json>
uint64_t JsonField<Json>::unsigned_integer() const {
  if (!value_.is_number_unsigned() && !(value_.is_number_integer() && value_.template get<int64_t>() >= 0))
    fail("expected a non-negative integer");
  return value_.template get<uint64_t>();
}

template <class Json>
bool JsonField<Json>::boolean() const {
  if (!value_.is_boolean()) fail("expected true or false");
  return value_.template get<bool>();
}

template <class Json>
std::string JsonField<Json>::string() const {
  if (!value_.is_string()) fail("expected a string");
  return value_.template get<std::string>();
}

template class JsonField<nlohmann::json>;
template class JsonField<nlohmann::ordered_json>;

}  // namespace evo
