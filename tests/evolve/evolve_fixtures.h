#pragma once
// Small runs shared by the evolve tests: populations of ~12, a few hundred steps.
#include "evolve/evolution.h"

namespace evo {

inline EvolutionSettings small_settings(int population = 12, int generations = 3, int steps = 150) {
  EvolutionSettings s;
  s.population = population;
  s.generations = generations;
  s.trial.steps = steps;
  s.seed = 2024;
  return s;
}

}  // namespace evo
