// evoquarium: the sandbox (a window when a display is there) and the command line.
#include <cstdio>
#include <exception>
#include <vector>

#include "commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Evoquarium: virtual sea creatures that evolve to swim, then learn to follow any path.\n"
               "Run with no command to open the sandbox (or, with no display, the headless demo)."};
  app.require_subcommand(0, 1);
  std::vector<evo::cli::Command> commands = {
      evo::cli::add_demo(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& c : commands)
      if (c.app && c.app->parsed()) return c.run();
    // No subcommand: the demo command's defaults (opens the GUI when it can).
    for (auto& c : commands)
      if (c.app && c.app->get_name() == "demo") return c.run();
    return 0;
  } catch (const evo::InputError& e) {
    std::fprintf(stderr, "evoquarium: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evoquarium: error: %s\n", e.what());
    return 1;
  }
}
