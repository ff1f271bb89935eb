// The stage-2 recipes (brain/train_recipe.h): each is a named set of settings whose differences
// from the paper's form are exactly the documented ones, checked field by field through the
// settings table so a field added later cannot slip in unseen.
#include "brain/train_recipe.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "assets.h"
#include "brain/train_settings_fields.h"
#include "evolve/swim_fitness.h"

namespace {

using evo::SettingField;
using evo::TrainRecipe;
using evo::TrainSettings;

// The table's fields whose values differ between a and b.
std::set<std::string> differing_fields(const TrainSettings& a, const TrainSettings& b) {
  std::set<std::string> names;
  for (const SettingField<TrainSettings>& f : evo::train_fields())
    if (!f.same(a, b)) names.insert(f.name);
  return names;
}

TEST(TrainRecipe, NamesReadBackAndAnUnknownOneIsRefused) {
  for (TrainRecipe r : evo::kTrainRecipes) {
    TrainRecipe back = TrainRecipe::Paper;
    ASSERT_TRUE(evo::recipe_from_name(evo::recipe_name(r), &back)) << evo::recipe_name(r);
    EXPECT_EQ(back, r);
    EXPECT_GT(std::string(evo::recipe_summary(r)).size(), 20u);
  }
  TrainRecipe unchanged = TrainRecipe::Fast;
  EXPECT_FALSE(evo::recipe_from_name("quick", &unchanged));
  EXPECT_FALSE(evo::recipe_from_name("", &unchanged));
  EXPECT_EQ(unchanged, TrainRecipe::Fast);
  EXPECT_EQ(evo::recipe_choices(), "\"paths\", \"fast\" or \"paper\"");
}

TEST(TrainRecipe, ThePaperRecipeIsThePapersFormAndPathsAddsTheCurriculumBendsAndK4) {
  const TrainSettings paper = evo::recipe_settings(TrainRecipe::Paper);
  EXPECT_TRUE(differing_fields(paper, TrainSettings{}).empty());
  EXPECT_FALSE(paper.curriculum.active());
  EXPECT_EQ(paper.layout, evo::BrainLayout::Paper);

  const TrainSettings paths = evo::recipe_settings(TrainRecipe::Paths);
  EXPECT_EQ(differing_fields(paths, paper), (std::set<std::string>{"curriculum_paths", "k4", "layout"}));
  EXPECT_EQ(paths.curriculum.paths, 3);
  EXPECT_EQ(paths.follow.fitness.k4, 1.5);
  EXPECT_EQ(paths.layout, evo::BrainLayout::Bend);
  for (TrainRecipe r : evo::kTrainRecipes) EXPECT_EQ(evo::validate_train_settings(evo::recipe_settings(r)), "");
}

TEST(TrainRecipe, TheFastRecipeIsTheFastBodyRecipeOfTheTrainingNotes) {
  const TrainSettings fast = evo::recipe_settings(TrainRecipe::Fast);
  EXPECT_EQ(differing_fields(fast, evo::recipe_settings(TrainRecipe::Paths)),
            (std::set<std::string>{"generations", "curriculum_ramp", "curriculum_loose_heading_failure_bl",
                                   "relative_fitness", "k1", "k3", "min_pace", "layout"}));
  EXPECT_EQ(fast.layout, evo::BrainLayout::Rudder);
  EXPECT_EQ(fast.generations, 100);
  EXPECT_EQ(fast.curriculum.ramp_generations, 30);
  EXPECT_EQ(fast.curriculum.loose_heading_failure_bl, 5.0);
  EXPECT_TRUE(fast.follow.fitness.relative);
  EXPECT_EQ(fast.follow.fitness.k1, 0.32);
  EXPECT_EQ(fast.follow.fitness.k2, 2.0);
  EXPECT_EQ(fast.follow.fitness.k3, 0.32);
  EXPECT_EQ(fast.follow.fitness.k4, 1.5);
  EXPECT_EQ(fast.follow.min_pace, 0.33);
}

TEST(TrainRecipe, HiddenZeroIsTwoPerMotorWithBendsAndStaysZeroInThePapersLayout) {
  TrainSettings s = evo::recipe_settings(TrainRecipe::Fast);
  evo::resolve_hidden_units(s, 4);
  EXPECT_EQ(s.hidden, 8);
  s.hidden = 5;  // chosen: kept
  evo::resolve_hidden_units(s, 4);
  EXPECT_EQ(s.hidden, 5);
  TrainSettings paper = evo::recipe_settings(TrainRecipe::Paper);
  evo::resolve_hidden_units(paper, 4);
  EXPECT_EQ(paper.hidden, 0);  // start_training reads it as one per motor
  EXPECT_EQ(evo::start_training(paper, 4).hidden, 4);
}

TEST(TrainRecipe, ABrainRecordsThePathOrTheCurriculumItWasTrainedOn) {
  TrainSettings s = evo::recipe_settings(TrainRecipe::Paths);
  s.seed = 7;
  s.curriculum.length_bl = 12.5;
  EXPECT_EQ(evo::trained_on_text(s, "circle"), "curriculum: 3 generated paths of 12 BL a generation, seed 7");
  EXPECT_EQ(evo::trained_on_text(evo::recipe_settings(TrainRecipe::Paper), "circle"), "circle");
}

// The hint: paths on a body as fast as swift (2.40 BL/s by `swim`) or skipper (1.57) suggests the
// fast recipe; the darter (0.32) and every other choice get none.
TEST(TrainRecipe, ABodyOfOneAndAHalfBodyLengthsASecondOnThePathsRecipeIsPointedToTheFastOne) {
  const auto speed = [](const evo::Creature& c) {
    return evo::measure_swim(evo::expand(c.genome), evo::kSpeedReportSeconds, evo::creature_sim(c)).speed_bl_per_s;
  };
  const double swift = speed(evo::load_creature(evo::test::asset("creatures/swift.creature.json")));
  const double darter = speed(evo::test::darter_creature());
  EXPECT_NEAR(swift, 2.40, 0.01);
  EXPECT_NEAR(darter, 0.32, 0.01);
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Paths, swift), TrainRecipe::Fast);
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Paths, evo::kFastRecipeBlPerS), TrainRecipe::Fast);
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Paths, darter), std::nullopt);
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Paths, 1.49), std::nullopt);
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Paths, 1.57), TrainRecipe::Fast);  // skipper
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Fast, swift), std::nullopt);
  EXPECT_EQ(evo::better_recipe(TrainRecipe::Paper, swift), std::nullopt);
  // `train` without --recipe takes the one that suits the body.
  EXPECT_EQ(evo::default_recipe(swift), TrainRecipe::Fast);
  EXPECT_EQ(evo::default_recipe(1.57), TrainRecipe::Fast);  // skipper
  EXPECT_EQ(evo::default_recipe(1.49), TrainRecipe::Paths);
  EXPECT_EQ(evo::default_recipe(darter), TrainRecipe::Paths);
}

}  // namespace
