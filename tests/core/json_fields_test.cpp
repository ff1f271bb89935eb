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
  ASSERT_EQ(pop.array_size(), 2u);
  EXPECT_EQ(pop.array_size(1, 2, "individuals"), 2u);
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
  EXPECT_EQ(error_of([&] { doc["count"].find("x"); }), "c.json: count: must be an object, not a number");
}

TEST(JsonFields, WrongTypeSaysWhatWasExpectedAndWhatWasFound) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(error_of([&] { doc["name"].number(); }), "c.json: name: must be a number, not a string");
  EXPECT_EQ(error_of([&] { doc["ratio"].integer(0, 1); }), "c.json: ratio: must be a whole number, not 0.25");
  EXPECT_EQ(error_of([&] { doc["name"].integer(0, 1); }), "c.json: name: must be a whole number, not a string");
  EXPECT_EQ(error_of([&] { doc["count"].string(); }), "c.json: count: must be a string, not a number");
  EXPECT_EQ(error_of([&] { doc["count"].boolean(); }), "c.json: count: must be true or false, not a number");
  EXPECT_EQ(error_of([&] { doc["on"].number(); }), "c.json: on: must be a number, not true");
  EXPECT_EQ(error_of([&] { doc["ratio"].unsigned_integer(); }),
            "c.json: ratio: must be a non-negative whole number, not 0.25");
  EXPECT_EQ(error_of([&] { doc["count"]["x"]; }), "c.json: count: must be an object, not a number");
  EXPECT_EQ(error_of([&] { doc["settings"].array_size(); }), "c.json: settings: must be an array, not an object");
  EXPECT_EQ(error_of([&] { doc["population"][size_t(1)]["weights"][size_t(1)].number(); }),
            "c.json: population[1].weights[1]: must be a number, not a string");
  const Json odd = Json::parse(R"({"id": -4, "gone": null, "list": [1]})");
  EXPECT_EQ(error_of([&] { Field(odd, kFile)["id"].unsigned_integer(); }),
            "c.json: id: must be a non-negative whole number, not -4");
  EXPECT_EQ(error_of([&] { Field(odd, kFile)["gone"].string(); }), "c.json: gone: must be a string, not null");
  EXPECT_EQ(error_of([&] { Field(odd, kFile)["list"].boolean(); }),
            "c.json: list: must be true or false, not an array");
}

TEST(JsonFields, OnlyKnownFieldsAreAllowed) {
  const Field doc(kDoc, kFile);
  doc["settings"]["sim"].only_fields({"dt", "steps"});  // all known: no error
  EXPECT_EQ(error_of([&] { doc["settings"]["sim"].only_fields({"dt"}); }), "c.json: settings.sim.steps: unknown field");
  EXPECT_EQ(error_of([&] {
              doc.only_fields({"count", "ratio", "name", "on", "seed", "population"});
            }),
            "c.json: settings: unknown field");
  EXPECT_EQ(error_of([&] { doc["count"].only_fields({"x"}); }), "c.json: count: must be an object, not a number");
  // A key is printed as one short printable line, whatever it holds.
  const Json odd = Json::parse("{\"a\\nb\": 1}");
  EXPECT_EQ(error_of([&] { Field(odd, kFile).only_fields({}); }), "c.json: a?b: unknown field");
}

TEST(JsonFields, ArraySizesOutsideTheirRangeNameTheCountAndTheRange) {
  const Field doc(kDoc, kFile);
  const Field pop = doc["population"];
  EXPECT_EQ(error_of([&] { pop.array_size(3, 10, "individuals"); }), "c.json: population: 2 individuals, need 3 to 10");
  EXPECT_EQ(error_of([&] { pop.array_size(1, 1, "individuals"); }), "c.json: population: 2 individuals, need 1");
  EXPECT_EQ(error_of([&] { pop.array_size(0, 1, "individuals"); }), "c.json: population: 2 individuals, at most 1");
  EXPECT_EQ(error_of([&] { doc["name"].array_size(0, 1, "names"); }), "c.json: name: must be an array, not a string");
}

TEST(JsonFields, FormatAndVersionComeFirstAndSayWhatIsRead) {
  const Json doc = Json::parse(R"({"format": "evoquarium-creature", "version": 3})");
  const Field root(doc, kFile);
  EXPECT_EQ(root.format_and_version("evoquarium-creature", 2, 3), 3);
  EXPECT_EQ(error_of([&] { root.format_and_version("evoquarium-brain-checkpoint", 1, 1); }),
            R"(c.json: format: "evoquarium-creature" is not "evoquarium-brain-checkpoint")");
  EXPECT_EQ(error_of([&] { root.format_and_version("evoquarium-creature", 1, 1); }),
            "c.json: version: 3 is not supported (this program reads version 1)");
  EXPECT_EQ(error_of([&] { root.format_and_version("evoquarium-creature", 1, 2); }),
            "c.json: version: 3 is not supported (this program reads versions 1 to 2)");
  EXPECT_EQ(error_of([&] { Field(kDoc, kFile).format_and_version("x", 1, 1); }), "c.json: format: missing");
  // A name from a file is shown quoted, on one short printable line.
  EXPECT_EQ(in_quotes("a\tb"), "\"a?b\"");
  EXPECT_EQ(in_quotes(std::string(50, 'x')), "\"" + std::string(40, 'x') + "...\"");
}

TEST(JsonFields, OutOfRangeGivesTheValueAndTheBounds) {
  const Field doc(kDoc, kFile);
  EXPECT_EQ(error_of([&] { doc["count"].integer(2, 10); }), "c.json: count: 12 is outside [2, 10]");
  EXPECT_EQ(error_of([&] { doc["settings"]["sim"]["steps"].integer(1, 100); }),
            "c.json: settings.sim.steps: 0 is outside [1, 100]");
  // Doubles print with the fewest digits that read back as the same value.
  EXPECT_EQ(error_of([&] { doc["ratio"].number(0.5, 1.0); }), "c.json: ratio: 0.25 is outside [0.5, 1]");
  EXPECT_EQ(error_of([&] { doc["ratio"].number(0.5, 1e12); }), "c.json: ratio: 0.25 is outside [0.5, 1e+12]");
  // Beyond int64 the value is shown as written.
  EXPECT_EQ(error_of([&] { doc["seed"].integer(0, 10); }), "c.json: seed: 18446744073709551615 is outside [0, 10]");
}

TEST(JsonFields, NonFiniteNumbersAreRefused) {
  // JSON text cannot spell them, but a document built in code can hold them.
  const Json doc{{"speed", std::numeric_limits<double>::infinity()}, {"sim", {{"dt", NAN}}}};
  EXPECT_EQ(error_of([&] { Field(doc, kFile)["speed"].number(); }), "c.json: speed: must be a finite number");
  EXPECT_EQ(error_of([&] { Field(doc, kFile)["sim"]["dt"].number(0.0, 1.0); }),
            "c.json: sim.dt: must be a finite number");
}

TEST(JsonFields, ProblemsOfTheRootNameOnlyTheFile) {
  const Json list = Json::array({1, 2});
  EXPECT_EQ(error_of([&] { Field(list, kFile)["format"]; }), "c.json: must be an object, not an array");
  const std::string no_file;
  EXPECT_EQ(error_of([&] { Field(list, no_file)["format"]; }), "must be an object, not an array");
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
