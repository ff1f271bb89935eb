#pragma once
// A settings struct described once, field by field, as MuJoCo's mjxmacro lists mjModel's
// members once for every use (docs/decisions.md, One table per settings struct). Per field: its
// name in the checkpoint, its kind, its bounds and unit, the command-line option that sets it
// and where it lives in the struct. The one table drives writing and reading the checkpoint's
// settings, the per-field checks of the validator, the command line's range checks and the
// GUI's clamps, so no two of them can disagree on a bound or leave a field out.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_fields.h"
#include "core/number_text.h"

namespace evo {

// The values a field allows: an interval, each end closed or open, always finite numbers.
struct Bounds {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool lo_open = false, hi_open = false;

  bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
  bool contains(double x) const {
    return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  // "[2, 100000]", "(0, 4]", "[0, 1)": whole numbers in full, others in the shortest digits
  // that read back as the same double.
  std::string text() const {
    std::string t(lo_open ? "(" : "[");
    return t.append(end_text(lo)).append(", ").append(end_text(hi)).append(hi_open ? ")" : "]");
  }
  static std::string end_text(double x) {
    return std::abs(x) < 1e15 && x == std::floor(x) ? std::to_string((long long)x) : shortest_decimal(x);
  }
  // The closest allowed value for the GUI's clamp: an open end gives way to the nearest double
  // inside it, NaN to the lower end.
  double clamp(double x) const {
    const double l = lo_open ? std::nextafter(lo, hi) : lo;
    const double h = hi_open ? std::nextafter(hi, lo) : hi;
    return std::isnan(x) ? l : x < l ? l : x > h ? h : x;
  }
  int clamp(int x) const { return x < lo ? int(lo) : x > hi ? int(hi) : x; }
};

constexpr Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Bounds above(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
constexpr Bounds below(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
constexpr Bounds any_finite() { return {}; }

enum class FieldKind : uint8_t { Integer, Unsigned, Number, Boolean, Choice };

// One field of settings struct S. Made by the named constructors below and refined by the
// chained setters, e.g.
//   F::number("steer.power", above(0, kMaxSteerPower), AT(trial.steer.power)).with("steer").optional()
template <class S>
struct SettingField {
  // The checkpoint's key; "a.b" is member b of the object a. It is also the FIELD of every
  // message ("steer.power: 5 is outside (0, 4]").
  const char* name = "";
  FieldKind kind = FieldKind::Number;
  Bounds bounds;            // Integer (whole ends) and Number
  const char* unit = "";    // after the bounds in messages and help: "s", "BL/s"
  const char* option = "";  // the command-line option that sets it, "" for none

  // Where the value lives: the one of these that matches `kind`.
  int& (*integer_at)(S&) = nullptr;
  uint64_t& (*unsigned_at)(S&) = nullptr;
  double& (*number_at)(S&) = nullptr;
  bool& (*boolean_at)(S&) = nullptr;
  const char* (*choice_name)(const S&) = nullptr;          // Choice: the value's name
  bool (*choice_parse)(const std::string&, S&) = nullptr;  // false for an unknown name
  std::string (*choice_list)() = nullptr;                  // the names, for "is not ..."

  // Written only when written_if(s) (null: always), so files written before the field existed
  // keep their bytes when it holds its neutral value.
  bool (*written_if)(const S&) = nullptr;
  // Read only when the settings object has the key `only_with` (null: always): the members of
  // an optional group ("steer") or of a later version ("curriculum_paths").
  const char* only_with = nullptr;
  // May be absent; then `if_absent` sets what older files ran with (null: the struct's default).
  bool may_be_absent = false;
  void (*if_absent)(S&) = nullptr;

  static SettingField integer(const char* name, Bounds b, int& (*at)(S&)) {
    SettingField f = make(name, FieldKind::Integer);
    f.bounds = b;
    f.integer_at = at;
    return f;
  }
  static SettingField unsigned_integer(const char* name, uint64_t& (*at)(S&)) {
    SettingField f = make(name, FieldKind::Unsigned);
    f.unsigned_at = at;
    return f;
  }
  static SettingField number(const char* name, Bounds b, double& (*at)(S&)) {
    SettingField f = make(name, FieldKind::Number);
    f.bounds = b;
    f.number_at = at;
    return f;
  }
  static SettingField boolean(const char* name, bool& (*at)(S&)) {
    SettingField f = make(name, FieldKind::Boolean);
    f.boolean_at = at;
    return f;
  }
  static SettingField choice(const char* name, const char* (*name_of)(const S&), bool (*parse)(const std::string&, S&),
                             std::string (*list)()) {
    SettingField f = make(name, FieldKind::Choice);
    f.choice_name = name_of;
    f.choice_parse = parse;
    f.choice_list = list;
    return f;
  }

  SettingField in(const char* u) const { return set(&SettingField::unit, u); }
  SettingField cli(const char* o) const { return set(&SettingField::option, o); }
  SettingField written_when(bool (*p)(const S&)) const { return set(&SettingField::written_if, p); }
  SettingField with(const char* key) const { return set(&SettingField::only_with, key); }
  SettingField optional(void (*absent)(S&) = nullptr) const {
    SettingField f = *this;
    f.may_be_absent = true;
    f.if_absent = absent;
    return f;
  }

  // The value, read. The accessors take the settings by reference so that one pointer per
  // row serves reading and writing; reading through them does not modify, so this is the one
  // place that lends them a const object.
  int integer_of(const S& s) const { return integer_at(const_cast<S&>(s)); }
  uint64_t unsigned_of(const S& s) const { return unsigned_at(const_cast<S&>(s)); }
  double number_of(const S& s) const { return number_at(const_cast<S&>(s)); }
  bool boolean_of(const S& s) const { return boolean_at(const_cast<S&>(s)); }

  // Brings the value within the bounds (the GUI's fields; kinds with bounds only), so a field
  // offers exactly what the engine accepts.
  void clamp(S& s) const {
    if (kind == FieldKind::Integer) integer_at(s) = bounds.clamp(integer_at(s));
    if (kind == FieldKind::Number) number_at(s) = bounds.clamp(number_at(s));
  }

  // Sets this field of `to` to its value in `from` (an option given, over a recipe's settings).
  void copy(const S& from, S& to) const {
    switch (kind) {
      case FieldKind::Integer: integer_at(to) = integer_of(from); break;
      case FieldKind::Unsigned: unsigned_at(to) = unsigned_of(from); break;
      case FieldKind::Number: number_at(to) = number_of(from); break;
      case FieldKind::Boolean: boolean_at(to) = boolean_of(from); break;
      case FieldKind::Choice: choice_parse(choice_name(from), to); break;
    }
  }
  // The value as the messages write it: whole numbers in full, others in the shortest digits
  // that read back as the same double (as Bounds::text), a choice by its name.
  std::string value_text(const S& s) const {
    switch (kind) {
      case FieldKind::Integer: return std::to_string(integer_of(s));
      case FieldKind::Unsigned: return std::to_string(unsigned_of(s));
      case FieldKind::Number: return Bounds::end_text(number_of(s));
      case FieldKind::Boolean: return boolean_of(s) ? "true" : "false";
      case FieldKind::Choice: return choice_name(s);
    }
    return "";
  }
  // Whether `a` and `b` hold the same value of this field (numbers compared exactly).
  bool same(const S& a, const S& b) const {
    switch (kind) {
      case FieldKind::Integer: return integer_of(a) == integer_of(b);
      case FieldKind::Unsigned: return unsigned_of(a) == unsigned_of(b);
      case FieldKind::Number: return number_of(a) == number_of(b);
      case FieldKind::Boolean: return boolean_of(a) == boolean_of(b);
      case FieldKind::Choice: return std::string(choice_name(a)) == choice_name(b);
    }
    return false;
  }

  // "" if the value is allowed, else "X is outside BOUNDS UNIT" (kinds with bounds only).
  std::string problem(const S& s) const {
    if (kind != FieldKind::Integer && kind != FieldKind::Number) return "";
    const double x = kind == FieldKind::Integer ? double(integer_of(s)) : number_of(s);
    if (bounds.contains(x)) return "";
    const std::string shown = kind == FieldKind::Integer ? std::to_string(integer_of(s)) : shortest_decimal(x);
    if (!bounds.bounded()) return std::string("must be a finite number, not ").append(shown);
    std::string outside = shown + " is outside " + bounds.text();
    return *unit ? outside.append(" ").append(unit) : outside;
  }
  // The same, naming the field: "steer.power: 5 is outside (0, 4]".
  std::string check(const S& s) const {
    const std::string p = problem(s);
    return p.empty() ? p : std::string(name).append(": ").append(p);
  }

 private:
  static SettingField make(const char* name, FieldKind kind) {
    SettingField f;
    f.name = name;
    f.kind = kind;
    return f;
  }
  template <class M, class V>
  SettingField set(M member, V v) const {
    SettingField f = *this;
    f.*member = v;
    return f;
  }
};

template <class S>
using SettingTable = std::vector<SettingField<S>>;

// The field called `name`; a name not in the table is a programming error (std::logic_error).
template <class S>
const SettingField<S>& setting_field(const SettingTable<S>& table, const std::string& name) {
  for (const SettingField<S>& f : table)
    if (name == f.name) return f;
  throw std::logic_error("no setting field " + name);
}

// The first field outside its bounds, as SettingField::check says it; "" when none is.
template <class S>
std::string check_setting_fields(const SettingTable<S>& table, const S& s) {
  for (const SettingField<S>& f : table)
    if (std::string problem = f.check(s); !problem.empty()) return problem;
  return "";
}

namespace settings_table_detail {
inline std::string head(const char* name) {
  const std::string n = name;
  const size_t dot = n.find('.');
  return dot == std::string::npos ? std::string() : n.substr(0, dot);
}
inline std::string tail(const char* name) {
  const std::string n = name;
  const size_t dot = n.find('.');
  return dot == std::string::npos ? n : n.substr(dot + 1);
}
}  // namespace settings_table_detail

// The settings as a JSON object, field by field in table order (the order an ordered_json
// keeps; nlohmann::json sorts the keys itself).
template <class Json, class S>
Json setting_fields_json(const SettingTable<S>& table, const S& s) {
  using namespace settings_table_detail;
  Json j = Json::object();
  for (const SettingField<S>& f : table) {
    if (f.written_if && !f.written_if(s)) continue;
    const std::string group = head(f.name);
    Json& slot = group.empty() ? j[tail(f.name)] : j[group][tail(f.name)];
    switch (f.kind) {
      case FieldKind::Integer: slot = f.integer_of(s); break;
      case FieldKind::Unsigned: slot = f.unsigned_of(s); break;
      case FieldKind::Number: slot = f.number_of(s); break;
      case FieldKind::Boolean: slot = f.boolean_of(s); break;
      case FieldKind::Choice: slot = f.choice_name(s); break;
    }
  }
  return j;
}

// Reads every field of the table from the settings object `j` into `s` (which holds the
// defaults), checking each against its bounds: InputError "SOURCE: PATH.NAME: problem" with the
// wording of core/json_fields.h, a value outside its bounds as SettingField::check says it.
template <class Json, class S>
void read_setting_fields(const SettingTable<S>& table, const JsonField<Json>& j, S& s) {
  using namespace settings_table_detail;
  for (const SettingField<S>& f : table) {
    if (f.only_with && !j.find(f.only_with)) continue;
    const std::string group = head(f.name), key = tail(f.name);
    const JsonField<Json> parent = group.empty() ? j : j[group.c_str()];
    const std::optional<JsonField<Json>> found = parent.find(key.c_str());
    if (!found) {
      if (!f.may_be_absent) parent[key.c_str()];  // throws "PATH.KEY: missing"
      if (f.if_absent) f.if_absent(s);
      continue;
    }
    const JsonField<Json>& v = *found;
    switch (f.kind) {
      case FieldKind::Integer: f.integer_at(s) = v.integer(int(f.bounds.lo), int(f.bounds.hi)); break;
      case FieldKind::Unsigned: f.unsigned_at(s) = v.unsigned_integer(); break;
      case FieldKind::Number: {
        f.number_at(s) = v.number();
        if (const std::string problem = f.problem(s); !problem.empty()) v.fail(problem);
        break;
      }
      case FieldKind::Boolean: f.boolean_at(s) = v.boolean(); break;
      case FieldKind::Choice: {
        const std::string name = v.string();
        if (!f.choice_parse(name, s)) v.fail(in_quotes(name) + " is not " + f.choice_list());
        break;
      }
    }
  }
}

}  // namespace evo
