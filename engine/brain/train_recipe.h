#pragma once
// Named starting points for stage 2 (docs/training.md, Recipes): the settings `train --recipe`
// and the Training panel start from, so the sandbox trains a brain as the command line does.
// Every field of a recipe may still be changed by its own option or panel field.
//   paths  (the default below 1.5 BL/s) generated paths each generation, a bend output per
//          motor, speed discounted by distance (k4): what `train` has done by default since
//          the curriculum
//   fast   for bodies that swim 1.5 BL/s and more (swift, skipper): the preview input
//          (corners seen 2 BL ahead) and a rudder held at an angle (layout rudder), the fitness
//          relative to the body's own speed, a pace line, 100 generations with the
//          heading-failure distance tightening from 5 BL: the recipe measured on swift
//          (docs/training.md, Fast bodies; Seeing the corner coming); `train`'s default for
//          such bodies (default_recipe)
//   paper  Shim & Kim's form: one path (the one drawn, or --path), the paper's outputs, k4 = 0
#include <optional>
#include <string>

#include "brain/trainer.h"

namespace evo {

enum class TrainRecipe { Paths = 0, Fast = 1, Paper = 2 };
inline constexpr TrainRecipe kTrainRecipes[] = {TrainRecipe::Paths, TrainRecipe::Fast, TrainRecipe::Paper};

const char* recipe_name(TrainRecipe r);  // "paths", "fast", "paper"
bool recipe_from_name(const std::string& name, TrainRecipe* out);
std::string recipe_choices();               // "paths", "fast" or "paper" (quoted), for messages
const char* recipe_summary(TrainRecipe r);  // one line, for --help and the panel's tooltip

// From this straight speed (BL/s, as `evoquarium swim` measures it) on, the fast recipe suits a
// body better than paths (docs/training.md, Fast bodies and An efficient body that steers):
// swift (2.40 BL/s) trains into a follower only with it (with paths its brains stay at the
// start: progress median 0.10); skipper (1.57) with paths fails 12 of the course's 63 paths at
// 24 % of its straight speed, with fast (seed 1) none at 77 %; the darter (0.32) and paddler
// (0.47) keep closer to the path with paths.
inline constexpr double kFastRecipeBlPerS = 1.5;

// The recipe that would suit a body swimming `straight_bl_per_s` better than `chosen`, if one
// does: fast in place of paths from kFastRecipeBlPerS on. The Training panel shows it as a hint
// beside the recipe the user chose (a run's settings are what the user chose there: the paper's
// form is chosen on purpose).
std::optional<TrainRecipe> better_recipe(TrainRecipe chosen, double straight_bl_per_s);

// `train`'s recipe when none is asked for: fast from kFastRecipeBlPerS on, paths below (the
// darter and paddler keep closer to the path with paths; docs/training.md, Recipes).
TrainRecipe default_recipe(double straight_bl_per_s);

// The recipe's settings; hidden stays 0 (resolve_hidden_units picks it for the body).
TrainSettings recipe_settings(TrainRecipe r);

// Hidden units for 0 ("the body's"): with bends two per motor, the top of the paper's N..2N,
// measured better than N on the darter (docs/training.md), written into s.hidden. The paper's
// layout keeps 0, which start_training reads as one per motor, so its checkpoints keep their
// bytes.
void resolve_hidden_units(TrainSettings& s, int dof);

// What a brain trained with `s` records as trained on: the path's name, or with a curriculum
// "curriculum: 3 generated paths of 10 BL a generation, seed 1".
std::string trained_on_text(const TrainSettings& s, const std::string& path_name);

}  // namespace evo
