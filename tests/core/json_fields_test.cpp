#include "core/json_fields.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"

namespace evo {
namespace {

using Json = nlohmann::ordered_json;
using Field = JsonField<Json>;

// The whole message of the InputError that `read` throws, or "" when it throws none.
template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const Json kDoc = Json::parse(R"({
  "count": 12, "ratio": 0.25, "name": "darter", "on": true, "seed": 18446744073709551615,
  "settings": {"sim": {"dt": 0.01, "steps": 0}},
  "population": [{"weights": [0.5, -2]}, {"weights": [1, "x"]}]
})");
const std::string kFile = "c.json";

TEST(JsonFields, ReadsTypedValues) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(doc["count"].integer(2, 100000), 12);
  EXPECT_EQ(doc["count"].number(), 12.0);  // an integer is a number too
  EXPECT_EQ(doc["ratio"].number(0.0, 1.0), 0.25);
  EXPECT_EQ(doc["name"].string(), "darter");
  EXPECT_TRUE(doc["on"].boolean());
  EXPECT_EQ(doc["seed"].unsigned_integer(), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(doc["settings"]["sim"]["dt"].number(), 0.01);
  const Field pop = doc["population"];
  ASSERT_EQ(pop.array_size(2), 2u);
  EXPECT_EQ(pop[size_t(0)]["weights"][size_t(1)].number(), -2.0);
  EXPECT_EQ(pop[size_t(1)]["weights"][size_t(0)].path(), "population[1].weights[0]");
}

TEST(JsonFields, MissingFieldNamesItsFullPath) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(error_of([&] { doc["format"]; }), "c.json: format: missing");
  EXPECT_EQ(error_of([&] { doc["settings"]["sim"]["water_density"]; }), "c.json: settings.sim.water_density: missing");
  EXPECT_EQ(error_of([&] { doc["population"][size_t(2)]; }), "c.json: population[2]: missing");
}

TEST(JsonFields, OptionalFieldMayBeAbsentButNotMistyped) {
  const Field doc(kDoc, kFile);
  EXPECT_FALSE(doc["settings"].find("seed").has_value());
  const std::optional<Field> dt = doc["settings"]["sim"].find("dt");
  ASSERT_TRUE(dt.has_value());
  EXPECT_EQ(dt->path(), "settings.sim.dt");
  EXPECT_EQ(dt->number(), 0.01);
  EXPECT_EQ(error_of([&] { doc["count"].find("x"); }), "c.json: count: expected an object");
}

TEST(JsonFields, WrongTypeSaysWhatWasExpected) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(error_of([&] { doc["name"].number(); }), "c.json: name: expected a number");
  EXPECT_EQ(error_of([&] { doc["ratio"].integer(0, 1); }), "c.json: ratio: expected an integer");
  EXPECT_EQ(error_of([&] { doc["count"].string(); }), "c.json: count: expected a string");
  EXPECT_EQ(error_of([&] { doc["count"].boolean(); }), "c.json: count: expected true or false");
  EXPECT_EQ(error_of([&] { doc["ratio"].unsigned_integer(); }), "c.json: ratio: expected a non-negative integer");
  EXPECT_EQ(error_of([&] { doc["count"]["x"]; }), "c.json: count: expected an object");
  EXPECT_EQ(error_of([&] { doc["settings"].array_size(); }), "c.json: settings: expected an array");
  EXPECT_EQ(error_of([&] { doc["population"][size_t(1)]["weights"][size_t(1)].number(); }),
            "c.json: population[1].weights[1]: expected a number");
  const Json negative = Json::parse(R"({"id": -4})");
  EXPECT_EQ(error_of([&] { Field(negative, kFile)["id"].unsigned_integer(); }),
            "c.json: id: expected a non-negative integer");
}

TEST(JsonFields, OutOfRangeGivesTheValueAndTheBounds) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(error_of([&] { doc["count"].integer(2, 10); }), "c.json: count: 12 is outside [2, 10]");
  EXPECT_EQ(error_of([&] { doc["settings"]["sim"]["steps"].integer(1, 100); }),
            "c.json: settings.sim.steps: 0 is outside [1, 100]");
  // Doubles print as std::to_string does.
  EXPECT_EQ(error_of([&] { doc["ratio"].number(0.5, 1.0); }),
            "c.json: ratio: 0.250000 is outside [0.500000, 1.000000]");
  EXPECT_EQ(error_of([&] { doc["seed"].integer(0, 10); }), "c.json: seed: too large");
  EXPECT_EQ(error_of([&] { doc["population"].array_size(1); }), "c.json: population: 2 entries, at most 1");
}

TEST(JsonFields, NonFiniteNumbersAreRefused) {
  // JSON text cannot spell them, but a document built in code can hold them.
  const Json doc{{"speed", std::numeric_limits<double>::infinity()}, {"sim", {{"dt", NAN}}}};
  EXPECT_EQ(error_of([&] { Field(doc, kFile)["speed"].number(); }), "c.json: speed: not finite");
  EXPECT_EQ(error_of([&] { Field(doc, kFile)["sim"]["dt"].number(0.0, 1.0); }), "c.json: sim.dt: not finite");
}

TEST(JsonFields, ProblemsOfTheRootNameOnlyTheFile) {
  const Json list = Json::array({1, 2});
  EXPECT_EQ(error_of([&] { Field(list, kFile)["format"]; }), "c.json: expected an object");
  const std::string no_file;
  EXPECT_EQ(error_of([&] { Field(list, no_file)["format"]; }), "expected an object");
}

TEST(JsonFields, ValidatorProblemsAreNamedBelowTheObject) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(error_of([&] { doc["settings"].fail_member("population: 1 is outside [2, 100000]"); }),
            "c.json: settings.population: 1 is outside [2, 100000]");
  EXPECT_EQ(error_of([&] { doc.fail_member("dt: must be in (0, 0.1] s"); }), "c.json: dt: must be in (0, 0.1] s");
  EXPECT_EQ(error_of([&] { doc["name"].fail("not a brain training checkpoint"); }),
            "c.json: name: not a brain training checkpoint");
}

TEST(JsonFields, ReadsSortedKeyDocumentsAlike) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"b": {"a": [3]}})");
  const JsonField<nlohmann::json> root(doc, kFile);
  EXPECT_EQ(root["b"]["a"][size_t(0)].integer(0, 5), 3);
  EXPECT_EQ(error_of([&] { root["b"]["a"][size_t(0)].integer(4, 5); }), "c.json: b.a[0]: 3 is outside [4, 5]");
}

}  // namespace
}  // namespace evo
