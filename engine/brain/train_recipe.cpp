#include "brain/train_recipe.h"

#include "brain/network.h"
#include "core/quoted_list.h"

namespace evo {

const char* recipe_name(TrainRecipe r) {
  switch (r) {
    case TrainRecipe::Paths: return "paths";
    case TrainRecipe::Fast: return "fast";
    case TrainRecipe::Paper: return "paper";
  }
  return "paths";
}

bool recipe_from_name(const std::string& name, TrainRecipe* out) {
  for (TrainRecipe r : kTrainRecipes)
    if (name == recipe_name(r)) {
      *out = r;
      return true;
    }
  return false;
}

std::string recipe_choices() { return quoted_list(kTrainRecipes, recipe_name); }

const char* recipe_summary(TrainRecipe r) {
  switch (r) {
    case TrainRecipe::Paths:
      return "new generated paths every generation, a bend output per motor, speed discounted by distance";
    case TrainRecipe::Fast:
      return "for bodies of 1.5 BL/s and more: sees corners 2 BL ahead, fitness relative to its own speed, a pace "
             "line, 100 generations";
    case TrainRecipe::Paper: return "Shim & Kim's form: the one path given, the paper's outputs and fitness";
  }
  return "";
}

TrainSettings recipe_settings(TrainRecipe r) {
  TrainSettings s;  // the paper's form (brain/trainer.h)
  if (r == TrainRecipe::Paper) return s;
  // k4 = 1.5: the paper's k1 k2 k3 plus speed discounted by distance, measured best of 0-2 on
  // the darter (docs/training.md).
  s.follow.fitness.k4 = 1.5;
  s.curriculum.paths = 3;
  s.layout = BrainLayout::Bend;
  if (r == TrainRecipe::Paths) return s;
  // The fast-body recipe (docs/training.md, Fast bodies): in the body's own
  // units (distance / BL, speed / straight-line speed) k1 = k3 = 0.32 and k2 = 2 make the trade
  // the paper's weights make in metres on the darter; a run 1.5 BL behind a third of the
  // straight speed fails, else a fast body learns to stay at the start. The rudder layout is
  // the preview layout on a body without a rudder (swift), and holds a rudder's angle on one
  // that has one (skipper: docs/training.md, A rudder that holds its angle).
  s.layout = BrainLayout::Rudder;
  s.generations = 100;
  s.curriculum.ramp_generations = 30;
  s.curriculum.loose_heading_failure_bl = 5.0;
  s.follow.fitness.relative = true;
  s.follow.fitness.k1 = 0.32;
  s.follow.fitness.k2 = 2.0;
  s.follow.fitness.k3 = 0.32;
  s.follow.min_pace = 0.33;
  return s;
}

std::optional<TrainRecipe> better_recipe(TrainRecipe chosen, double straight_bl_per_s) {
  if (chosen == TrainRecipe::Paths && straight_bl_per_s >= kFastRecipeBlPerS) return TrainRecipe::Fast;
  return std::nullopt;
}

TrainRecipe default_recipe(double straight_bl_per_s) {
  return better_recipe(TrainRecipe::Paths, straight_bl_per_s).value_or(TrainRecipe::Paths);
}

void resolve_hidden_units(TrainSettings& s, int dof) {
  if (s.hidden == 0 && s.layout != BrainLayout::Paper) s.hidden = 2 * dof;
}

std::string trained_on_text(const TrainSettings& s, const std::string& path_name) {
  if (!s.curriculum.active()) return path_name;
  return "curriculum: " + std::to_string(s.curriculum.paths) + " generated paths of " +
         std::to_string(int(s.curriculum.length_bl)) + " BL a generation, seed " + std::to_string(s.seed);
}

}  // namespace evo
