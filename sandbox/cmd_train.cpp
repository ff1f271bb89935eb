// evoquarium train: stage 2 (docs/stage2.md): a network that makes a stage-1 creature follow a
// path, its weights found by a genetic algorithm. Parallel, deterministic for a seed whatever
// the thread count, resumable.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "brain/course.h"
#include "brain/follow.h"
#include "brain/network.h"
#include "brain/path.h"
#include "brain/train_files.h"
#include "brain/train_recipe.h"
#include "brain/train_run.h"
#include "brain/train_settings_fields.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "distributed.h"
#include "evolve/swim_fitness.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

// The command's defaults go beyond the paper (docs/training.md): the recipe "paths" (brain/
// train_recipe.h), generated paths and the bend outputs; --recipe paper --path FILE is the
// paper's form.
struct TrainOptions {
  std::string creature, path, out, brain_name = "follow", layout, recipe = "paths";
  // Every option of brain/train_settings_fields.h parses into its field of `values`; only the
  // options in `given` count: each changes its field of the recipe's settings (copy_given_fields)
  // or, resuming, must agree with the checkpoint's (check_given_fields_agree).
  TrainSettings values;
  std::vector<std::string> given;  // as parsed, and a restart's own --seed (run_restarts)
  int threads = 0;
  int restarts = 1, restart_paths = 50;
  std::optional<TrainSettings> start_from;  // a restart begun on resume (run_restarts)
  bool recipe_hint = true;                  // the default recipe's line: once, not again for each restart
  std::string fitness_units;
  bool resume = false;
  double mpi_timeout = kDefaultMpiTimeout;

  bool was_given(const char* option) const { return std::find(given.begin(), given.end(), option) != given.end(); }
};

int run_train(const TrainOptions& o, const CLI::App* app);

// --restarts N: N runs of seeds S, S+1, ... (S = --seed, default 1) in DIR/restart-1/ to
// DIR/restart-N/, each a whole `train` run (resumable); then the one whose brain follows best
// on the course's generated paths of set 1 (brain/course.h: not the benchmark's set 0, not a
// training or validation path) is copied to DIR/best.creature.json, and DIR/restarts.csv
// says how each did. The seed is a lottery for fast bodies (swift, the fast recipe: 2 to 30
// heading failures on the benchmark over six seeds; docs/training.md, Restarts and a second
// brain), and set 1 ranks the seeds as set 0 does.
constexpr int kRestartCourseSet = 1;

int run_restarts(const TrainOptions& o, const CLI::App* app) {
  if (mpi_ranks() > 1) throw InputError("--restarts: not under mpirun (run each seed as its own job)");
  const bool seed_given = o.was_given("--seed");
  uint64_t first = seed_given ? o.values.seed : recipe_settings(TrainRecipe::Paths).seed;
  // Resuming, the restarts carry on as they began: the first's settings and seed give those
  // of any restart not begun yet (the recipe is not given again with --resume).
  std::optional<TrainSettings> began;
  if (o.resume) {
    began = load_train_checkpoint(o.out + "/restart-1/checkpoint.json", nullptr).settings;
    if (!seed_given) first = began->seed;
  }
  std::vector<std::string> dirs;
  for (int k = 0; k < o.restarts; ++k) {
    TrainOptions one = o;
    one.restarts = 1;
    one.recipe_hint = k == 0;
    one.values.seed = first + uint64_t(k);
    if (!seed_given) one.given.push_back("--seed");
    one.out = o.out + "/restart-" + std::to_string(k + 1);
    one.resume = o.resume && std::filesystem::exists(one.out + "/checkpoint.json");
    if (o.resume && !one.resume) one.start_from = began;
    std::fprintf(stderr, "train: restart %d of %d, seed %llu -> %s\n", k + 1, o.restarts,
                 (unsigned long long)one.values.seed, one.out.c_str());
    if (int rc = run_train(one, app)) return rc;
    dirs.push_back(one.out);
  }
  std::string csv =
      "restart,seed,heading_failures,blow_ups,median_distance_bl,worst_distance_bl,median_progress,"
      "worst_progress,median_speed_bl_per_s,kept\n";
  std::vector<CourseSummary> scores;
  int kept = 0;
  for (int k = 0; k < o.restarts; ++k) {
    const std::string file = dirs[size_t(k)] + "/best.creature.json";
    const Creature c = load_creature(file);
    const BodyPlan plan = expand(c.genome);
    const int b = find_brain(c, o.brain_name);
    if (b < 0) throw InputError(input_message(file, "brains", "no brain named \"" + o.brain_name + "\""));
    const Network net = network_from_record(c.brains[size_t(b)], plan.dof(), file, b);
    FollowParams params;
    params.sim = creature_sim(c);
    CourseOptions co;
    co.threads = o.threads;
    scores.push_back(
        summarise_course(run_course(plan, params, &net, generated_course(o.restart_paths, kRestartCourseSet), co)));
    const CourseSummary& s = scores.back();
    std::fprintf(stderr,
                 "train: restart %d (seed %llu) on %d paths of the course's set %d: %d heading failures, mean distance "
                 "median %.2f BL, worst %.2f, %.2f BL/s along\n",
                 k + 1, (unsigned long long)(first + uint64_t(k)), s.paths, kRestartCourseSet, s.heading_failures,
                 s.median_distance_bl, s.worst_distance_bl, s.median_speed_bl_per_s);
    if (follows_better(s, scores[size_t(kept)])) kept = k;
  }
  for (int k = 0; k < o.restarts; ++k) {
    const CourseSummary& s = scores[size_t(k)];
    char row[256];
    std::snprintf(row, sizeof row, "%d,%llu,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", k + 1,
                  (unsigned long long)(first + uint64_t(k)), s.heading_failures, s.blow_ups, s.median_distance_bl,
                  s.worst_distance_bl, s.median_progress, s.worst_progress, s.median_speed_bl_per_s, k == kept);
    csv += row;
  }
  write_file_atomic(o.out + "/restarts.csv", csv);
  write_file_atomic(o.out + "/best.creature.json", read_file(dirs[size_t(kept)] + "/best.creature.json"));
  std::fprintf(stderr, "train: kept restart %d (seed %llu) -> %s/best.creature.json\n", kept + 1,
               (unsigned long long)(first + uint64_t(kept)), o.out.c_str());
  return 0;
}

int run_train(const TrainOptions& o, const CLI::App* app) {
  if (o.restarts > 1) return run_restarts(o, app);
  const Creature creature = load_creature(o.creature);
  const BodyPlan plan = expand(creature.genome);
  if (plan.dof() < 1) throw InputError(input_message(o.creature, "genome", "the body has no joint to steer with"));
  const std::string checkpoint = o.out + "/checkpoint.json";
  const auto given = [&o](const char* option) { return o.was_given(option); };  // the table's options

  TrainState st;
  uint64_t saved_hash = 0;
  if (o.resume) {
    if (app->count("--recipe"))
      throw InputError("--recipe: a resumed run keeps the settings of " + checkpoint + " (omit it to resume)");
    st = load_train_checkpoint(checkpoint, &saved_hash);
    const TrainSettings& s = st.settings;
    // --generations extends the run (below); the other settings are the checkpoint's.
    check_given_fields_agree(train_fields(), given, o.values, s, checkpoint, {"--generations"});
    // Not table options: --layout names its value, --fitness sets relative_fitness by a word.
    if (app->count("--layout") && o.layout != layout_name(s.layout))
      throw resume_refusal(checkpoint, "layout", layout_name(s.layout), "--layout", o.layout);
    if (app->count("--fitness") && (o.fitness_units == "relative") != s.follow.fitness.relative)
      throw InputError(
          input_message(checkpoint, "settings.relative_fitness", "another --fitness given (omit it to resume)"));
    if (o.was_given("--generations")) st.settings.generations = o.values.generations;
    if (st.generation + 1 > st.settings.generations)
      throw InputError(input_message(checkpoint, "generation",
                                     std::to_string(st.generation + 1) + " generations already done, --generations " +
                                         std::to_string(st.settings.generations) + " asks for fewer"));
  } else {
    TrainSettings s;
    if (o.start_from) {
      // A restart its set had not begun when it stopped: the settings the first began with,
      // its own seed (run_restarts).
      s = *o.start_from;
      s.seed = o.values.seed;
      if (o.was_given("--generations")) s.generations = o.values.generations;
    } else {
      TrainRecipe recipe = TrainRecipe::Paths;
      if (!recipe_from_name(o.recipe, &recipe))
        throw InputError("--recipe: \"" + o.recipe + "\" is not " + recipe_choices());
      // No recipe asked for: the one that suits the body's speed (brain/train_recipe.h
      // default_recipe), said once, also over restarts.
      if (!app->count("--recipe")) {
        const double speed = measure_swim(plan, kSpeedReportSeconds, creature_sim(creature)).speed_bl_per_s;
        recipe = default_recipe(speed);
        if (o.recipe_hint && recipe != TrainRecipe::Paths)
          std::fprintf(stderr,
                       "train: this body swims %.2f BL/s: --recipe %s, the default for bodies of %.3g BL/s and more "
                       "(docs/training.md, Fast bodies; --recipe paths for the slower bodies' recipe)\n",
                       speed, recipe_name(recipe), kFastRecipeBlPerS);
      }
      // The recipe's settings (brain/train_recipe.h); an option given changes its own field.
      s = recipe_settings(recipe);
      copy_given_fields(train_fields(), given, o.values, s);
      // Not table options: --fitness sets relative_fitness by a word, --layout names its value.
      if (app->count("--fitness")) s.follow.fitness.relative = o.fitness_units == "relative";
      if (app->count("--layout") && !layout_from_name(o.layout, &s.layout))
        throw InputError("--layout: \"" + o.layout + "\" is not " + layout_choices());
      resolve_hidden_units(s, plan.dof());
    }
    const std::string problem = validate_train_settings(s);
    if (!problem.empty()) throw InputError(problem);
    st = start_training(s, plan.dof());
  }
  // A curriculum generates the paths (from the seed); the paper's form trains on --path.
  const bool curriculum = st.settings.curriculum.active();
  if (curriculum && !o.path.empty())
    throw InputError(
        "--path: the curriculum generates the training paths; --recipe paper (or --curriculum 0) trains on --path "
        "instead");
  if (!curriculum && o.path.empty())
    throw InputError("--path: required without a curriculum (--recipe paper or --curriculum 0)");
  const SimConfig sim = creature_sim(creature);  // in its own water
  const CreatureProbe probe = probe_creature(plan, sim);
  const Path path = curriculum
                        ? curriculum_paths(st.settings.curriculum, st.settings.seed, 0, probe.body_length).front()
                        : load_path_for_body(o.path, body_length(plan));  // body lengths: this body's
  const FollowCourse course = make_course(plan, probe, path);
  const uint64_t hash = course_hash(course);
  if (o.resume && saved_hash != hash)
    throw InputError(input_message(checkpoint, "course_hash",
                                   "the checkpoint was made with another creature or path than " + o.creature +
                                       (curriculum ? "" : " and " + o.path)));
  // The creature file says which water it swims in (a checkpoint stores only the step).
  st.settings.follow.sim.physics = creature.physics;
  st.settings.follow.sim.drag_model = creature.drag;

  const TrainSettings& s = st.settings;
  const std::string trained_on = trained_on_text(s, std::filesystem::path(o.path).filename().string());
  std::fprintf(
      stderr,
      "train: %s on %s: %d motors, %d hidden units (%zu weights, layout %s), body %.2f m, torso part %d\n"
      "train: population %d, generations %d, %d steps of %.3g s, heading failure %.3g BL, seed %llu%s%s -> %s\n",
      o.creature.c_str(), trained_on.c_str(), course.dof, st.hidden,
      NetworkShape{course.dof, st.hidden, s.layout}.weight_count(), layout_name(s.layout), course.body_length,
      course.torso, s.population, s.generations, s.steps, s.follow.sim.dt, s.follow.heading_failure_bl,
      (unsigned long long)s.seed, mpi_ranks() > 1 ? (", " + std::to_string(mpi_ranks()) + " MPI ranks").c_str() : "",
      o.resume ? " (resumed)" : "", o.out.c_str());
  TrainRunOptions ro;
  ro.out_dir = o.out;
  ro.brain_name = o.brain_name;
  ro.trained_on = trained_on;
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
  const BrainIndividual& best = st.saved();
  if (st.champion >= 0) {
    const ValidationSummary& v = st.champion_summary;
    std::fprintf(stderr,
                 "train: saved the elite best on %d validation paths: %d strayed over %.1f BL, %d heading failures, "
                 "mean distance median %.2f BL, worst %.2f, %.2f BL/s along; %.1f s -> %s/best.creature.json "
                 "(brain \"%s\")\n",
                 v.course.paths, v.strays, kValidationStrayBl, v.course.heading_failures, v.course.median_distance_bl,
                 v.course.worst_distance_bl, v.course.median_speed_bl_per_s, wall, o.out.c_str(), o.brain_name.c_str());
  } else {
    std::fprintf(stderr,
                 "train: best fitness %.4f (%s): mean distance %.2f BL, progress %.2f on the training path; "
                 "%.1f s -> %s/best.creature.json (brain \"%s\")\n",
                 best.result.fitness, group_name(best.result.group), best.result.mean_distance / course.body_length,
                 best.result.progress, wall, o.out.c_str(), o.brain_name.c_str());
  }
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
      "--resume continues from it exactly). By default (--recipe paths) every generation trains on\n"
      "new generated paths (turns to 1 body length, corners to 120 degrees, hairpins, 3D) with a bend\n"
      "output per motor and speed discounted by distance (k4): beyond the paper, see docs/training.md.\n"
      "A body of 1.5 BL/s and more trains with --recipe fast unless another is asked for; --recipe\n"
      "paper --path FILE is the paper's form. The defaults below are the paths recipe's; an option\n"
      "given changes the chosen recipe.");
  app->add_option("--creature", o->creature, "Stage-1 creature file (.creature.json)")->required();
  // Not settings: --path and --recipe say where the paths and the settings come from.
  app->add_option("--path", o->path, "Training path (.path.json), with --curriculum 0 (the paper's form)");
  std::vector<std::string> recipes;  // brain/train_recipe.h kTrainRecipes
  std::string recipe_help = "Where the settings start (default: fast for a body of 1.5 BL/s and more, else paths):";
  for (TrainRecipe r : kTrainRecipes) {
    recipes.push_back(recipe_name(r));
    recipe_help += std::string("\n") + recipe_name(r) + ": " + recipe_summary(r);
  }
  app->add_option("--recipe", o->recipe, recipe_help)->check(CLI::IsMember(recipes));
  // The settings' options are named and range-checked by brain/train_settings_fields.h and
  // parse into o->values; a table row with an option needs its line here (checked below).
  add_field_option(app, train_field("curriculum_paths"), o->values,
                   "Generated training paths per generation, new every generation, from the seed (default 3; "
                   "0: train on --path alone, as the paper)");
  add_field_option(app, train_field("curriculum_length_bl"), o->values,
                   "Length of each generated path in body lengths (default 10)");
  add_field_option(app, train_field("curriculum_ramp"), o->values,
                   "Generations until the generated paths reach full difficulty (default 15)");
  add_field_option(app, train_field("validation_paths"), o->values,
                   "With a curriculum: the saved brain is the elite that follows best this many generated paths\n"
                   "of 40-60 body lengths that neither training nor the course benchmark uses (default 50; 0: the\n"
                   "last generation's best)");
  // Special: a name from brain/network.h's kBrainLayouts, offered as a list of choices.
  std::vector<std::string> layouts;
  for (BrainLayout l : kBrainLayouts) layouts.push_back(layout_name(l));
  app->add_option("--layout", o->layout,
                  "Network outputs: bend (the paper's plus a bend per motor, default), paper, preview (bend,\n"
                  "and it also sees a point 2 body lengths further along the path: corners coming), or rudder\n"
                  "(preview, and a bend sets the angle of a joint the gait never moves instead of pushing it)")
      ->check(CLI::IsMember(layouts));
  add_field_option(app, train_field("population"), o->values, "Networks per generation (default 120)");
  add_field_option(app, train_field("generations"), o->values, "Generations in total (default 40)");
  add_field_option(app, train_field("steps"), o->values, "Simulation steps of 0.01 s per evaluation (default 4000)");
  add_field_option(app, train_field("hidden"), o->values,
                   "Hidden units (default 0: two per motor with --layout bend, preview or rudder, one with paper)");
  add_field_option(app, train_field("heading_failure_bl"), o->values,
                   "Heading failure in training beyond this distance from the path, in body lengths (default 1.5)");
  // 0 (no ramp) or from kMinHeadingFailureBl up: the table's bounds with validate_curriculum's gap.
  const SettingField<TrainSettings>& start = train_field("curriculum_loose_heading_failure_bl");
  app->add_option(start.option, start.number_at(o->values),
                  "With a curriculum: the heading-failure distance of generation 0, in body lengths, tightening\n"
                  "to --heading-failure as the paths reach full difficulty (default 0: no ramp)")
      ->check(CLI::Range(0.0, 0.0) | in_bounds(closed(kMinHeadingFailureBl, start.bounds.hi)));
  // Special: a word (metres or relative) for the boolean field relative_fitness.
  app->add_option("--fitness", o->fitness_units,
                  "Units of the fitness terms: metres (the paper's: k1 per m, k2 per m/s) or relative (distance in\n"
                  "body lengths, speed as a share of the creature's straight-line speed; docs/training.md)")
      ->check(CLI::IsMember({"metres", "relative"}));
  add_field_option(app, train_field("min_pace"), o->values,
                   "A training run that falls 1.5 body lengths behind this share of the straight-line speed fails\n"
                   "like one that strays (default 0: off)");
  add_field_option(app, train_field("init_sigma"), o->values,
                   "Deviation of generation 0's weights (default 0.1: near the stage-1 gait)");
  add_field_option(app, train_field("mutation_sigma"), o->values, "Deviation of a weight's mutation (default 0.2)");
  add_field_option(app, train_field("k1"), o->values,
                   "Fitness weight of the distance to the path, per m (default 0.1, the paper's)");
  add_field_option(app, train_field("k2"), o->values,
                   "Fitness weight of the speed along the path, per m/s (default 2, the paper's)");
  add_field_option(app, train_field("k3"), o->values,
                   "Fitness weight of the acceleration towards the target, per m/s^2 (default 1, the paper's)");
  add_field_option(app, train_field("k4"), o->values,
                   "Fitness weight of the speed along the path times the distance from it in body lengths (up to 1):\n"
                   "with k4 = k2 speed counts fully at the path and not at all 1 BL off (default 1.5; 0 the paper's)");
  add_field_option(app, train_field("seed"), o->values,
                   "Run seed: the same seed gives the same run on any thread count (default 1)");
  app->add_option("--threads", o->threads,
                  "Evaluation threads (default 0: every core it may use; under mpirun, of each rank)")
      ->check(CLI::Range(0, kMaxThreads));
  app->add_option("--brain-name", o->brain_name, "Name of the brain in the output creature (default \"follow\")");
  app->add_option("--out", o->out, "Output directory")->required();
  app->add_flag("--resume", o->resume, "Continue the run saved in DIR/checkpoint.json");
  // Not a setting: --restarts runs the whole command once per seed (run_restarts).
  app->add_option(
         "--restarts", o->restarts,
         "Train N runs, seeds S, S+1, ... (S = --seed) in DIR/restart-1/ ..., and keep in DIR/best.creature.json\n"
         "the brain that follows best (fewest heading failures, then smallest median distance) on\n"
         "generated paths of the course's set 1, which neither training nor the benchmark uses; writes\n"
         "DIR/restarts.csv (default 1: one run; --resume resumes each). For fast bodies the seed is a\n"
         "lottery (docs/training.md, Restarts and a second brain)")
      ->check(CLI::Range(1, 64));
  app->add_option("--restart-paths", o->restart_paths, "Set-1 paths that choose among the restarts (default 50)")
      ->check(CLI::Range(1, kMaxCoursePaths));
  add_mpi_timeout_option(app, o->mpi_timeout);
  require_field_options(app, train_fields(), "train");
  return {app, [o, app] {
            for (const SettingField<TrainSettings>& f : train_fields())
              if (*f.option && app->count(f.option)) o->given.push_back(f.option);
            return run_train(*o, app);
          }};
}

}  // namespace evo::cli
