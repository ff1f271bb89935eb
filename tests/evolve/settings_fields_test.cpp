// Stage 1's field table (evolve/settings_fields.h) walked field by field: each bound is accepted
// and the value just outside it refused, with one line naming the field, by validate_settings and
// by the checkpoint reader alike; every field survives a checkpoint round trip; and the
// checkpoint's settings keep the bytes of the writer that listed its fields by hand.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "evolve/checkpoint.h"
#include "evolve/settings_fields.h"
#include "setting_edges.h"

namespace evo {
namespace {

using S = EvolutionSettings;
using F = SettingField<S>;
using test::expect_same_fields;
using test::high_edge;
using test::low_edge;
using test::move_every_field;
using test::set_field;

// The steering group is written only when the term is on: on here, so the reader sees it.
S base_settings() {
  S s;
  s.trial.steer.radius_bl = 2.0;
  return s;
}

// The other fields a bound needs to pass the rules that join fields (validate_settings).
void make_room(const F& f, double v, S& s) {
  const std::string name = f.name;
  if (name == "reproduction") s.selection.crossover = 1.0 - v;
  if (name == "crossover") s.selection.reproduction = 1.0 - v;
  if (name == "steer.settle_seconds") s.trial.steer.seconds = 120.0;
  if (name == "steer.seconds") s.trial.steer.settle_seconds = 0.0;
}

// A checkpoint of no generation yet whose settings hold `s`, field `f` then set to `v` in the text.
std::string checkpoint_with(const S& s, const F& f, double v) {
  nlohmann::json doc = nlohmann::json::parse(checkpoint_to_json_text(start_evolution(s)));
  test::set_in_json(doc["settings"], f, v);
  return doc.dump(1);
}

// The reader's message for `text`, "" if it reads.
std::string read_problem(const std::string& text) {
  try {
    checkpoint_from_json_text(text, "cp.json");
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(EvolutionFields, EveryBoundIsAcceptedAndJustBeyondItRefusedByValidatorAndReader) {
  test::BoundsWalk<S> w;
  w.at = [](const F& f, double v) {
    S s = base_settings();
    make_room(f, f.bounds.clamp(v), s);  // for the nearest allowed value: beyond it, the row alone is wrong
    set_field(f, s, v);
    return s;
  };
  w.validate = validate_settings;
  w.read = [](const F& f, const S& s, double v) {
    S room = s;  // the row written at its base value first, so the steering group is written
    set_field(f, room, test::field_value(f, base_settings()));
    return read_problem(checkpoint_with(room, f, v));
  };
  w.file_prefix = "cp.json: settings.";
  EXPECT_GE(test::walk_bounds(evolution_fields(), w), 19);  // population ... sim.quick_iterations
}

TEST(EvolutionFields, TheRulesJoiningFieldsStillRefuseWhatEachBoundAllows) {
  S s;
  s.selection.reproduction = 0.6;
  s.selection.crossover = 0.5;
  EXPECT_EQ(validate_settings(s).rfind("reproduction: ", 0), 0u);
  s = S{};
  s.trial.steer.settle_seconds = 5.0;  // 6 s leave less than three 0.5 s samples after it
  EXPECT_EQ(validate_settings(s).rfind("steer.seconds: must leave three samples", 0), 0u);
  s = S{};
  s.trial.params.max_cost_of_transport = 0.3;
  s.trial.sim.physics = Physics::Servo;
  EXPECT_EQ(validate_settings(s), "max_cost_of_transport: needs muscle physics (servo motors report no work)");
}

TEST(EvolutionFields, EveryFieldSurvivesTheCheckpoint) {
  // Every field away from its default (and inside its bounds): a field the writer left out, or
  // the reader, would come back as the default.
  S s;
  move_every_field(evolution_fields(), s);
  s.trial.sim.drag_model = DragModel::Paper;
  s.trial.sim.stepper = Stepper::QuickStep;
  ASSERT_EQ(validate_settings(s), "");
  const S back = checkpoint_from_json_text(checkpoint_to_json_text(start_evolution(s)), "cp.json").settings;
  expect_same_fields(evolution_fields(), s, back);
}

// The settings part of a checkpoint's text: from its key to its closing brace.
std::string settings_text(const S& s) {
  const std::string t = checkpoint_to_json_text(start_evolution(s));
  const size_t from = t.find("\n \"settings\": {") + 1;
  return t.substr(from, t.find("\n }", from) + 3 - from);
}

// Written by the hand-listed writer the table replaced (evoquarium evolve --population 2
// --generations 1 --steps 10, then with --steer-radius 2 --steer-power 1 --steer-samples 2
// --max-cost-of-transport 0.3 --fitness body-lengths): the table writes the same bytes, the
// fields that are written only when set left out as before.
TEST(EvolutionFields, TheCheckpointKeepsItsBytes) {
  S s;
  s.population = 2;
  s.generations = 1;
  s.trial.steps = 10;
  EXPECT_EQ(settings_text(s), R"( "settings": {
  "crossover": 0.3,
  "cutoff_fraction": 0.25,
  "cutoff_ratio": 0.2,
  "elite_fraction": 0.2,
  "generations": 1,
  "k_a": 0.5,
  "k_b": 1.0,
  "mutation_strength": 1.0,
  "phase_offsets": false,
  "population": 2,
  "reproduction": 0.4,
  "seed": 1,
  "sim": {
   "drag": "reactive",
   "dt": 0.01,
   "max_distance": 10000.0,
   "max_joint_separation": 0.5,
   "max_joint_speed": 15.0,
   "max_speed": 50.0,
   "max_spin": 200.0,
   "physics": "muscle",
   "quick_iterations": 20,
   "self_collision": true,
   "stepper": "step",
   "water_density": 1000.0
  },
  "steps": 10,
  "tournament_win": 0.9
 })");
  s.trial.steer.radius_bl = 2.0;
  s.trial.steer.power = 1.0;
  s.trial.steer.samples = 2;
  s.trial.params.max_cost_of_transport = 0.3;
  s.trial.params.in_body_lengths = true;
  EXPECT_EQ(settings_text(s), R"( "settings": {
  "crossover": 0.3,
  "cutoff_fraction": 0.25,
  "cutoff_ratio": 0.2,
  "elite_fraction": 0.2,
  "fitness_in_body_lengths": true,
  "generations": 1,
  "k_a": 0.5,
  "k_b": 1.0,
  "max_cost_of_transport": 0.3,
  "mutation_strength": 1.0,
  "phase_offsets": false,
  "population": 2,
  "reproduction": 0.4,
  "seed": 1,
  "sim": {
   "drag": "reactive",
   "dt": 0.01,
   "max_distance": 10000.0,
   "max_joint_separation": 0.5,
   "max_joint_speed": 15.0,
   "max_speed": 50.0,
   "max_spin": 200.0,
   "physics": "muscle",
   "quick_iterations": 20,
   "self_collision": true,
   "stepper": "step",
   "water_density": 1000.0
  },
  "steer": {
   "power": 1.0,
   "radius_bl": 2.0,
   "samples": 2,
   "seconds": 6.0,
   "settle_seconds": 2.0,
   "speed_bl": 1.0
  },
  "steps": 10,
  "tournament_win": 0.9
 })");
}

TEST(EvolutionFields, AnUnknownChoiceIsRefusedNamingTheField) {
  for (const F& f : evolution_fields()) {
    if (f.kind != FieldKind::Choice) continue;
    nlohmann::json doc = nlohmann::json::parse(checkpoint_to_json_text(start_evolution(S{})));
    const std::string name = f.name;
    doc["settings"]["sim"][name.substr(name.find('.') + 1)] = "syrup";
    EXPECT_EQ(read_problem(doc.dump(1)).rfind("cp.json: settings." + name + ": \"syrup\" is not " + f.choice_list(), 0),
              0u)
        << f.name;
  }
}

}  // namespace
}  // namespace evo
