// The command line refuses exactly what the engine refuses: every option that sets a field of
// the stage-1 or stage-2 settings tables (evolve/settings_fields.h, brain/train_settings_fields.h)
// takes both bounds of the field and refuses the nearest value beyond each, with CLI11's one
// line naming the option.
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "brain/train_settings_fields.h"
#include "core/number_text.h"
#include "evolve/settings_fields.h"
#include "run_command.h"
#include "scratch_dir.h"
#include "setting_edges.h"

namespace evo {
namespace {

using Result = test::CommandResult;
using test::Edge;

Result run(const std::string& args) { return test::run_command(std::string(EVQ_BINARY) + " " + args); }

template <class S>
std::string text_of(const SettingField<S>& f, double v) {
  return f.kind == FieldKind::Integer ? std::to_string((long long)v) : shortest_decimal(v);
}

// A command that reaches the settings' checks and then fails at once (each command has an
// error that costs nothing), and the start of that error.
struct Probe {
  std::string command, error;
};

// Runs the command with the option of every bounded field of `table` at each edge: a bound gets
// past the option's check and the engine's validation to the probe's error, a value beyond it is
// refused naming the option.
template <class S>
int walk(const SettingTable<S>& table, const std::function<Probe(const SettingField<S>&, double)>& probe) {
  int walked = 0;
  for (const SettingField<S>& f : table) {
    if (!*f.option || (f.kind != FieldKind::Integer && f.kind != FieldKind::Number)) continue;
    for (const Edge& e : {test::low_edge(f), test::high_edge(f)}) {
      const std::string at = std::string(f.option) + "=" + text_of(f, e.inside);
      const Probe p = probe(f, e.inside);
      Result r = run(p.command + " " + at);
      EXPECT_NE(r.code, 0) << at;
      EXPECT_EQ(r.out.find(p.error), 0u) << at << ": " << r.out;

      const std::string beyond = std::string(f.option) + "=" + text_of(f, e.outside);
      r = run(probe(f, e.outside).command + " " + beyond);
      EXPECT_NE(r.code, 0) << beyond;
      EXPECT_EQ(r.out.find(std::string(f.option) + ": "), 0u) << beyond << ": " << r.out;
      EXPECT_NE(r.out.find("Value " + text_of(f, e.outside) + " not in range"), std::string::npos) << r.out;
    }
    ++walked;
  }
  return walked;
}

TEST(SettingsOptions, EvolveTakesEachFieldsBoundsAndRefusesBeyondThem) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  // A directory that cannot be made: the one error left once the settings pass, before any work.
  const std::string out = "/dev/null/run";
  const int walked = walk<EvolutionSettings>(evolution_fields(), [&](const SettingField<EvolutionSettings>&, double) {
    return Probe{"evolve --out " + out, "evoquarium: " + out + ": cannot create directory"};
  });
  EXPECT_GE(walked, 8);  // population, generations, steps, the cost budget, four of steering
}

TEST(SettingsOptions, TrainTakesEachFieldsBoundsAndRefusesBeyondThem) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const test::ScratchDir d("cmd_field_bounds");
  const std::string assets = std::string(EVQ_SOURCE_DIR) + "/assets/";
  const std::string train = "train --creature " + assets + "creatures/darter.creature.json --out " + d.file("train");
  // --path beside the curriculum that is on by default is refused once the settings pass; with
  // --curriculum 0, --path is required.
  const int walked = walk<TrainSettings>(train_fields(), [&](const SettingField<TrainSettings>& f, double v) {
    if (std::string(f.name) == "curriculum_paths" && v == 0.0) return Probe{train, "evoquarium: --path: required"};
    return Probe{train + " --path " + assets + "paths/train-wave.path.json",
                 "evoquarium: --path: the curriculum generates"};
  });
  EXPECT_GE(walked, 16);
  EXPECT_EQ(d.entries(), 0);  // nothing written
}

}  // namespace
}  // namespace evo
