#pragma once
// Shared by the tests that walk a settings table (core/settings_table.h): a field's edges, the
// allowed values at its ends and the nearest refused ones beyond, and a settings value with
// every field away from its default, to follow a round trip.
#include <cmath>
#include <cstdint>
#include <limits>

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

}  // namespace evo::test
