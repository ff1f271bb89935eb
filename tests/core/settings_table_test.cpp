// core/settings_table.h on a toy settings struct: bounds with open and closed ends, the
// messages naming the field, and a table writing and reading a JSON object (nested members,
// fields written only when set, optional fields, fields read only with another).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/settings_table.h"

namespace evo {
namespace {

TEST(Bounds, OpenAndClosedEndsAndNonFiniteValues) {
  const Bounds b = above(0, 4);  // (0, 4]
  EXPECT_FALSE(b.contains(0.0));
  EXPECT_TRUE(b.contains(std::nextafter(0.0, 1.0)));
  EXPECT_TRUE(b.contains(4.0));
  EXPECT_FALSE(b.contains(std::nextafter(4.0, 5.0)));
  EXPECT_FALSE(b.contains(std::nan("")));
  EXPECT_EQ(b.text(), "(0, 4]");
  EXPECT_EQ(below(0, 1).text(), "[0, 1)");
  EXPECT_EQ(closed(0.1, 100).text(), "[0.1, 100]");
  EXPECT_FALSE(any_finite().contains(HUGE_VAL));
  EXPECT_TRUE(any_finite().contains(-1e300));
  EXPECT_FALSE(any_finite().bounded());
}

TEST(Bounds, TheClampGivesTheNearestAllowedValue) {
  EXPECT_EQ(closed(2, 100000).clamp(1), 2);
  EXPECT_EQ(closed(2, 100000).clamp(100001), 100000);
  EXPECT_EQ(closed(2, 100000).clamp(5000), 5000);
  EXPECT_EQ(below(0, 1).clamp(1.0), std::nextafter(1.0, 0.0));
  EXPECT_EQ(above(0, 4).clamp(-3.0), std::nextafter(0.0, 4.0));
  EXPECT_EQ(closed(0, 1000).clamp(std::nan("")), 0.0);
  EXPECT_EQ(closed(0, 1000).clamp(0.25), 0.25);
}

struct Toy {
  int count = 3;
  double rate = 0.5;
  uint64_t seed = 1;
  bool fast = false;
  int mode = 0;  // 0 "slow", 1 "quick"
  struct {
    double radius = 0.0, speed = 1.0;
  } aim;
};
using F = SettingField<Toy>;

const SettingTable<Toy>& toy_fields() {
  static const SettingTable<Toy> table = {
      F::integer("count", closed(1, 10), [](Toy& t) -> int& { return t.count; }).cli("--count"),
      F::number("rate", above(0, 1), [](Toy& t) -> double& { return t.rate; }).in("Hz"),
      F::unsigned_integer("seed", [](Toy& t) -> uint64_t& { return t.seed; }),
      F::boolean("fast", [](Toy& t) -> bool& { return t.fast; })
          .written_when([](const Toy& t) { return t.fast; })
          .optional(),
      F::choice(
          "mode", [](const Toy& t) { return t.mode ? "quick" : "slow"; },
          [](const std::string& n, Toy& t) {
            if (n != "slow" && n != "quick") return false;
            t.mode = n == "quick";
            return true;
          },
          [] { return std::string("\"slow\" or \"quick\""); })
          .optional([](Toy& t) { t.mode = 1; }),  // files before the choice ran quick
      F::number("aim.radius", closed(0, 100), [](Toy& t) -> double& { return t.aim.radius; })
          .written_when([](const Toy& t) { return t.aim.radius > 0.0; })
          .with("aim"),
      F::number("aim.speed", above(0, 100), [](Toy& t) -> double& { return t.aim.speed; })
          .written_when([](const Toy& t) { return t.aim.radius > 0.0; })
          .with("aim"),
  };
  return table;
}

using Json = nlohmann::ordered_json;

Toy read(const Json& j) {
  Toy t;
  read_setting_fields(toy_fields(), JsonField<Json>(j, "toy.json"), t);
  return t;
}
std::string read_problem(const Json& j) {
  try {
    read(j);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(SettingsTable, ChecksNameTheFieldTheValueAndTheBounds) {
  Toy t;
  EXPECT_EQ(check_setting_fields(toy_fields(), t), "");
  t.rate = 0.0;
  EXPECT_EQ(check_setting_fields(toy_fields(), t), "rate: 0 is outside (0, 1] Hz");
  t = Toy{};
  t.count = 11;
  EXPECT_EQ(check_setting_fields(toy_fields(), t), "count: 11 is outside [1, 10]");
  EXPECT_EQ(setting_field(toy_fields(), "count").option, std::string("--count"));
  EXPECT_THROW(setting_field(toy_fields(), "counts"), std::logic_error);
}

TEST(SettingsTable, WritesInTableOrderAndLeavesOutWhatIsNotSet) {
  Toy t;
  EXPECT_EQ(setting_fields_json<Json>(toy_fields(), t).dump(), R"({"count":3,"rate":0.5,"seed":1,"mode":"slow"})");
  t.fast = true;
  t.aim.radius = 2.0;
  EXPECT_EQ(setting_fields_json<Json>(toy_fields(), t).dump(),
            R"({"count":3,"rate":0.5,"seed":1,"fast":true,"mode":"slow","aim":{"radius":2.0,"speed":1.0}})");
}

TEST(SettingsTable, ReadsBackWhatItWrote) {
  Toy t;
  t.count = 7;
  t.rate = 0.25;
  t.seed = 18446744073709551615u;
  t.fast = true;
  t.mode = 1;
  t.aim.radius = 3.5;
  t.aim.speed = 0.75;
  const Toy back = read(setting_fields_json<Json>(toy_fields(), t));
  EXPECT_EQ(back.count, 7);
  EXPECT_EQ(back.rate, 0.25);
  EXPECT_EQ(back.seed, t.seed);
  EXPECT_TRUE(back.fast);
  EXPECT_EQ(back.mode, 1);
  EXPECT_EQ(back.aim.radius, 3.5);
  EXPECT_EQ(back.aim.speed, 0.75);
}

TEST(SettingsTable, EachFieldCopiesComparesAndWritesItsOwnValueAlone) {
  Toy given;
  given.count = 7;
  given.rate = 0.1;
  given.seed = 18446744073709551615u;
  given.fast = true;
  given.mode = 1;
  given.aim.speed = 0.75;
  given.aim.radius = 20.0;  // whole: in full, not 2e+01
  const std::vector<std::string> texts = {"7", "0.1", "18446744073709551615", "true", "quick", "20", "0.75"};
  ASSERT_EQ(toy_fields().size(), texts.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    const F& f = toy_fields()[i];
    EXPECT_EQ(f.value_text(given), texts[i]) << f.name;
    Toy t;
    EXPECT_FALSE(f.same(t, given)) << f.name;
    f.copy(given, t);
    EXPECT_TRUE(f.same(t, given)) << f.name;
    // Only this field moved: every other one still holds the default.
    for (const F& other : toy_fields()) {
      if (&other == &f) continue;
      EXPECT_TRUE(other.same(t, Toy{})) << f.name << " moved " << other.name;
    }
  }
}

TEST(SettingsTable, AbsentFieldsAreMissingOrOlderFilesValues) {
  const Json full = setting_fields_json<Json>(toy_fields(), Toy{});
  Json j = full;
  j.erase("mode");
  EXPECT_EQ(read(j).mode, 1);  // what files before the choice ran with
  j.erase("fast");
  EXPECT_FALSE(read(j).fast);  // the struct's default
  j.erase("count");
  EXPECT_EQ(read_problem(j), "toy.json: count: missing");
  j = full;
  j["aim"] = Json::object();  // the group there: its members are required
  EXPECT_EQ(read_problem(j), "toy.json: aim.radius: missing");
}

TEST(SettingsTable, ReadingRefusesValuesOutsideTheBoundsAndUnknownChoices) {
  Json j = setting_fields_json<Json>(toy_fields(), Toy{});
  j["rate"] = 1.5;
  EXPECT_EQ(read_problem(j), "toy.json: rate: 1.5 is outside (0, 1] Hz");
  j["rate"] = 0.5;
  j["count"] = 0;
  EXPECT_EQ(read_problem(j), "toy.json: count: 0 is outside [1, 10]");
  j["count"] = 3;
  j["mode"] = "warp";
  EXPECT_EQ(read_problem(j), "toy.json: mode: \"warp\" is not \"slow\" or \"quick\"");
  j["mode"] = "slow";
  j["aim"] = {{"radius", 1.0}, {"speed", 0.0}};
  EXPECT_EQ(read_problem(j), "toy.json: aim.speed: 0 is outside (0, 100]");
}

}  // namespace
}  // namespace evo
