// `train`'s settings options come from one table (brain/train_settings_fields.h): every row
// with a command-line option, given a value of its own, changes that field of the recipe's
// settings and no other in the checkpoint written; resumed, the same value is accepted and
// another refused in one line naming the field, both values and the option.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "brain/train_files.h"
#include "brain/train_recipe.h"
#include "brain/train_settings_fields.h"
#include "run_command.h"
#include "scratch_dir.h"
#include "setting_edges.h"

namespace evo {
namespace {

using Result = test::CommandResult;
using F = SettingField<TrainSettings>;

Result run(const std::string& args) { return test::run_command(std::string(EVQ_BINARY) + " " + args); }

const std::string kSwift = " --creature " + std::string(EVQ_SOURCE_DIR) + "/assets/creatures/swift.creature.json";

// Sets row f of `s` to a value inside its bounds, `step` small steps up from the lower end:
// integers lo + step, numbers lo + step % of the way up, the seed `step` above `s`'s. Small
// values keep the run cheap (3 networks of 2 steps). False for a kind this test cannot set.
bool set_step(const F& f, TrainSettings& s, int step) {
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

TEST(TrainOptions, EveryOptionOfTheSettingsTableChangesItsFieldOfTheRecipeAndAResumeMustAgree) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const test::ScratchDir d("cmd_train_options");
  const TrainSettings fast = recipe_settings(TrainRecipe::Fast);
  TrainSettings want = fast;
  std::string args;
  int options = 0;
  for (const F& f : train_fields()) {
    if (!*f.option) continue;
    ++options;
    ASSERT_TRUE(set_step(f, want, 1)) << f.name << ": an option of a kind this test cannot give a value";
    if (f.same(want, fast)) set_step(f, want, 2);  // one step up is the recipe's own value
    EXPECT_FALSE(f.same(want, fast)) << f.name;
    EXPECT_EQ(f.check(want), "") << f.name;
    args += std::string(" ") + f.option + " " + f.value_text(want);
  }
  EXPECT_GE(options, 17);  // population to curriculum_loose_heading_failure_bl
  const std::string out = d.file("run");
  Result r = run("train" + kSwift + " --recipe fast --threads 1" + args + " --out " + out);
  ASSERT_EQ(r.code, 0) << args << "\n" << r.out;
  // Every field as wanted: those with options as given, the others (layout, the fitness's
  // units, alpha, ...) as the fast recipe has them.
  const std::string checkpoint = out + "/checkpoint.json";
  test::expect_same_fields(train_fields(), want, load_train_checkpoint(checkpoint, nullptr).settings);

  // Resumed with each option at another value: refused before anything runs (--generations
  // extends the run instead).
  for (const F& f : train_fields()) {
    if (!*f.option || f.name == std::string("generations")) continue;
    TrainSettings other = want;
    set_step(f, other, f.kind == FieldKind::Unsigned ? 1 : 3);  // the run had step 1 or 2
    ASSERT_FALSE(f.same(other, want)) << f.name;
    const std::string given = std::string(f.option) + " " + f.value_text(other);
    r = run("train" + kSwift + " --resume " + given + " --out " + out);
    EXPECT_EQ(r.code, 2) << given;
    EXPECT_NE(r.out.find(checkpoint + ": settings." + f.name + ": " + f.value_text(want) + " in the checkpoint, " +
                         given + " given (omit it to resume)"),
              std::string::npos)
        << r.out;
  }
  // Every option again at the checkpoint's value, and one more generation: accepted.
  TrainSettings longer = want;
  longer.generations += 1;
  std::string again;
  for (const F& f : train_fields())
    if (*f.option) again += std::string(" ") + f.option + " " + f.value_text(longer);
  r = run("train" + kSwift + " --resume --threads 1" + again + " --out " + out);
  ASSERT_EQ(r.code, 0) << again << "\n" << r.out;
  test::expect_same_fields(train_fields(), longer, load_train_checkpoint(checkpoint, nullptr).settings);
}

}  // namespace
}  // namespace evo
