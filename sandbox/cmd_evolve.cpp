// evoquarium evolve: stage-1 evolution of bodies and motor controllers (docs/stage1.md), in
// parallel, deterministic for a seed whatever the thread count, resumable.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "distributed.h"
#include "evolve/checkpoint.h"
#include "evolve/evaluator.h"
#include "evolve/evolution.h"
#include "evolve/evolve_run.h"
#include "evolve/selection.h"
#include "evolve/settings_fields.h"
#include "evolve/swim_fitness.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

// The command's defaults: sized to finish in about 2-4 minutes on 2 cores (10 s swims, as the
// paper's 1000 steps); the paper's scale is 300-500 creatures, 1000-2000 steps. The other
// fields are the struct's.
EvolutionSettings command_defaults() {
  EvolutionSettings s;
  s.population = 100;
  s.generations = 50;
  s.trial.steps = 1000;
  return s;
}

struct EvolveOptions {
  // Every option of evolve/settings_fields.h parses into its field of `values`: a new run's
  // settings; resuming, those given must agree with the checkpoint's (check_given_fields_agree).
  EvolutionSettings values = command_defaults();
  int threads = 0;
  bool phase_offsets = false;
  std::string fitness = "metres";
  DragModel drag = SimConfig{}.drag_model;
  std::vector<std::string> from;  // founders' creature files (a run bred on from them)
  std::string out;
  bool resume = false;
  double mpi_timeout = kDefaultMpiTimeout;
};

// The founders of a run bred on from creature files (evolve/evolution.h founder_mismatch).
std::vector<Genome> load_founders(const std::vector<std::string>& files, const EvolutionSettings& s) {
  std::vector<Genome> founders;
  for (const std::string& file : files) {
    const Creature c = load_creature(file);
    const std::string problem = founder_mismatch(c, s);
    if (!problem.empty()) throw InputError(input_message(file, "", problem + " (--from)"));
    founders.push_back(c.genome);
  }
  return founders;
}

int run_evolve(const EvolveOptions& o, const CLI::App* app) {
  const std::string checkpoint = o.out + "/checkpoint.json";
  EvolutionState state;
  if (o.resume) {
    if (!o.from.empty())
      throw InputError(input_message(
          checkpoint, "", "--from starts a run; the checkpoint holds its population (omit --from to resume)"));
    state = load_checkpoint(checkpoint);
    const EvolutionSettings& s = state.settings;
    // With --resume only --generations (to extend the run, below) and --threads may differ.
    check_given_fields_agree(evolution_fields(), [app](const char* option) { return app->count(option) > 0; }, o.values,
                             s, checkpoint, {"--generations"});
    // Not table options: a flag, a word and a name for their fields.
    check_same(app, "--phase-offsets", checkpoint, "phase_offsets", o.phase_offsets, s.phase_offsets);
    check_same(app, "--fitness", checkpoint, "fitness_in_body_lengths", o.fitness == "body-lengths",
               s.trial.params.in_body_lengths);
    if (app->count("--drag") && o.drag != s.trial.sim.drag_model)
      throw resume_refusal(checkpoint, "sim.drag", drag_model_name(s.trial.sim.drag_model), "--drag",
                           drag_model_name(o.drag));
    if (app->count("--generations")) state.settings.generations = o.values.generations;
    if (state.generation + 1 > state.settings.generations)
      throw InputError(input_message(checkpoint, "generation",
                                     std::to_string(state.generation + 1) +
                                         " generations already done, --generations " +
                                         std::to_string(state.settings.generations) + " asks for fewer"));
  } else {
    EvolutionSettings s = o.values;
    s.phase_offsets = o.phase_offsets;
    s.trial.params.in_body_lengths = o.fitness == "body-lengths";
    s.trial.sim.drag_model = o.drag;
    const std::string problem = validate_settings(s);
    if (!problem.empty()) throw InputError(input_message("", "", problem));
    state = start_evolution(s);
    state.founders = load_founders(o.from, s);
  }

  // Fail before the first generation, not after it, if DIR cannot be made.
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw InputError(input_message(o.out, "", "cannot create directory: " + ec.message()));

  const std::unique_ptr<Evaluator> evaluator = make_swim_evaluator(o.threads, o.mpi_timeout);
  const EvolutionSettings& s = state.settings;
  std::fprintf(
      stderr,
      "evolve: population %d, generations %d, %d steps of %.3g s, %s drag, seed %llu, %d threads%s%s%s%s -> %s\n",
      s.population, s.generations, s.trial.steps, s.trial.sim.dt, drag_model_name(s.trial.sim.drag_model),
      (unsigned long long)s.seed, evaluator->concurrency(), fitness_terms_text(s.trial).c_str(),
      mpi_ranks() > 1 ? (" on " + std::to_string(mpi_ranks()) + " MPI ranks").c_str() : "",
      o.from.empty() ? "" : (", bred on from " + std::to_string(o.from.size()) + " creature file(s)").c_str(),
      o.resume ? " (resumed)" : "", o.out.c_str());
  EvolveRunOptions ro;
  ro.out_dir = o.out;
  try {
    run_evolution(state, *evaluator, ro);
  } catch (const InputError&) {
    throw;  // a file that cannot be written: its own message
  } catch (const std::runtime_error& e) {
    if (mpi_ranks() == 1) throw;
    // A lost rank: the files are those of the last complete generation (state is unchanged).
    throw std::runtime_error(std::string(e.what()) + "; " + o.out + " holds generation " +
                             std::to_string(state.generation) + " complete (--resume continues)");
  }
  write_population_files(o.out, state, elite_count(s.population, s.selection.elite_fraction));
  const GenerationStats& last = state.history.back();
  double total = 0.0;
  for (const GenerationStats& g : state.history) total += g.seconds;
  std::fprintf(stderr,
               "evolve: best fitness %.4f after %d generations (%.1f s of evolution) -> %s/best.creature.json\n",
               last.best, state.generation + 1, total, o.out.c_str());
  // Fitness is distance; what a viewer sees is speed for the size. The same measurement as
  // `evoquarium swim` (10 s from rest, the run's water), so the numbers can be compared.
  const std::vector<int> ranked = rank_population(state.population);
  if (!ranked.empty()) {
    const BodyPlan plan = expand(state.population[size_t(ranked[0])].genome);
    const SwimReport r = measure_swim(plan, kSpeedReportSeconds, s.trial.sim);
    char cost[64] = "";
    if (r.has_work) std::snprintf(cost, sizeof cost, ", cost of transport %.3f", r.cost_of_transport);
    std::fprintf(
        stderr, "evolve: the best swims %.3f m/s = %.3f body lengths/s (%zu links, %.2f m) over %.0f s from rest%s%s\n",
        r.speed_m_per_s, r.speed_bl_per_s, plan.parts.size(), r.body_length_m, kSpeedReportSeconds, cost,
        r.blew_up ? " (the simulation blew up)" : "");
  }
  return 0;
}

}  // namespace

Command add_evolve(CLI::App& root) {
  auto o = std::make_shared<EvolveOptions>();
  CLI::App* app = root.add_subcommand(
      "evolve",
      "Evolve swimming creatures (stage 1: bodies and motor controllers, Shim & Kim 2005 §6).\n"
      "Writes DIR/best.creature.json, DIR/population/ (the top 20%, best first), DIR/generations.csv\n"
      "and DIR/checkpoint.json (after every generation; --resume continues from it exactly).\n"
      "The defaults (100 creatures, 50 generations, 1000 steps) take a few minutes on a 2-core\n"
      "machine; the paper's scale is --population 300..500 --steps 1000..2000 (50-300 generations).");
  // The settings' options are named and range-checked by evolve/settings_fields.h.
  add_field_option(app, evolution_field("population"), o->values,
                   "Creatures per generation (default 100; paper 300-500)");
  add_field_option(app, evolution_field("generations"), o->values,
                   "Generations to run in total (default 50; paper 50-300)");
  add_field_option(app, evolution_field("steps"), o->values,
                   "Simulation steps of 0.01 s per evaluation (default 1000; paper 1000-2000)");
  add_field_option(app, evolution_field("seed"), o->values,
                   "Run seed: the same seed gives the same run on any thread count (default 1)");
  app->add_option("--threads", o->threads,
                  "Evaluation threads (default 0: every core it may use; under mpirun, of each rank)")
      ->check(CLI::Range(0, kMaxThreads));
  app->add_flag("--phase-offsets", o->phase_offsets,
                "Evolve a phase shift per motor (paper §9) and a wave gene per recursive node\n"
                "(each further copy runs later, so tails can carry a travelling wave); default off");
  app->add_option("--fitness", o->fitness,
                  "Distances in the fitness: metres (the paper's) or body-lengths (f divided by the body\n"
                  "length: rewards speed for the size, the BL/s the reports give; docs/stage1.md)")
      ->check(CLI::IsMember({"metres", "body-lengths"}));
  add_field_option(app, evolution_field("max_cost_of_transport"), o->values,
                   "Cost-of-transport budget C (not the paper's): the fitness times min(1, C / CoT), CoT the\n"
                   "muscles' positive work / (m g distance) as `swim --json` reports it, so evolution breeds the\n"
                   "farthest swimmer within the budget (docs/stage1.md, Cost budget). Muscle physics only;\n"
                   "default 0: off");
  add_field_option(app, evolution_field("steer.radius_bl"), o->values,
                   "Steering aim R in body lengths (not the paper's): each creature that swims the whole trial\n"
                   "also swims under a few fixed held commands (bends, amplitude scales: what a stage-2 brain\n"
                   "outputs) and its fitness is multiplied by how tightly and fast it turns its worse way (below),\n"
                   "so stage 1 breeds bodies a brain can steer (docs/stage1.md, Steering). Costs about\n"
                   "samples x 6 s of simulation more per creature; default 0: off");
  add_field_option(app, evolution_field("steer.speed_bl"), o->values,
                   "The steering aim's speed V, BL/s: a turn scores min(1, R / radius) x min(1, speed / V)\n"
                   "and the factor is the worse side's best score to the --steer-power (default 1)");
  add_field_option(app, evolution_field("steer.power"), o->values,
                   "The steering factor's exponent: 0.5 (default, sqrt) lets straight speed still count;\n"
                   "1 weighs a turn twice as fast like a body twice as fast");
  add_field_option(app, evolution_field("steer.samples"), o->values,
                   "Held commands each steering probe tries (default 6)");
  add_drag_option(app, o->drag);
  app->add_option("--from", o->from,
                  "Breed on from creature files instead of random genomes: generation 0 holds each file's\n"
                  "genome unchanged and mutants of them in the other slots (docs/stage1.md, Breeding on).\n"
                  "Each must share the run's physics, water and --phase-offsets; not with --resume")
      ->expected(1, -1);
  app->add_option("--out", o->out, "Output directory")->required();
  app->add_flag("--resume", o->resume, "Continue the run saved in DIR/checkpoint.json");
  add_mpi_timeout_option(app, o->mpi_timeout);
  require_field_options(app, evolution_fields(), "evolve");
  return {app, [o, app] { return run_evolve(*o, app); }};
}

}  // namespace evo::cli
