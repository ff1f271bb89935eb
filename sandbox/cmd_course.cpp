// evoquarium course: a creature's brain over a fixed set of generated paths it never trained
// on (brain/path_gen.h: the same seeds every time), and the presets if asked, each run as
// `follow` runs it; per path and in summary: mean distance, progress, heading failures and
// the speed along the path beside the creature's straight-line speed (as `swim` measures it).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "brain/course.h"
#include "brain/train_files.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "evolve/swim_fitness.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

namespace fs = std::filesystem;

struct CourseCommandOptions {
  std::string creature, brain, json, presets_dir = std::string(EVQ_SOURCE_DIR) + "/assets/paths";
  int paths = 50, set = 0, threads = 0;
  bool presets = false, stage1 = false;
  double seconds = 0.0;
};

std::vector<CoursePath> preset_paths(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().string().size() > 10 &&
        e.path().string().compare(e.path().string().size() - 10, 10, ".path.json") == 0)
      files.push_back(e.path().string());
  if (ec) throw InputError(input_message(dir, "", "cannot read the presets folder: " + ec.message()));
  std::sort(files.begin(), files.end());
  std::vector<CoursePath> paths;
  for (const std::string& f : files) paths.push_back({fs::path(f).stem().stem().string(), load_path(f), 0});
  return paths;
}

nlohmann::ordered_json summary_json(const CourseSummary& s) {
  return {{"paths", s.paths},
          {"median_mean_distance_bl", s.median_distance_bl},
          {"worst_mean_distance_bl", s.worst_distance_bl},
          {"median_progress", s.median_progress},
          {"worst_progress", s.worst_progress},
          {"heading_failures", s.heading_failures},
          {"blow_ups", s.blow_ups},
          {"median_speed_bl_per_s", s.median_speed_bl_per_s},
          {"worst_speed_bl_per_s", s.worst_speed_bl_per_s}};
}

void print_summary(const char* label, const CourseSummary& s, double straight) {
  if (s.paths == 0) return;
  std::printf(
      "%-10s %3d paths: mean distance median %.2f BL, worst %.2f BL | progress median %.2f, worst %.2f | "
      "%d heading failures%s | speed along median %.2f BL/s (%.0f%% of straight), worst %.2f BL/s\n",
      label, s.paths, s.median_distance_bl, s.worst_distance_bl, s.median_progress, s.worst_progress,
      s.heading_failures, s.blow_ups ? (", " + std::to_string(s.blow_ups) + " blew up").c_str() : "",
      s.median_speed_bl_per_s, straight > 0.0 ? 100.0 * s.median_speed_bl_per_s / straight : 0.0,
      s.worst_speed_bl_per_s);
}

int run_course_command(const CourseCommandOptions& o) {
  const Creature creature = load_creature(o.creature);
  const BodyPlan plan = expand(creature.genome);
  if (plan.dof() < 1) throw InputError(input_message(o.creature, "genome", "the body has no joint to steer with"));
  FollowParams params;
  params.sim = creature_sim(creature);  // the water it was evolved (and trained) in

  std::optional<Network> net;
  std::string brain_name = "(stage-1 gait)", trained_on;
  if (!o.stage1) {
    const int index = brain_to_use(creature, o.brain, o.creature);
    if (index < 0)
      throw InputError(input_message(o.creature, "brains", "the creature has no brain (--stage1 for the gait alone)"));
    net.emplace(network_from_record(creature.brains[size_t(index)], plan.dof(), o.creature, index));
    brain_name = creature.brains[size_t(index)].name;
    trained_on = creature.brains[size_t(index)].trained_on;
  }

  std::vector<CoursePath> paths = generated_course(o.paths, o.set);
  const size_t generated = paths.size();
  if (o.presets)
    for (CoursePath& p : preset_paths(o.presets_dir)) paths.push_back(std::move(p));
  if (paths.empty()) throw InputError(input_message("", "--paths", "no paths to run (--paths 0 without --presets)"));
  // Fail before the runs, not after them, if the report has nowhere to go.
  if (!o.json.empty()) {
    const fs::path dir = fs::path(o.json).parent_path();
    if (!dir.empty() && !fs::is_directory(dir))
      throw InputError(input_message(o.json, "", "cannot write: no folder " + dir.string()));
  }

  const SwimReport straight = measure_swim(plan, kSpeedReportSeconds, params.sim);
  std::fprintf(stderr, "course: %s [%s] over %zu generated paths (set %d, seeds %llu-%llu)%s, %s\n", o.creature.c_str(),
               brain_name.c_str(), generated, o.set, (unsigned long long)course_seed(o.set, 0),
               (unsigned long long)course_seed(o.set, std::max(0, o.paths - 1)),
               o.presets ? (" and " + std::to_string(paths.size() - generated) + " presets").c_str() : "",
               o.seconds > 0.0 ? ("at most " + std::to_string(int(o.seconds)) + " s each").c_str()
                               : "each at most 3x the gait's time for it (20-600 s)");
  CourseOptions co;
  co.seconds = o.seconds;
  co.threads = o.threads;
  ProgressBar bar("course", double(paths.size()));
  co.progress = [&bar](size_t done, size_t) { bar.update(double(done)); };
  const std::vector<CourseRun> runs = run_course(plan, params, net ? &*net : nullptr, paths, co);
  bar.finish();

  const std::vector<CourseRun> gen_runs(runs.begin(), runs.begin() + long(generated));
  const std::vector<CourseRun> preset_runs(runs.begin() + long(generated), runs.end());
  std::printf("%-24s %7s %8s %8s %8s %8s %7s\n", "path", "len BL", "mean BL", "max BL", "progress", "BL/s", "seconds");
  nlohmann::ordered_json per_path = nlohmann::ordered_json::array();
  for (const CourseRun& r : runs) {
    const FollowResult& f = r.run.result;
    const bool seen = !trained_on.empty() && r.seed == 0 && trained_on.find(r.name) != std::string::npos;
    std::printf("%-24s %7.1f %8.2f %8.2f %8.2f %8.2f %7.1f%s%s%s\n", r.name.c_str(),
                r.run.path_length / r.run.body_length, r.run.mean_distance_bl(), f.max_distance / r.run.body_length,
                f.progress, r.run.speed_bl_per_s, f.seconds, f.heading_failure() ? "  heading failure" : "",
                f.blew_up() ? "  blew up" : "", seen ? "  (trained on it)" : "");
    per_path.push_back({{"name", r.name},
                        {"seed", r.seed},
                        {"units", path_units_name(r.units)},
                        {"length_bl", r.run.path_length / r.run.body_length},
                        {"mean_distance_bl", r.run.mean_distance_bl()},
                        {"max_distance_bl", f.max_distance / r.run.body_length},
                        {"progress", f.progress},
                        {"reached_end", f.reached_end},
                        {"heading_failure", f.heading_failure()},
                        {"blew_up", f.blew_up()},
                        {"seconds", f.seconds},
                        {"speed_bl_per_s", r.run.speed_bl_per_s},
                        {"trained_on", seen}});
  }
  const CourseSummary all = summarise_course(runs), gen = summarise_course(gen_runs),
                      pre = summarise_course(preset_runs);
  print_summary("generated", gen, straight.speed_bl_per_s);
  print_summary("presets", pre, straight.speed_bl_per_s);
  if (gen.paths && pre.paths) print_summary("all", all, straight.speed_bl_per_s);
  std::printf("straight-line speed %.3f BL/s (swim, %.0f s from rest); speed along the paths / straight: median %.2f\n",
              straight.speed_bl_per_s, kSpeedReportSeconds,
              straight.speed_bl_per_s > 0.0 ? all.median_speed_bl_per_s / straight.speed_bl_per_s : 0.0);
  if (!o.json.empty()) {
    nlohmann::ordered_json j{
        {"creature", o.creature},
        {"brain", brain_name},
        {"set", o.set},
        {"body_length_m", body_length(plan)},
        {"straight_speed_bl_per_s", straight.speed_bl_per_s},
        {"speed_ratio", straight.speed_bl_per_s > 0.0 ? all.median_speed_bl_per_s / straight.speed_bl_per_s : 0.0},
        {"all", summary_json(all)},
        {"generated", summary_json(gen)},
        {"presets", summary_json(pre)},
        {"paths", per_path}};
    write_file_atomic(o.json, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

Command add_course(CLI::App& root) {
  auto o = std::make_shared<CourseCommandOptions>();
  CLI::App* app =
      root.add_subcommand("course",
                          "Run a creature's brain over a fixed set of generated paths in body lengths (turns down to\n"
                          "1 BL radius, corners up to 120 degrees, hairpins, cusps, climbs and dives; the same seeds\n"
                          "every time) and, with --presets, every preset: mean distance, progress, heading failures\n"
                          "and speed along each path, their median and worst, beside the straight-line speed.");
  app->add_option("--creature", o->creature, "Creature file with a brain (.creature.json)")->required();
  app->add_option("--brain", o->brain, "Name of the brain to use (default: the creature's first)");
  app->add_flag("--stage1", o->stage1, "Ignore the brains: the stage-1 gait alone (a baseline)");
  app->add_option("--paths", o->paths, "How many generated paths (default 50)")->check(CLI::Range(0, kMaxCoursePaths));
  app->add_option("--seed", o->set,
                  "Which set of generated paths (default 0, the benchmark's; set S uses the seeds\n"
                  "1000000000 + 1000 S + i)")
      ->check(CLI::Range(0, kMaxCourseSets - 1));
  app->add_flag("--presets", o->presets, "Also every preset in assets/paths/");
  app->add_option("--presets-dir", o->presets_dir, "Where the presets are (default: the bundled assets/paths/)");
  app->add_option("--seconds", o->seconds,
                  "Longest run per path in simulated seconds (default: 3x the stage-1 time, 20-600 s)")
      ->check(finite_range(0.0, 100000.0));
  app->add_option("--json", o->json, "Also write the results to this file (.json)");
  app->add_option("--threads", o->threads, "Worker threads (default: every core); never changes the result")
      ->check(CLI::Range(0, 256));
  return {app, [o] { return run_course_command(*o); }};
}

}  // namespace evo::cli
