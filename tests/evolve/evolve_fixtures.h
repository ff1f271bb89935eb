#pragma once
// Small runs shared by the evolve tests: populations of ~12, a few hundred steps.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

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

// A fresh empty directory under the system's temp dir, removed with the object.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    path = std::filesystem::temp_directory_path() /
           (name + "-" + std::to_string(std::rand()) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

}  // namespace evo
