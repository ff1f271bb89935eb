// The creature file: exact round trips, the reference fish, and one-line errors naming the
// file and the field for every kind of bad file.
#include "genome/creature_file.h"

#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "genome/expand.h"
#include "genome/operators.h"
#include "genome_test_util.h"
#include "scratch_dir.h"

namespace evo {
namespace {

using Json = nlohmann::ordered_json;
using test::same_genome;

const char* const kFile = "test.creature.json";

Creature sample_creature() {
  Rng rng(77);
  Creature c;
  c.name = "sample";
  c.fitness = 12.375;
  c.genome = random_genome(rng, true);
  BrainRecord b;
  b.name = "follow";
  b.hidden = 4;
  for (int i = 0; i < 30; ++i) b.weights.push_back(rng.normal() * std::pow(10.0, rng.integer(-12, 12)));
  b.trained_on = "s-curve";
  b.fitness = -3.25;
  c.brains = {b};
  return c;
}

void expect_same_creature(const Creature& a, const Creature& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_TRUE(same_genome(a.genome, b.genome));
  ASSERT_EQ(a.brains.size(), b.brains.size());
  for (size_t i = 0; i < a.brains.size(); ++i) {
    EXPECT_EQ(a.brains[i].name, b.brains[i].name);
    EXPECT_EQ(a.brains[i].hidden, b.brains[i].hidden);
    EXPECT_EQ(a.brains[i].weights, b.brains[i].weights);  // bit for bit
    EXPECT_EQ(a.brains[i].trained_on, b.brains[i].trained_on);
    EXPECT_EQ(a.brains[i].fitness, b.brains[i].fitness);
  }
}

TEST(CreatureFile, RoundTripIsExact) {
  for (int seed = 0; seed < 300; ++seed) {
    Rng rng(stream_seed(21, uint64_t(seed)));
    Creature c;
    c.name = "c";
    c.name += std::to_string(seed);
    c.fitness = rng.uniform() * 100.0;
    c.genome = random_genome(rng, seed % 2 == 0);
    for (int k = 0; k < 3; ++k) mutate(c.genome, rng);
    BrainRecord b;
    b.name = "brain";
    b.hidden = rng.integer(1, 40);
    // Awkward doubles: tiny, huge, negative zero, denormal, values with 17 significant digits.
    b.weights = {rng.normal(), -0.0, 5e-324, 1.7976931348623157e308, 0.1, 1.0 / 3.0, rng.uniform() * 1e-300};
    c.brains = {b};
    const std::string text = creature_to_json_text(c);
    const Creature back = creature_from_json_text(text, kFile);
    expect_same_creature(c, back);
    ASSERT_EQ(creature_to_json_text(back), text);
    EXPECT_TRUE(std::signbit(back.brains[0].weights[1]));
  }
}

TEST(CreatureFile, SaveAndLoadThroughAFile) {
  const test::ScratchDir dir("roundtrip");
  const std::string path = dir.file("x.creature.json");
  const Creature c = sample_creature();
  save_creature(path, c);
  expect_same_creature(c, load_creature(path));
  // A creature that would not load is not saved, and the old file stays.
  Creature bad = c;
  bad.genome.nodes[0].radius = 0.9;
  try {
    save_creature(path, bad);
    FAIL() << "saved an invalid creature";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("genome.nodes[0].radius: 0.9 is outside [0.1, 0.4]"), std::string::npos)
        << e.what();
  }
  expect_same_creature(c, load_creature(path));
  Creature nan_weight = c;
  nan_weight.brains[0].weights[3] = std::nan("");
  EXPECT_THROW(save_creature(path, nan_weight), InputError);
  EXPECT_THROW(save_creature("/nonexistent-dir/x.creature.json", c), InputError);
}

TEST(CreatureFile, PhasesAreKeptWhenUnused) {
  Creature c = sample_creature();
  c.genome.phase_offsets = false;
  c.genome.nodes[0].motor[1].phase = 0.375;
  const Creature back = creature_from_json_text(creature_to_json_text(c), kFile);
  EXPECT_FALSE(back.genome.phase_offsets);
  EXPECT_EQ(back.genome.nodes[0].motor[1].phase, 0.375);
}

TEST(CreatureFile, TheWaveGeneIsKeptAndAbsentMeansNone) {
  Creature c;
  c.genome.phase_offsets = true;
  c.genome.nodes = {test::node(0.6, 0.25), test::node(0.5, 0.2, 3)};
  c.genome.edges = {test::edge(0, 1), test::edge(1, 1)};
  c.genome.nodes[1].copy_phase = 0.8;
  const std::string text = creature_to_json_text(c);
  EXPECT_EQ(creature_from_json_text(text, kFile).genome.nodes[1].copy_phase, 0.8);
  // A node without a wave writes no field, so files from before the gene write back unchanged.
  Json doc = Json::parse(text);
  EXPECT_FALSE(doc["genome"]["nodes"][0].contains("copy_phase"));
  doc["genome"]["nodes"][1].erase("copy_phase");
  EXPECT_EQ(creature_from_json_text(doc.dump(), kFile).genome.nodes[1].copy_phase, 0.0);
}

TEST(CreatureFile, BrainsAreOptional) {
  Json doc = Json::parse(creature_to_json_text(sample_creature()));
  doc.erase("brains");
  EXPECT_TRUE(creature_from_json_text(doc.dump(), kFile).brains.empty());
}

TEST(CreatureFile, ABrainsLayoutIsKeptAndAbsentMeansThePapers) {
  Creature c = sample_creature();
  ASSERT_FALSE(c.brains.empty());
  EXPECT_EQ(Json::parse(creature_to_json_text(c))["brains"][0].count("layout"), 0u);  // older files read the same
  c.brains[0].layout = "bend";
  const std::string text = creature_to_json_text(c);
  EXPECT_EQ(Json::parse(text)["brains"][0]["layout"], "bend");
  EXPECT_EQ(creature_from_json_text(text, kFile).brains[0].layout, "bend");
}

TEST(CreatureFile, ThePhysicsAndWaterItWasBredInAreKept) {
  Creature c = sample_creature();
  EXPECT_EQ(c.physics, Physics::Muscle);
  EXPECT_EQ(c.drag, DragModel::Reactive);
  Json doc = Json::parse(creature_to_json_text(c));
  EXPECT_EQ(doc["physics"], "muscle");
  EXPECT_EQ(doc["drag"], "reactive");
  for (DragModel water : {DragModel::Paper, DragModel::Water}) {
    c.drag = water;
    const Creature back = creature_from_json_text(creature_to_json_text(c), kFile);
    EXPECT_EQ(back.physics, Physics::Muscle);
    EXPECT_EQ(back.drag, water);
  }
  // A muscle-era file without a water was bred in the drag-only water, before the reactive one.
  doc.erase("drag");
  EXPECT_EQ(creature_from_json_text(doc.dump(), kFile).drag, DragModel::Water);
}

TEST(CreatureFile, AFileWithoutAPhysicsStampIsServoEraAndIsWrittenBackAsItWas) {
  Json doc = Json::parse(creature_to_json_text(sample_creature()));
  doc.erase("physics");
  doc.erase("drag");
  Creature c = creature_from_json_text(doc.dump(), kFile);
  EXPECT_EQ(c.physics, Physics::Servo);
  EXPECT_EQ(c.drag, DragModel::CrossFlow);  // that era's default water
  EXPECT_EQ(Json::parse(creature_to_json_text(c)).count("physics"), 0u);
  EXPECT_EQ(Json::parse(creature_to_json_text(c)).count("drag"), 0u);
  doc["drag"] = "open-ends";
  c = creature_from_json_text(doc.dump(), kFile);
  EXPECT_EQ(c.drag, DragModel::OpenEnds);
  EXPECT_EQ(Json::parse(creature_to_json_text(c))["drag"], "open-ends");
  // The committed servo-era creatures: read and written back byte for byte.
  // Written by the program (fish is by hand); streak is kept as a test file since it retired.
  for (const char* name : {"assets/creatures/darter", "tests/evolve/data/streak", "assets/creatures/darter-follow"}) {
    const std::string path = std::string(EVQ_SOURCE_DIR) + "/" + name + ".creature.json";
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Creature old = creature_from_json_text(text, path);
    EXPECT_EQ(old.physics, Physics::Servo) << name;
    EXPECT_EQ(creature_to_json_text(old), text) << name;
  }
}

TEST(CreatureFile, TheReferenceFish) {
  // The hand-made reference fish (assets/creatures/fish.creature.json): it loads, has three
  // links, and survives a save and load unchanged.
  const std::string path = test::asset("creatures/fish.creature.json");
  const Creature fish = test::fish_creature();
  const BodyPlan plan = expand(fish.genome);
  ASSERT_EQ(plan.parts.size(), 3u);
  EXPECT_EQ(plan.dof(), dof_count(plan.parts[1].joint) + dof_count(plan.parts[2].joint));
  EXPECT_GT(body_length(plan), 0.7);
  expect_same_creature(fish, creature_from_json_text(creature_to_json_text(fish), path));
}

// Loads `text` and returns the error message ("" if it loaded).
std::string error_of(const std::string& text) {
  try {
    creature_from_json_text(text, kFile);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A valid document edited by `edit`, then loaded: the error must be one line, start with the
// file name, and contain `expected` (the field and the problem).
void expect_error(const std::function<void(Json&)>& edit, const std::string& expected) {
  Json doc = Json::parse(creature_to_json_text(sample_creature()));
  edit(doc);
  const std::string msg = error_of(doc.dump(1));
  EXPECT_EQ(msg.rfind(std::string(kFile) + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(expected), std::string::npos) << "got: " << msg << "\nwant: " << expected;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

void expect_text_error(const std::string& text, const std::string& expected) {
  const std::string msg = error_of(text);
  EXPECT_EQ(msg.rfind(std::string(kFile) + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(expected), std::string::npos) << "got: " << msg << "\nwant: " << expected;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_LT(msg.size(), 400u);
}

// Every bundled creature reads to the values its file holds: written back, the document equals
// the file's, number for number (compared with sorted keys, so key order does not matter).
TEST(CreatureFile, EveryBundledCreatureReadsToTheValuesInItsFile) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(EVQ_SOURCE_DIR) + "/assets/creatures")) {
    const std::string file = e.path().string();
    if (file.find(".creature.json") == std::string::npos) continue;
    const nlohmann::json written = nlohmann::json::parse(creature_to_json_text(load_creature(file)));
    EXPECT_EQ(written, nlohmann::json::parse(read_file(file))) << file;
    ++count;
  }
  EXPECT_GE(count, 10);
}

TEST(CreatureFileErrors, EmptyNotJsonNotAnObject) {
  expect_text_error("", "file is empty");
  expect_text_error(" \n\t\n", "file is empty");
  expect_text_error("[1, 2, 3]", "the top level is array, not an object");
  expect_text_error("42", "the top level is number");
  // Syntax errors give the line and column (of the offending token's last character, where
  // nlohmann's parser stops), and the field being read.
  expect_text_error("{\"format\": \"evoquarium-creature\",\n  \"version\": 1,\n  \"name\": \"x\" \"fitness\": 1}",
                    ": syntax error at line 3, column ");
  expect_text_error("{\"format\": \"evoquarium-creature\", \"version\": 1", "syntax error at line 1");
  expect_text_error("{\"genome\": {\"nodes\": [{\"length\": 0.5,}]}}",
                    "genome.nodes[0]: syntax error at line 1, column 38");
  expect_text_error("{\"name\": \"x\", \"name\": \"y\"}", "name: duplicate field");
}

TEST(CreatureFileErrors, BinaryGarbage) {
  Rng rng(9);
  for (int k = 0; k < 200; ++k) {
    std::string junk;
    const int n = rng.integer(1, 300);
    for (int i = 0; i < n; ++i) junk.push_back(char(rng.integer(0, 255)));
    if (k % 2) junk = "{\"name\": \"" + junk;  // garbage inside a string
    const std::string msg = error_of(junk);
    ASSERT_EQ(msg.rfind(std::string(kFile) + ": ", 0), 0u) << k;
    ASSERT_EQ(msg.find('\n'), std::string::npos) << k;
    for (const char ch : msg) ASSERT_TRUE(ch >= 0x20 && ch < 0x7f) << k << ": " << msg;
  }
  expect_text_error(std::string("\x7f"
                                "ELF\x02\x01\x01\0\0\0",
                                10),
                    "syntax error at line 1, column 1");
}

TEST(CreatureFileErrors, DeepNestingIsRefusedQuickly) {
  // A million '[' would cost nlohmann gigabytes to build; the guard stops at 32 levels.
  const std::string deep = "{\"name\": " + std::string(1000000, '[') + std::string(1000000, ']') + "}";
  expect_text_error(deep, "nested deeper than 32 levels");
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  expect_text_error(objects, "nested deeper than 32 levels");
}

TEST(CreatureFileErrors, FormatAndVersion) {
  expect_error([](Json& d) { d["format"] = "gltf"; }, "format: \"gltf\" is not \"evoquarium-creature\"");
  expect_error([](Json& d) { d.erase("format"); }, "format: missing");
  expect_error([](Json& d) { d["version"] = 2; }, "version: 2 is not supported (this program reads version 1)");
  expect_error([](Json& d) { d["version"] = "1"; }, "version: must be a whole number, not a string");
}

TEST(CreatureFileErrors, MissingFieldsAndWrongTypes) {
  expect_error([](Json& d) { d["genome"]["nodes"][0].erase("radius"); }, "genome.nodes[0].radius: missing");
  expect_error([](Json& d) { d.erase("genome"); }, "genome: missing");
  expect_error([](Json& d) { d["genome"]["edges"][0].erase("reflect"); }, "genome.edges[0].reflect: missing");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["radius"] = "big"; },
               "genome.nodes[0].radius: must be a number, not a string");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["radius"] = nullptr; },
               "genome.nodes[0].radius: must be a number, not null");
  expect_error([](Json& d) { d["genome"]["phase_offsets"] = 1; },
               "genome.phase_offsets: must be true or false, not a number");
  expect_error([](Json& d) { d["genome"]["nodes"] = Json::object(); }, "genome.nodes: must be an array, not an object");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["joint"] = "ball"; },
               "genome.nodes[0].joint: \"ball\" is not \"hinge\" or \"universal\"");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["recursion_limit"] = 1.5; },
               "genome.nodes[0].recursion_limit: must be a whole number, not 1.5");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["joint_range"] = {0.5}; },
               "genome.nodes[0].joint_range: 1 values, need 2");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["motors"][1]["points"] = {0.5, 0.1, 0, 0, 0, 0, 0}; },
               "genome.nodes[0].motors[1].points: 7 points, need 2 to 6");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["lenght"] = 0.5; }, "genome.nodes[0].lenght: unknown field");
  expect_error([](Json& d) { d["genome"]["edges"][0] = 3; }, "genome.edges[0]: must be an object, not a number");
}

TEST(CreatureFileErrors, OutOfRangeAndNonFinite) {
  expect_error([](Json& d) { d["genome"]["nodes"][0]["radius"] = 0.9; },
               "genome.nodes[0].radius: 0.9 is outside [0.1, 0.4]");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["length"] = 1e300; },
               "genome.nodes[0].length: 1e+300 is outside [0.2, 1]");
  expect_error([](Json& d) { d["genome"]["period"] = 0.1; }, "genome.period: 0.1 is outside [0.3, 1.2]");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["copy_phase"] = 1.5; },
               "genome.nodes[0].copy_phase: 1.5 is outside [0, 1)");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["copy_phase"] = "wave"; }, "genome.nodes[0].copy_phase");
  expect_error([](Json& d) { d["genome"]["edges"][0]["attach"] = -0.5; },
               "genome.edges[0].attach: -0.5 is outside [0, 1]");
  expect_error([](Json& d) { d["genome"]["nodes"][0]["motors"][0]["points"][1] = 1.5; },
               "genome.nodes[0].motors[0].points[1]: 1.5 is outside [-1, 1]");
  expect_error([](Json& d) { d["genome"]["edges"][0]["to"] = 99; }, "genome.edges[0].to: 99 is outside [0, ");
  expect_error([](Json& d) { d["genome"]["root"] = -1; }, "genome.root: -1 is outside [0, ");
  expect_error([](Json& d) { d["genome"]["root"] = 18446744073709551615ull; },
               "genome.root: 18446744073709551615 is outside [0, ");
  // JSON has no NaN or infinity; an overflowing literal is how a file says it.
  expect_text_error(
      "{\"format\": \"evoquarium-creature\", \"version\": 1, \"genome\": {\"nodes\": [{\"radius\": 1e999}]}}",
      "genome.nodes[0].radius: syntax error at line 1, column 85: number overflow parsing '1e999'");
  expect_text_error("{\"format\": \"evoquarium-creature\", \"version\": 1, \"fitness\": -1e400}",
                    "fitness: syntax error");
}

TEST(CreatureFileErrors, AbsurdStructure) {
  expect_error([](Json& d) { d["genome"]["nodes"][0]["recursion_limit"] = 1000000000; },
               "genome.nodes[0].recursion_limit: 1000000000 is outside [1, 4]");
  expect_error(
      [](Json& d) {
        Json& nodes = d["genome"]["nodes"];
        while (nodes.size() < 11) nodes.push_back(nodes[0]);
      },
      "genome.nodes: 11 nodes, need 1 to 10");
  expect_error(
      [](Json& d) {
        Json& edges = d["genome"]["edges"];
        while (edges.size() < 21) edges.push_back(edges[0]);
      },
      "genome.edges: 21 edges, at most 20");
  expect_error([](Json& d) { d["genome"]["nodes"] = Json::array(); }, "genome.nodes: 0 nodes, need 1 to 10");
  expect_error([](Json& d) { d["genome"]["edges"] = Json::array(); }, "genome.nodes[1]: not reachable from the root");
  expect_error(
      [](Json& d) {
        d["genome"]["nodes"] = Json::array({d["genome"]["nodes"][0]});
        d["genome"]["edges"] = Json::array();
      },
      "genome.edges: the genome expands to 1 links, need at least 3");
}

TEST(CreatureFileErrors, Brains) {
  expect_error([](Json& d) { d["brains"].push_back(d["brains"][0]); },
               "brains[1].name: \"follow\" is already the name of brains[0]");
  expect_text_error("{\"format\": \"evoquarium-creature\", \"version\": 1, \"brains\": [{\"weights\": [0.5, 1e999]}]}",
                    "brains[0].weights[1]: syntax error");
  expect_error([](Json& d) { d["brains"][0]["weights"][2] = "x"; },
               "brains[0].weights[2]: must be a number, not a string");
  expect_error([](Json& d) { d["brains"][0]["weights"][2] = nullptr; },
               "brains[0].weights[2]: must be a number, not null");
  expect_error([](Json& d) { d["brains"][0]["name"] = ""; }, "brains[0].name: must not be empty");
  expect_error([](Json& d) { d["brains"][0]["hidden"] = -3; }, "brains[0].hidden: -3 is outside [0, 4096]");
  expect_error([](Json& d) { d["brains"] = Json::object(); }, "brains: must be an array, not an object");
}

TEST(CreatureFileErrors, UnknownWater) {
  expect_error([](Json& d) { d["drag"] = "honey"; },
               "drag: \"honey\" is not \"reactive\", \"paper\", \"water\", \"crossflow\" or \"open-ends\"");
  expect_error([](Json& d) { d["drag"] = 2; }, "drag: must be a string, not a number");
}

TEST(CreatureFileErrors, WatersAndPhysicsThatDoNotGoTogether) {
  expect_error([](Json& d) { d["drag"] = "crossflow"; }, "drag: \"crossflow\" is a servo-era water");
  expect_error(
      [](Json& d) {
        d["physics"] = "servo";
        d["drag"] = "water";
      },
      "drag: \"water\" needs \"physics\": \"muscle\"");
  expect_error(
      [](Json& d) {
        d["physics"] = "servo";
        d["drag"] = "reactive";
      },
      "drag: \"reactive\" needs \"physics\": \"muscle\"");
  expect_error([](Json& d) { d["physics"] = "steam"; }, "physics: \"steam\" is not \"muscle\" or \"servo\"");
}

TEST(CreatureFileErrors, MissingFileNamesIt) {
  try {
    load_creature("/nonexistent/fish.creature.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/fish.creature.json: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace evo
