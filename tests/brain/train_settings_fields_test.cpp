// Stage 2's field table (brain/train_settings_fields.h) walked field by field: each bound is
// accepted and the value just outside it refused, with one line naming the field, by
// validate_train_settings and by the brain checkpoint's reader alike; every field survives a
// checkpoint round trip; and the checkpoint's settings keep the bytes of the hand-listed writer.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "brain/train_files.h"
#include "brain/train_settings_fields.h"
#include "core/error.h"
#include "setting_edges.h"

namespace evo {
namespace {

using S = TrainSettings;
using F = SettingField<S>;
using test::expect_same_fields;
using test::move_every_field;
using test::set_field;

constexpr int kDof = 3;

// A checkpoint of no generation yet whose settings hold `s`, field `f` then set to `v` in its text.
std::string checkpoint_with(const S& s, const F& f, double v) {
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(train_checkpoint_to_json_text(start_training(s, kDof), 7));
  test::set_in_json(doc["settings"], f, v);
  return doc.dump();
}

std::string read_problem(const std::string& text) {
  try {
    train_checkpoint_from_json_text(text, "c.json", nullptr);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(TrainFields, EveryBoundIsAcceptedAndJustBeyondItRefusedByValidatorAndReader) {
  test::BoundsWalk<S> w;
  w.at = [](const F& f, double v) {
    S s;
    set_field(f, s, v);
    return s;
  };
  w.validate = validate_train_settings;
  w.read = [](const F& f, const S& s, double v) { return read_problem(checkpoint_with(s, f, v)); };
  w.file_prefix = "c.json: settings.";
  EXPECT_GE(test::walk_bounds(train_fields(), w), 24);  // population ... curriculum_loose_heading_failure_bl
}

TEST(TrainFields, EveryFieldSurvivesTheCheckpoint) {
  S s;
  move_every_field(train_fields(), s);
  s.layout = BrainLayout::Bend;
  ASSERT_EQ(validate_train_settings(s), "");
  TrainState st = start_training(s, kDof);
  st.check_time = 1.0;  // the run's own t_c(0) would be α T of 18 hours
  const S back = train_checkpoint_from_json_text(train_checkpoint_to_json_text(st, 7), "c.json", nullptr).settings;
  expect_same_fields(train_fields(), s, back);
}

// The settings part of a brain checkpoint's text.
std::string settings_text(const S& s) {
  const std::string t = train_checkpoint_to_json_text(start_training(s, kDof), 7);
  const size_t from = t.find("\"settings\":{");
  return t.substr(from, t.find('}', from) + 1 - from);
}

// Written by the hand-listed writer the table replaced (evoquarium train --population 2
// --generations 1 --steps 10 with --curriculum 0 --path ..., then with the curriculum and --k4 2
// --min-pace 0.3 --heading-failure-start 3 --fitness relative): the same bytes, in the same order.
TEST(TrainFields, TheCheckpointKeepsItsBytes) {
  S s;
  s.population = 2;
  s.generations = 1;
  s.steps = 10;
  s.hidden = 4;
  s.follow.fitness.k4 = 1.5;
  s.layout = BrainLayout::Bend;
  EXPECT_EQ(
      settings_text(s),
      R"("settings":{"population":2,"generations":1,"steps":10,"seed":1,"hidden":4,"alpha":0.25,"elite_fraction":0.2,"tournament_win":0.9,"reproduction":0.4,"max_crossover_points":4,"mutation_rate":0.1,"mutation_sigma":0.2,"init_sigma":0.1,"dt":0.01,"lookahead_time":1.0,"min_lookahead_bl":1.0,"heading_failure_bl":1.5,"min_pace":0.0,"k1":0.1,"k2":2.0,"k3":1.0,"k4":1.5,"heading_penalty":10000.0,"blowup_penalty":100000.0,"curriculum_paths":0,"curriculum_length_bl":10.0,"curriculum_ramp":15,"curriculum_loose_heading_failure_bl":0.0,"validation_paths":50,"relative_fitness":false,"layout":"bend"})");
  s.curriculum.paths = 3;
  s.follow.fitness.k4 = 2.0;
  s.follow.min_pace = 0.3;
  s.curriculum.loose_heading_failure_bl = 3.0;
  s.follow.fitness.relative = true;
  EXPECT_EQ(
      settings_text(s),
      R"("settings":{"population":2,"generations":1,"steps":10,"seed":1,"hidden":4,"alpha":0.25,"elite_fraction":0.2,"tournament_win":0.9,"reproduction":0.4,"max_crossover_points":4,"mutation_rate":0.1,"mutation_sigma":0.2,"init_sigma":0.1,"dt":0.01,"lookahead_time":1.0,"min_lookahead_bl":1.0,"heading_failure_bl":1.5,"min_pace":0.3,"k1":0.1,"k2":2.0,"k3":1.0,"k4":2.0,"heading_penalty":10000.0,"blowup_penalty":100000.0,"curriculum_paths":3,"curriculum_length_bl":10.0,"curriculum_ramp":15,"curriculum_loose_heading_failure_bl":3.0,"validation_paths":50,"relative_fitness":true,"layout":"bend"})");
}

TEST(TrainFields, AVersionTwoCheckpointReadsAsThePapersForm) {
  // Version 2 had no k4, min_pace, relative fitness or curriculum: all absent, the defaults.
  nlohmann::ordered_json doc =
      nlohmann::ordered_json::parse(train_checkpoint_to_json_text(start_training(S{}, kDof), 7));
  for (const char* later : {"k4", "min_pace", "relative_fitness", "curriculum_paths", "curriculum_length_bl",
                            "curriculum_ramp", "curriculum_loose_heading_failure_bl", "validation_paths", "layout"})
    doc["settings"].erase(later);
  doc["version"] = 2;
  const S s = train_checkpoint_from_json_text(doc.dump(), "c.json", nullptr).settings;
  EXPECT_EQ(s.follow.fitness.k4, 0.0);
  EXPECT_EQ(s.curriculum.paths, 0);
  EXPECT_EQ(s.layout, BrainLayout::Paper);
  // With curriculum_paths present, its companions are required.
  doc["settings"]["curriculum_paths"] = 3;
  EXPECT_EQ(read_problem(doc.dump()), "c.json: settings.curriculum_length_bl: missing");
}

}  // namespace
}  // namespace evo
