#pragma once
// Shared by the tests that walk a settings table (core/settings_table.h): a field's edges, the
// allowed values at its ends and the nearest refused ones beyond, and a settings value with
// every field away from its default, to follow a round trip; and the walk of a table's bounds
// through a validator and a file reader.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/settings_table.h"

namespace evo::test {

struct Edge {
  double inside, outside;
};

template <class S>
Edge low_edge(const SettingField<S>& f) {
  const Bounds& b = f.bounds;
  if (f.kind == FieldKind::Integer) return {b.lo, b.lo - 1};
  return b.lo_open ? Edge{std::nextafter(b.lo, b.hi), b.lo} : Edge{b.lo, std::nextafter(b.lo, -HUGE_VAL)};
}

template <class S>
Edge high_edge(const SettingField<S>& f) {
  const Bounds& b = f.bounds;
  if (f.kind == FieldKind::Integer) return {b.hi, b.hi + 1};
  return b.hi_open ? Edge{std::nextafter(b.hi, b.lo), b.hi} : Edge{b.hi, std::nextafter(b.hi, HUGE_VAL)};
}

// Sets a bounded field (Integer or Number) to v.
template <class S>
void set_field(const SettingField<S>& f, S& s, double v) {
  if (f.kind == FieldKind::Integer) f.integer_at(s) = int(v);
  else f.number_at(s) = v;
}

// The value of a bounded field (Integer or Number).
template <class S>
double field_value(const SettingField<S>& f, const S& s) {
  S& m = const_cast<S&>(s);  // the accessors only read here
  return f.kind == FieldKind::Integer ? double(f.integer_at(m)) : f.number_at(m);
}

// Every field but the choices moved off its default, inside its bounds (37 % of the way up;
// a flipped flag; a seed above 2^63), so a field a writer or reader left out comes back changed.
template <class S>
void move_every_field(const SettingTable<S>& table, S& s) {
  for (const SettingField<S>& f : table) {
    const Bounds& b = f.bounds;
    switch (f.kind) {
      case FieldKind::Integer: f.integer_at(s) = int(b.lo + std::floor(0.37 * (b.hi - b.lo))); break;
      case FieldKind::Number: f.number_at(s) = b.bounded() ? b.lo + 0.37 * (b.hi - b.lo) : 1.25; break;
      case FieldKind::Unsigned: f.unsigned_at(s) = std::numeric_limits<uint64_t>::max() - 7; break;
      case FieldKind::Boolean: f.boolean_at(s) = !f.boolean_at(s); break;
      case FieldKind::Choice: break;
    }
  }
}

// Every field of `back` equals that of `s`, named on failure.
template <class S>
void expect_same_fields(const SettingTable<S>& table, const S& s, const S& back) {
  S& a = const_cast<S&>(s);  // the accessors only read here
  S& b = const_cast<S&>(back);
  for (const SettingField<S>& f : table) {
    switch (f.kind) {
      case FieldKind::Integer: EXPECT_EQ(f.integer_at(b), f.integer_at(a)) << f.name; break;
      case FieldKind::Number: EXPECT_EQ(f.number_at(b), f.number_at(a)) << f.name; break;
      case FieldKind::Unsigned: EXPECT_EQ(f.unsigned_at(b), f.unsigned_at(a)) << f.name; break;
      case FieldKind::Boolean: EXPECT_EQ(f.boolean_at(b), f.boolean_at(a)) << f.name; break;
      case FieldKind::Choice: EXPECT_STREQ(f.choice_name(b), f.choice_name(a)) << f.name; break;
    }
  }
}

// Field `f` set to v in a settings object as the checkpoints write it ("a.b": member b of a).
template <class Json, class S>
void set_in_json(Json& settings, const SettingField<S>& f, double v) {
  const std::string name = f.name;
  const size_t dot = name.find('.');
  Json& slot = dot == std::string::npos ? settings[name] : settings[name.substr(0, dot)][name.substr(dot + 1)];
  if (f.kind == FieldKind::Integer) slot = static_cast<long long>(v);
  else slot = v;
}

inline bool one_line(const std::string& m) { return m.find('\n') == std::string::npos; }

// How a walk reaches the code under test.
template <class S>
struct BoundsWalk {
  // The settings with row f at v (and any other field a rule joining fields needs moved).
  std::function<S(const SettingField<S>&, double)> at;
  std::function<std::string(const S&)> validate;  // "" or "NAME: problem"
  // The reader's message for a file of `settings` with row f then written as v ("" if it reads).
  std::function<std::string(const SettingField<S>&, const S& settings, double v)> read;
  std::string file_prefix;  // what the reader's messages start with before NAME: "cp.json: settings."
};

// Every bounded row of `table`: at each end the value passes the validator and the reader; the
// nearest value beyond is refused by both in one line naming the row and its bounds
// ("NAME: X is outside [LO, HI]"). Rows of any finite number: infinity and NaN refused by the
// validator. Returns how many bounded rows were walked.
template <class S>
int walk_bounds(const SettingTable<S>& table, const BoundsWalk<S>& w) {
  int walked = 0;
  for (const SettingField<S>& f : table) {
    if (f.kind != FieldKind::Integer && f.kind != FieldKind::Number) continue;
    if (!f.bounds.bounded()) {
      for (double bad : {HUGE_VAL, std::nan("")})
        EXPECT_EQ(w.validate(w.at(f, bad)).rfind(std::string(f.name) + ": must be a finite number", 0), 0u) << f.name;
      continue;
    }
    EXPECT_TRUE(std::isfinite(f.bounds.lo) && std::isfinite(f.bounds.hi)) << f.name;
    for (const Edge& e : {low_edge(f), high_edge(f)}) {
      const S inside = w.at(f, e.inside);
      EXPECT_EQ(w.validate(inside), "") << f.name << " = " << e.inside;
      EXPECT_EQ(w.read(f, inside, e.inside), "") << f.name << " = " << e.inside;
      const std::string refused = w.validate(w.at(f, e.outside));
      EXPECT_EQ(refused.rfind(std::string(f.name) + ": ", 0), 0u) << refused;
      EXPECT_NE(refused.find(" is outside " + f.bounds.text()), std::string::npos) << refused;
      EXPECT_TRUE(one_line(refused)) << refused;
      const std::string unread = w.read(f, inside, e.outside);
      EXPECT_EQ(unread.rfind(w.file_prefix + f.name + ": ", 0), 0u) << unread;
      EXPECT_NE(unread.find(" is outside " + f.bounds.text()), std::string::npos) << unread;
      EXPECT_TRUE(one_line(unread)) << unread;
    }
    ++walked;
  }
  return walked;
}

}  // namespace evo::test
