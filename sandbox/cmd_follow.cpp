// evoquarium follow: a creature with a stage-2 brain follows a path; the report says how well.
// The creature starts on the path's first point, its measured stage-1 swimming direction
// along the first segment, and runs until the path's end, a heading failure (farther than
// the training threshold from the path), a blow-up or --seconds.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "brain/follow.h"
#include "brain/network.h"
#include "brain/path.h"
#include "brain/path_run.h"
#include "brain/train_files.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

struct FollowOptions {
  std::string creature, path, brain, report;
  bool stage1 = false;
  double seconds = 0.0;
};

int run_follow_command(const FollowOptions& o) {
  const Creature creature = load_creature(o.creature);
  const BodyPlan plan = expand(creature.genome);
  const Path path = load_path_for_body(o.path, body_length(plan));
  FollowParams params;
  params.sim = creature_sim(creature);  // the water it was evolved (and trained) in
  const CreatureProbe probe = probe_creature(plan, params.sim);
  const int dof = plan.dof();

  std::optional<Network> net;
  std::string brain_name = "(stage-1 gait)";
  if (!o.stage1) {
    const int index = brain_to_use(creature, o.brain, o.creature);
    if (index < 0) {
      std::fprintf(stderr, "follow: %s has no brain; following with the stage-1 gait alone\n", o.creature.c_str());
    } else {
      net.emplace(network_from_record(creature.brains[size_t(index)], dof, o.creature, index));
      brain_name = creature.brains[size_t(index)].name;
    }
  }

  const PathRun run = run_path(plan, probe, path, net ? &*net : nullptr, params, o.seconds);
  const FollowResult& r = run.result;
  const double body_length = run.body_length;

  const nlohmann::ordered_json report{
      {"creature", o.creature},
      {"path", o.path},
      {"brain", brain_name},
      {"path_units", path_units_name(path.units)},
      {"path_length_m", path.length()},
      {"body_length_m", body_length},
      {"mean_distance_m", r.mean_distance},
      {"max_distance_m", r.max_distance},
      {"mean_distance_bl", r.mean_distance / body_length},
      {"progress", r.progress},
      {"reached_end", r.reached_end},
      {"seconds", r.seconds},
      {"speed_bl_per_s", run.speed_bl_per_s},
      {"blew_up", r.blew_up()},
      {"heading_failure", r.heading_failure()},
  };
  write_file_atomic(o.report, report.dump(2) + "\n");
  std::printf(
      "follow: %s [%s] on %s: mean distance %.3f m (%.2f BL), max %.3f m, progress %.3f, %.1f s, "
      "%.2f BL/s along it%s%s\n",
      o.creature.c_str(), brain_name.c_str(), o.path.c_str(), r.mean_distance, r.mean_distance / body_length,
      r.max_distance, r.progress, r.seconds, run.speed_bl_per_s, r.heading_failure() ? ", heading failure" : "",
      r.blew_up() ? ", blew up" : "");
  return 0;
}

}  // namespace

int brain_to_use(const Creature& creature, const std::string& name, const std::string& file) {
  const int index = name.empty() ? (creature.brains.empty() ? -1 : 0) : find_brain(creature, name);
  if (!name.empty() && index < 0) {
    std::string names;
    for (const BrainRecord& b : creature.brains) names += (names.empty() ? "" : ", ") + b.name;
    throw InputError(
        input_message(file, "brains",
                      "no brain named \"" + name + "\" (" + (names.empty() ? "it has none" : "it has " + names) + ")"));
  }
  return index;
}

Command add_follow(CLI::App& root) {
  auto o = std::make_shared<FollowOptions>();
  CLI::App* app =
      root.add_subcommand("follow",
                          "Make a creature follow a path with one of its brains and report how well it did:\n"
                          "mean_distance_m, max_distance_m, progress (0-1), seconds, speed_bl_per_s (the path's\n"
                          "length reached / seconds / body length), body_length_m, blew_up, heading_failure.\n"
                          "Stops at the path's end.");
  app->add_option("--creature", o->creature, "Creature file with a brain (.creature.json)")->required();
  app->add_option("--path", o->path, "Path to follow (.path.json)")->required();
  app->add_option("--brain", o->brain, "Name of the brain to use (default: the creature's first)");
  app->add_flag("--stage1", o->stage1, "Ignore the brains: the stage-1 gait alone (a baseline)");
  app->add_option("--seconds", o->seconds,
                  "Longest run in simulated seconds (default: 3x the stage-1 time for the path, 20-600 s)")
      ->check(finite_range(0.0, 100000.0));
  app->add_option("--report", o->report, "Report file (.json)")->required();
  return {app, [o] { return run_follow_command(*o); }};
}

}  // namespace evo::cli
