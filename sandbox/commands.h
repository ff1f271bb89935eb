#pragma once
// The command line: each subcommand lives in its own cmd_*.cpp and registers itself here.
#include <CLI/CLI.hpp>
#include <functional>

namespace evo::cli {

// What a subcommand returns to main: its CLI11 app, and what to run when it is chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_demo(CLI::App& root);      // cmd_demo.cpp: the headless demo
Command add_random(CLI::App& root);    // cmd_random.cpp
Command add_check(CLI::App& root);     // cmd_check.cpp

}  // namespace evo::cli
