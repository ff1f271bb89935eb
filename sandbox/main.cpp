// evoquarium: the sandbox (a window when a display is there) and the command line.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.h"
#include "core/error.h"
#include "distributed.h"
#include "gui.h"
#if EVQ_HAVE_MPI
#include "dist/job_kinds.h"
#include "dist/mpi_session.h"
#endif

namespace {

int run_command(int argc, char** argv) {
  CLI::App app{
      "Evoquarium: virtual sea creatures that evolve to swim, then learn to follow any path.\n"
      "Run with no command to open the sandbox (or, with no display, the headless demo)."};
  app.require_subcommand(0, 1);
  // Top-level flags: the windowed sandbox's options, bound as they are (ignored when a
  // subcommand is given).
  evo::gui::Options gui_flags;
  app.add_flag("--demo", gui_flags.demo,
               "Open straight into a bundled creature following a preset path, then loop an unattended demo:\n"
               "a short stage 1, a brain following a path, the brain following a wandering pointer");
  app.add_option("--demo-loops", gui_flags.demo_loops, "End the --demo loop after N loops (default 0: never)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--demo-seconds", gui_flags.demo_seconds, "Seconds of each phase of a --demo loop (default 30)")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--frames", gui_flags.frames, "Quit the sandbox after N frames")->check(CLI::Range(1, 100000000));
  app.add_option("--screenshot", gui_flags.screenshot, "Save the sandbox's last frame as a PNG");
  app.add_option("--script", gui_flags.script, "Drive the sandbox's UI from a script (tests)");
  app.add_option("--out-dir", gui_flags.out_dir,
                 "Where the sandbox saves its runs (evolution-NNN/, training-NNN/), exports, paths, creatures")
      ->capture_default_str();
  app.add_option(
         "--size",
         [&](const CLI::results_t& r) {
           return r.size() == 2 && CLI::detail::lexical_cast(r[0], gui_flags.width) &&
                  CLI::detail::lexical_cast(r[1], gui_flags.height) && gui_flags.width >= 64 &&
                  gui_flags.height >= 64 && gui_flags.width <= 8192 && gui_flags.height <= 8192;
         },
         "Window size in pixels, W H (default 1280 720)")
      ->expected(2);
  app.add_option("--record", gui_flags.record,
                 "Record the sandbox into FILE.mp4 (H.264) from the first frame until it closes");
  app.add_flag("--record-ui", gui_flags.record_ui,
               "The recording shows the panels and the status line too (default: the tank alone)");
  app.add_option("--record-fps", gui_flags.record_fps,
                 "Frames a second of recordings; the tank moves exactly 1/fps s a recorded frame")
      ->check(CLI::Range(1, 120))
      ->capture_default_str();
  app.add_option("files", gui_flags.files,
                 "Creature (*.creature.json) and path (*.path.json) files to open in the sandbox, in order");
  std::vector<evo::cli::Command> commands = {
      evo::cli::add_demo(app),       evo::cli::add_random(app), evo::cli::add_check(app),   evo::cli::add_evolve(app),
      evo::cli::add_swim(app),       evo::cli::add_export(app), evo::cli::add_train(app),   evo::cli::add_follow(app),
      evo::cli::add_curriculum(app), evo::cli::add_course(app), evo::cli::add_targets(app), evo::cli::add_turns(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& c : commands)
      if (c.app && c.app->parsed()) return c.run();
    // A word that is neither a command nor a file is a mistyped command, not a file to open.
    for (const std::string& f : gui_flags.files) {
      std::error_code ec;
      if (!std::filesystem::exists(f, ec) && f.find(".json") == std::string::npos) {
        std::fprintf(stderr, "evoquarium: %s: not a command, nor a creature or path file (--help lists the commands)\n",
                     f.c_str());
        return 2;
      }
    }
    // No subcommand: the sandbox when a window can open, else the headless demo.
#if EVQ_HAVE_GUI
    const evo::gui::Options& o = gui_flags;
    if (!o.record.empty() && !evo::gui::record_target_ok(o)) return 2;
    if (evo::gui::display_available()) return evo::gui::run(o);
    const char* why = std::getenv("DISPLAY") ? "cannot open a window" : "DISPLAY is not set";
    if (!o.record.empty()) {  // the headless demo has no frames to record
      std::fprintf(stderr, "evoquarium: %s: no display to record (%s)\n", o.record.c_str(), why);
      return 2;
    }
    std::fprintf(stderr, "evoquarium: no display (%s): running the headless demo instead\n", why);
#else
    std::fprintf(stderr, "evoquarium: built without the sandbox window (EVQ_GUI=OFF): running the headless demo\n");
#endif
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

}  // namespace

int main(int argc, char** argv) {
#if EVQ_HAVE_MPI
  // Under mpirun rank 0 runs the command and the other ranks evaluate for it (dist/mpi_session.h).
  if (evo::dist::launched_by_mpi()) {
    try {
      evo::dist::MpiSession session(&argc, &argv);
      if (!session.startup_error().empty()) {
        if (!session.is_worker()) std::fprintf(stderr, "evoquarium: %s\n", session.startup_error().c_str());
        return session.finish(1);
      }
      if (session.is_worker()) return session.serve(evo::dist::standard_job_kinds());
      evo::cli::set_mpi_session(&session);
      const int code = run_command(argc, argv);
      evo::cli::set_mpi_session(nullptr);
      return session.finish(code);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "evoquarium: error: %s\n", e.what());
      return 1;
    }
  }
#endif
  return run_command(argc, argv);
}
