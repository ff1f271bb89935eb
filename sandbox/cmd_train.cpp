// evoquarium train: stage 2 (docs/stage2.md): a network that makes a stage-1 creature follow a
// path, its weights found by a genetic algorithm. Parallel, deterministic for a seed whatever
// the thread count, resumable.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "brain/follow.h"
#include "brain/path.h"
#include "brain/train_files.h"
#include "brain/train_run.h"
#include "commands.h"
#include "distributed.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

struct TrainOptions {
  std::string creature, path, out, brain_name = "follow";
  int population = TrainSettings{}.population, generations = TrainSettings{}.generations,
      steps = TrainSettings{}.steps, hidden = 0, threads = 0;
  uint64_t seed = 1;
  double heading_failure = kTrainHeadingFailureBl;
  bool resume = false;
  double mpi_timeout = kDefaultMpiTimeout;
};

// With --resume the checkpoint's settings rule; an option given again must agree with them.
void require_same(const CLI::App* app, const char* option, const std::string& file, const char* field,
                  long long given, long long saved) {
  if (app->count(option) && given != saved)
    throw InputError(input_message(file, std::string("settings.") + field,
                                   std::to_string(saved) + " in the checkpoint, " + option + " " +
                                       std::to_string(given) + " given (omit it to resume)"));
}

int run_train(const TrainOptions& o, const CLI::App* app) {
  const Creature creature = load_creature(o.creature);
  const BodyPlan plan = expand(creature.genome);
  if (plan.dof() < 1) throw InputError(input_message(o.creature, "genome", "the body has no joint to steer with"));
  const Path path = load_path_for_body(o.path, body_length(plan));  // body lengths: this body's
  const FollowCourse course = make_course(plan, path, creature_sim(creature));  // in its own water
  const uint64_t hash = course_hash(course);
  const std::string checkpoint = o.out + "/checkpoint.json";

  TrainState st;
  if (o.resume) {
    uint64_t saved_hash = 0;
    st = load_train_checkpoint(checkpoint, &saved_hash);
    if (saved_hash != hash)
      throw InputError(input_message(checkpoint, "course_hash",
                                     "the checkpoint was made with another creature or path than " + o.creature +
                                         " and " + o.path));
    const TrainSettings& s = st.settings;
    require_same(app, "--population", checkpoint, "population", o.population, s.population);
    require_same(app, "--steps", checkpoint, "steps", o.steps, s.steps);
    require_same(app, "--seed", checkpoint, "seed", (long long)o.seed, (long long)s.seed);
    require_same(app, "--hidden", checkpoint, "hidden", o.hidden, s.hidden);
    if (app->count("--heading-failure") && o.heading_failure != s.follow.heading_failure_bl)
      throw InputError(input_message(checkpoint, "settings.heading_failure_bl",
                                     std::to_string(s.follow.heading_failure_bl) +
                                         " in the checkpoint, another --heading-failure given (omit it to resume)"));
    if (app->count("--generations")) st.settings.generations = o.generations;
    if (st.generation + 1 > st.settings.generations)
      throw InputError(input_message(checkpoint, "generation",
                                     std::to_string(st.generation + 1) + " generations already done, --generations " +
                                         std::to_string(st.settings.generations) + " asks for fewer"));
  } else {
    TrainSettings s;
    s.population = o.population;
    s.generations = o.generations;
    s.steps = o.steps;
    s.seed = o.seed;
    s.hidden = o.hidden;
    s.follow.heading_failure_bl = o.heading_failure;
    const std::string problem = validate_train_settings(s);
    if (!problem.empty()) throw InputError(problem);
    st = start_training(s, course.dof);
  }
  // The creature file says which water it swims in (a checkpoint stores only the step).
  st.settings.follow.sim.physics = creature.physics;
  st.settings.follow.sim.drag_model = creature.drag;

  const TrainSettings& s = st.settings;
  std::fprintf(stderr,
               "train: %s on %s: %d motors, %d hidden units (%zu weights), body %.2f m, torso part %d\n"
               "train: population %d, generations %d, %d steps of %.3g s, heading failure %.3g BL, seed %llu%s%s -> %s\n",
               o.creature.c_str(), o.path.c_str(), course.dof, st.hidden, NetworkShape{course.dof, st.hidden}.weight_count(),
               course.body_length, course.torso, s.population, s.generations, s.steps, s.follow.sim.dt,
               s.follow.heading_failure_bl,
               (unsigned long long)s.seed, mpi_ranks() > 1 ? (", " + std::to_string(mpi_ranks()) + " MPI ranks").c_str() : "",
               o.resume ? " (resumed)" : "", o.out.c_str());
  TrainRunOptions ro;
  ro.out_dir = o.out;
  ro.brain_name = o.brain_name;
  ro.trained_on = std::filesystem::path(o.path).filename().string();
  ro.threads = o.threads;
  const std::unique_ptr<BrainEvaluator> distributed = make_brain_evaluator(o.threads, o.mpi_timeout, creature, path);
  ro.evaluator = distributed.get();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_training(st, course, creature, ro);
  } catch (const std::runtime_error& e) {
    if (!distributed) throw;
    // A lost rank: the files are those of the last complete generation (st is unchanged).
    throw std::runtime_error(std::string(e.what()) + "; " + o.out + " holds generation " +
                             std::to_string(st.generation) + " complete (--resume continues)");
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Files again, so a resume of a finished run still leaves them complete.
  write_train_files(o.out, st, hash, creature, o.brain_name, ro.trained_on);
  const BrainIndividual& best = st.best();
  std::fprintf(stderr,
               "train: best fitness %.4f (%s): mean distance %.2f BL, progress %.2f on the training path; "
               "%.1f s -> %s/best.creature.json (brain \"%s\")\n",
               best.result.fitness, group_name(best.result.group), best.result.mean_distance / course.body_length,
               best.result.progress, wall, o.out.c_str(), o.brain_name.c_str());
  return 0;
}

}  // namespace

Command add_train(CLI::App& root) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* app = root.add_subcommand(
      "train",
      "Train a path-following brain for a stage-1 creature (stage 2, Shim & Kim 2005 §7).\n"
      "Writes DIR/best.creature.json (the creature with the brain added, or replacing the brain\n"
      "of the same name), DIR/generations.csv and DIR/checkpoint.json (after every generation;\n"
      "--resume continues from it exactly). The defaults take about a minute on two cores and give\n"
      "a brain that follows paths it never saw; the paper's scale (population 200-300, 100-200\n"
      "generations, 1000-2000 steps) takes longer and, at 1500 steps, learns fewer turns.");
  app->add_option("--creature", o->creature, "Stage-1 creature file (.creature.json)")->required();
  app->add_option("--path", o->path, "Training path (.path.json)")->required();
  app->add_option("--population", o->population, "Networks per generation (default 120)")->check(CLI::Range(2, 100000));
  app->add_option("--generations", o->generations, "Generations in total (default 40)")->check(CLI::Range(1, 1000000));
  app->add_option("--steps", o->steps, "Simulation steps of 0.01 s per evaluation (default 4000)")
      ->check(CLI::Range(1, 10000000));
  app->add_option("--hidden", o->hidden, "Hidden units (default 0: one per motor)")->check(CLI::Range(0, 128));
  app->add_option("--heading-failure", o->heading_failure,
                  "Heading failure in training beyond this distance from the path, in body lengths (default 1.5)")
      ->check(finite_range(0.1, 100.0));
  app->add_option("--seed", o->seed, "Run seed: the same seed gives the same run on any thread count (default 1)");
  app->add_option("--threads", o->threads, "Evaluation threads (default 0: every core it may use; under mpirun, of each rank)")->check(CLI::Range(0, 1024));
  app->add_option("--brain-name", o->brain_name, "Name of the brain in the output creature (default \"follow\")");
  app->add_option("--out", o->out, "Output directory")->required();
  app->add_flag("--resume", o->resume, "Continue the run saved in DIR/checkpoint.json");
  add_mpi_timeout_option(app, o->mpi_timeout);
  return {app, [o, app] { return run_train(*o, app); }};
}

}  // namespace evo::cli
