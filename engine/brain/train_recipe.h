#pragma once
// Named starting points for stage 2 (docs/training.md, Recipes): the settings `train --recipe`
// and the Training panel start from, so the sandbox trains a brain as the command line does.
// Every field of a recipe may still be changed by its own option or panel field.
//   paths  (the default) generated paths each generation, a bend output per motor, speed
//          discounted by distance (k4): what `train` has done by default since the curriculum
//   fast   for bodies that swim 2 BL/s and more (swift): the preview input (corners seen 2 BL
//          ahead), the fitness relative to the body's own speed, a pace line, 100 generations
//          with the heading-failure distance tightening from 5 BL: the recipe measured on swift
//          (docs/training.md, Fast bodies; Seeing the corner coming)
//   paper  Shim & Kim's form: one path (the one drawn, or --path), the paper's outputs, k4 = 0
#include <string>

#include "brain/trainer.h"

namespace evo {

enum class TrainRecipe { Paths = 0, Fast = 1, Paper = 2 };
inline constexpr TrainRecipe kTrainRecipes[] = {TrainRecipe::Paths, TrainRecipe::Fast, TrainRecipe::Paper};

const char* recipe_name(TrainRecipe r);  // "paths", "fast", "paper"
bool recipe_from_name(const std::string& name, TrainRecipe* out);
std::string recipe_choices();               // "paths", "fast" or "paper" (quoted), for messages
const char* recipe_summary(TrainRecipe r);  // one line, for --help and the panel's tooltip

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
