// evoquarium curriculum: writes the paths stage-2 training generates (brain/curriculum.h) as
// path files, sized for a creature: to see what a run trains on, or, with a seed no run used,
// a set of paths a brain never saw to test it on.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "brain/curriculum.h"
#include "brain/torso.h"
#include "brain/train_settings_fields.h"
#include "commands.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

struct CurriculumOptions {
  std::string creature, out;
  uint64_t seed = 1;
  int generation = 0, paths = 3, ramp = CurriculumSettings{}.ramp_generations;
  double length = CurriculumSettings{}.length_bl, difficulty = -1.0;
};

int run_curriculum(const CurriculumOptions& o) {
  const Creature creature = load_creature(o.creature);
  const BodyPlan plan = expand(creature.genome);
  const double body_length = probe_creature(plan, creature_sim(creature)).body_length;
  CurriculumSettings c;
  c.paths = o.paths;
  c.length_bl = o.length;
  c.ramp_generations = o.ramp;
  const double d = o.difficulty >= 0.0 ? o.difficulty : curriculum_difficulty(c, o.generation);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw InputError(input_message(o.out, "", "cannot create the directory: " + ec.message()));
  for (int i = 0; i < o.paths; ++i) {
    const Path p = generated_path(o.seed, o.generation, i, d, o.length, body_length);
    char name[32];
    std::snprintf(name, sizeof name, "/path-%02d.path.json", i);
    save_path(o.out + name, p);
  }
  std::printf("curriculum: %d paths of %.3g BL (body %.3f m), seed %llu, generation %d, difficulty %.3g -> %s\n",
              o.paths, o.length, body_length, (unsigned long long)o.seed, o.generation, d, o.out.c_str());
  return 0;
}

}  // namespace

Command add_curriculum(CLI::App& root) {
  auto o = std::make_shared<CurriculumOptions>();
  CLI::App* app =
      root.add_subcommand("curriculum",
                          "Write the training paths `train` generates for a seed and generation (turns down to 1 body\n"
                          "length, corners up to 120 degrees, hairpins, climbs and dives), sized for a creature, as\n"
                          "DIR/path-NN.path.json. With a seed no run used they are paths a brain never saw.");
  app->add_option("--creature", o->creature, "Creature whose body length sizes the paths")->required();
  app->add_option("--seed", o->seed, "Run seed (default 1)");
  app->add_option("--generation", o->generation, "Generation (default 0)")->check(CLI::Range(0, 1000000));
  app->add_option("--paths", o->paths, "How many paths (default 3)")->check(CLI::Range(1, 1000));
  // The bounds `train` gives the same settings (brain/train_settings_fields.h).
  app->add_option("--length", o->length, "Length of each path in body lengths (default 10)")
      ->check(in_bounds(train_field("curriculum_length_bl").bounds));
  const Bounds ramp = train_field("curriculum_ramp").bounds;
  app->add_option("--ramp", o->ramp, "Generations to full difficulty (default 15)")
      ->check(CLI::Range(int(ramp.lo), int(ramp.hi)));
  app->add_option("--difficulty", o->difficulty, "Difficulty 0-1 (default: the generation's)")
      ->check(finite_range(0.0, 1.0));
  app->add_option("--out", o->out, "Output directory")->required();
  return {app, [o] { return run_curriculum(*o); }};
}

}  // namespace evo::cli
