// `evolve`'s and `train`'s settings options come from one table each (evolve/settings_fields.h,
// brain/train_settings_fields.h): every row with a command-line option, given a value of its
// own, changes that field and no other of the settings the run starts from (the command's
// defaults, a recipe's) in the checkpoint written; resumed, the same value is accepted and
// another refused in one line naming the field, both values and the option.
#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "brain/train_files.h"
#include "brain/train_recipe.h"
#include "brain/train_settings_fields.h"
#include "evolve/checkpoint.h"
#include "evolve/settings_fields.h"
#include "run_command.h"
#include "scratch_dir.h"
#include "setting_edges.h"

namespace evo {
namespace {

using Result = test::CommandResult;

Result run(const std::string& args) { return test::run_command(std::string(EVQ_BINARY) + " " + args); }

// Sets row f of `s` to a value inside its bounds, `step` small steps up from the lower end:
// integers lo + step, numbers lo + step % of the way up, the seed `step` above `s`'s. Small
// values keep the runs cheap (3 individuals of 2 steps). False for a kind this cannot set.
template <class S>
bool set_step(const SettingField<S>& f, S& s, int step) {
  const Bounds& b = f.bounds;
  switch (f.kind) {
    case FieldKind::Integer: f.integer_at(s) = int(b.lo) + step; return true;
    case FieldKind::Number: f.number_at(s) = b.lo + 0.01 * step * (b.hi - b.lo); return true;
    case FieldKind::Unsigned: f.unsigned_at(s) += uint64_t(step); return true;
    case FieldKind::Boolean:
    case FieldKind::Choice: return false;
  }
  return false;
}

// How the walk below reaches one command.
template <class S>
struct OptionsWalk {
  std::string command;                                   // "train --creature F --recipe fast"
  std::string resume;                                    // the same for --resume
  S start;                                               // the settings it starts from
  std::function<S(const std::string& checkpoint)> load;  // a checkpoint's settings
};

// Runs the command once with every option of `table` at a value of its own, checks every field
// of the checkpoint, then resumes with each option at another value (refused, --generations
// aside: it extends the run) and with all at the checkpoint's and one generation more.
// Returns how many rows have options.
template <class S>
int walk_options(const SettingTable<S>& table, const OptionsWalk<S>& w, const std::string& out) {
  S want = w.start;
  std::string args;
  int options = 0;
  for (const SettingField<S>& f : table) {
    if (!*f.option) continue;
    ++options;
    EXPECT_TRUE(set_step(f, want, 1)) << f.name << ": an option of a kind this test cannot give a value";
    if (f.same(want, w.start)) set_step(f, want, 2);  // one step up is the start's own value
    EXPECT_FALSE(f.same(want, w.start)) << f.name;
    EXPECT_EQ(f.check(want), "") << f.name;
    args += std::string(" ") + f.option + " " + f.value_text(want);
  }
  Result r = run(w.command + " --threads 1" + args + " --out " + out);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.out;
  if (r.code != 0) return options;
  // Every field as wanted: those with options as given, the others as the start has them.
  const std::string checkpoint = out + "/checkpoint.json";
  test::expect_same_fields(table, want, w.load(checkpoint));

  for (const SettingField<S>& f : table) {
    if (!*f.option || f.name == std::string("generations")) continue;
    S other = want;
    set_step(f, other, f.kind == FieldKind::Unsigned ? 1 : 3);  // the run had step 1 or 2
    EXPECT_FALSE(f.same(other, want)) << f.name;
    const std::string given = std::string(f.option) + " " + f.value_text(other);
    r = run(w.resume + " --resume " + given + " --out " + out);
    EXPECT_EQ(r.code, 2) << given;
    EXPECT_NE(r.out.find(checkpoint + ": settings." + f.name + ": " + f.value_text(want) + " in the checkpoint, " +
                         given + " given (omit it to resume)"),
              std::string::npos)
        << r.out;
  }
  S longer = want;
  setting_field(table, "generations").integer_at(longer) += 1;
  std::string again;
  for (const SettingField<S>& f : table)
    if (*f.option) again += std::string(" ") + f.option + " " + f.value_text(longer);
  r = run(w.resume + " --resume --threads 1" + again + " --out " + out);
  EXPECT_EQ(r.code, 0) << again << "\n" << r.out;
  test::expect_same_fields(table, longer, w.load(checkpoint));
  return options;
}

TEST(SettingsOptions, EveryOptionOfTrainsTableChangesItsFieldOfTheRecipeAndAResumeMustAgree) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const test::ScratchDir d("cmd_train_options");
  const std::string swift = " --creature " + std::string(EVQ_SOURCE_DIR) + "/assets/creatures/swift.creature.json";
  OptionsWalk<TrainSettings> w;
  w.command = "train" + swift + " --recipe fast";
  w.resume = "train" + swift;
  w.start = recipe_settings(TrainRecipe::Fast);
  w.load = [](const std::string& cp) { return load_train_checkpoint(cp, nullptr).settings; };
  EXPECT_GE(walk_options(train_fields(), w, d.file("run")), 17);  // population to the curriculum's start
}

TEST(SettingsOptions, EveryOptionOfEvolvesTableChangesItsFieldAndAResumeMustAgree) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const test::ScratchDir d("cmd_evolve_options");
  OptionsWalk<EvolutionSettings> w;
  w.command = w.resume = "evolve";
  // The struct's defaults: every field the command starts other than the struct (population,
  // generations, steps) has an option, given here.
  w.start = EvolutionSettings{};
  w.load = [](const std::string& cp) { return load_checkpoint(cp).settings; };
  EXPECT_GE(walk_options(evolution_fields(), w, d.file("run")), 9);  // population to the steering's power
}

}  // namespace
}  // namespace evo
