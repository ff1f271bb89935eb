// `evoquarium demo`: the whole pipeline, headless, in a few minutes (what `make run` does on a
// machine with no display). It runs the same subcommands a user would, as child processes of
// this very binary, printing each command line first so the demo also teaches the CLI:
//   1. a short stage 1 (evolve), to watch evolution work;
//   2. stage 2 (train) on the bundled stage-1 creature (assets/creatures/darter) and a preset training path: a short
//      stage 1 does not breed a swimmer fast enough to learn a path in a minute or two. The
//      paper's form (one path): it trains in about a minute, the bundled darter-follow's brain
//      (train's default curriculum takes a few: docs/training.md);
//   3. follow: the trained creature on a path it never saw, the report printed;
//   4. export: the result as .glb with its "swim" and "follow" clips.
#include <spawn.h>
#include <sys/wait.h>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "brain/trainer.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"

extern char** environ;

namespace evo::cli {

namespace {

struct DemoOptions {
  std::string out = "evoquarium-demo";
  std::string assets = std::string(EVQ_SOURCE_DIR) + "/assets";
  // About a minute each on two cores: enough to watch fitness climb, not a finished run.
  int population = 80;
  int generations = 20;
  int train_population = TrainSettings{}.population;
  int train_generations = TrainSettings{}.generations;
  int threads = 0;
};

// Runs this binary with `args`; returns its exit status.
int run_self(const std::vector<std::string>& args) {
  std::string shown = "evoquarium";
  for (const auto& a : args) shown += " " + a;
  std::printf("\n$ %s\n", shown.c_str());
  std::fflush(stdout);
  std::vector<std::string> argv_s = {"/proc/self/exe"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

int run_demo(const DemoOptions& o) {
  namespace fs = std::filesystem;
  const std::string out = o.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(input_message(out, "", "cannot create the demo directory: " + ec.message()));
  const std::string bundled = o.assets + "/creatures/darter.creature.json";
  const std::string train_path = o.assets + "/paths/train-turns.path.json";
  const std::string unseen_path = o.assets + "/paths/s-curve.path.json";
  const std::string threads = std::to_string(o.threads);
  std::printf("Evoquarium demo: stage 1, stage 2, following an unseen path, glTF export -> %s/\n", out.c_str());

  int rc =
      run_self({"evolve", "--population", std::to_string(o.population), "--generations", std::to_string(o.generations),
                "--steps", "800", "--seed", "1", "--threads", threads, "--out", out + "/stage1"});
  if (rc) return rc;
  if ((rc = run_self({"swim", "--creature", out + "/stage1/best.creature.json"}))) return rc;
  if ((rc = run_self({"train", "--creature", bundled, "--path", train_path, "--recipe", "paper", "--population",
                      std::to_string(o.train_population), "--generations", std::to_string(o.train_generations),
                      "--seed", "1", "--threads", threads, "--out", out + "/stage2"})))
    return rc;
  if ((rc = run_self({"follow", "--creature", out + "/stage2/best.creature.json", "--path", unseen_path, "--report",
                      out + "/follow-s-curve.json"})))
    return rc;
  std::printf("%s", read_file(out + "/follow-s-curve.json").c_str());
  if ((rc = run_self({"export", "--creature", out + "/stage2/best.creature.json", "--path", unseen_path, "--out",
                      out + "/creature.glb"})))
    return rc;

  std::printf("\nDone. Everything is in %s/:\n", out.c_str());
  std::printf(
      "  stage1/              short stage-1 run: best.creature.json, population/, generations.csv, checkpoint\n");
  std::printf("  stage2/              brain trained on %s: best.creature.json (body + brain), generations.csv\n",
              fs::path(train_path).filename().c_str());
  std::printf("  follow-s-curve.json  how it followed %s, a path it never saw\n",
              fs::path(unseen_path).filename().c_str());
  std::printf(
      "  creature.glb         glTF 2.0 with the \"swim\" and \"follow\" clips, for Godot, Unity, Blender, three.js\n");
  std::printf(
      "For the paper's scale: evoquarium evolve --population 300 --generations 100 --steps 1500 --out runs/s1\n");
  return 0;
}

}  // namespace

Command add_demo(CLI::App& root) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* app = root.add_subcommand(
      "demo",
      "Headless demo of the whole pipeline in a few minutes: a short stage 1, a brain trained on a preset\n"
      "path, the creature following a path it never saw (report printed), and a glTF export.");
  app->add_option("--out", o->out, "Directory for everything the demo makes")->capture_default_str();
  app->add_option("--population", o->population, "Stage-1 population")
      ->check(CLI::Range(4, 10000))
      ->capture_default_str();
  app->add_option("--generations", o->generations, "Stage-1 generations")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app->add_option("--train-population", o->train_population, "Stage-2 population")
      ->check(CLI::Range(4, 10000))
      ->capture_default_str();
  app->add_option("--train-generations", o->train_generations, "Stage-2 generations")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app->add_option("--threads", o->threads, "Threads (0: every core)")->check(CLI::Range(0, 1024));
  app->add_option("--assets", o->assets, "The assets/ folder (bundled creature and paths)");
  return {app, [o] { return run_demo(*o); }};
}

}  // namespace evo::cli
