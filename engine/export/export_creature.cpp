#include "export/export_creature.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "brain/follow.h"
#include "brain/network.h"
#include "brain/path_run.h"
#include "brain/train_files.h"
#include "core/error.h"
#include "export/gltf_writer.h"
#include "export/rig.h"
#include "export/sample.h"
#include "export/sample_follow.h"
#include "genome/expand.h"

namespace evo::exporter {

namespace {

// The brain that follows: the one named, or the first. A path without a brain is an error,
// not a silent stage-1 swim past the path: the clip is called "follow".
int choose_brain(const Creature& c, const std::string& name, const std::string& source) {
  if (c.brains.empty())
    throw InputError(input_message(source, "brains",
                                   "the creature has no brain to follow a path with "
                                   "(train one: evoquarium train)"));
  if (name.empty()) return 0;
  const int index = find_brain(c, name);
  if (index < 0) {
    std::string names;
    for (const BrainRecord& b : c.brains) names += (names.empty() ? "" : ", ") + b.name;
    throw InputError(input_message(source, "brains", "no brain named \"" + name + "\" (it has " + names + ")"));
  }
  return index;
}

}  // namespace

CreatureExportReport export_creature(const Creature& creature, const std::string& out,
                                     const CreatureExportOptions& options) {
  const GltfFormat format = format_for(out);  // fail on bad input before simulating
  const std::string source = options.source.empty() ? creature.name : options.source;
  std::optional<Path> path = options.path;
  if (!path && !options.path_file.empty()) path = load_path(options.path_file);
  const BodyPlan plan = expand(creature.genome);
  // A path in body lengths is this body's size.
  if (path) path = scale_to_body(*path, body_length(plan), options.path_file.empty() ? source : options.path_file);
  CreatureExportReport report;

  std::optional<Network> brain;
  if (path) {
    const int index = choose_brain(creature, options.brain, source);
    brain.emplace(network_from_record(creature.brains[size_t(index)], plan.dof(), source, index));
    report.brain = creature.brains[size_t(index)].name;
  }

  SwimSampling sampling;
  sampling.fps = options.fps;
  sampling.physics = creature.physics;
  sampling.drag = creature.drag;
  const SwimSample swim = sample_swim(plan, sampling);
  const Rig rig = make_rig(plan, swim.torso, creature.name.empty() ? "creature" : creature.name);
  std::vector<Clip> clips{swim.clip};
  report.parts = int(rig.parts.size());
  report.torso = swim.torso;
  report.swim_keys = int(swim.clip.times.size());
  report.swim_seconds = swim.clip.duration();
  report.loop_error_m = swim.loop_error_m;
  report.loop_error_rad = swim.loop_error_rad;

  if (path) {
    FollowParams params;
    params.sim = creature_sim(creature);
    const CreatureProbe probe = probe_creature(plan, params.sim);
    const FollowCourse course = make_course(plan, probe, *path);
    FollowSampling fs;
    fs.fps = options.fps;
    fs.seconds =
        options.follow_seconds > 0.0 ? options.follow_seconds : follow_seconds_limit(path->length(), probe.speed);
    const FollowSample follow = sample_follow(course, &*brain, params, fs);
    clips.push_back(follow.clip);
    report.follow_keys = int(follow.clip.times.size());
    report.follow_seconds = follow.clip.duration();
    report.follow_progress = follow.progress;
    report.follow_reached_end = follow.reached_end;
  }

  ExportOptions gltf;
  gltf.skinned = options.skinned;
  const bool side = options.side_buffer && format == GltfFormat::Gltf;
  write_model(build_model(rig, clips, gltf), out, side);

  std::error_code ec;
  report.bytes = size_t(std::filesystem::file_size(out, ec));
  if (side)
    report.bytes += size_t(std::filesystem::file_size(std::filesystem::path(out).replace_extension(".bin"), ec));
  return report;
}

}  // namespace evo::exporter
