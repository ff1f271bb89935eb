// evoquarium export: a creature as an animated glTF 2.0 model for game engines.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "export/export_creature.h"
#include "export/sample.h"
#include "genome/creature_file.h"

namespace evo::cli {

Command add_export(CLI::App& root) {
  struct Options {
    std::string creature, out;
    exporter::CreatureExportOptions opt;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app =
      root.add_subcommand("export",
                          "Export a creature as glTF 2.0 (metres, +Y up): a skeleton of joint pivots with a capsule\n"
                          "per body part, and the clips \"swim\" (one controller period, looping in place) and,\n"
                          "with --path, \"follow\" (the run along the path, with root motion).\n"
                          "FILE.glb is binary; FILE.gltf is JSON with the buffer embedded (or FILE.bin with\n"
                          "--side-buffer).");
  app->add_option("--creature", o->creature, "Creature file (.creature.json)")->required();
  app->add_option("--path", o->opt.path_file, "Path file (.path.json): adds the \"follow\" clip");
  app->add_option("--brain", o->opt.brain, "Which of the creature's brains follows the path (default: the first)");
  app->add_option("--seconds", o->opt.follow_seconds,
                  "Longest \"follow\" run, s (default: 3x what the stage-1 gait needs for the path's\n"
                  "length, within 20-600 s; it ends early at the path's end)")
      ->check(finite_range(0.1, 3600.0));
  app->add_option("--fps", o->opt.fps, "Key frames per second (default 30)")->check(finite_range(1.0, 240.0));
  app->add_flag("--skinned", o->opt.skinned, "One smooth skinned mesh over the skeleton instead of rigid capsules");
  app->add_flag("--side-buffer", o->opt.side_buffer, ".gltf only: write the buffer to FILE.bin beside it");
  app->add_option("--out", o->out, "Output FILE.glb or FILE.gltf")->required();
  return {app, [o] {
            const Creature c = load_creature(o->creature);
            o->opt.source = o->creature;
            const exporter::CreatureExportReport r = exporter::export_creature(c, o->out, o->opt);
            const bool spread = r.loop_error_m > exporter::kSpreadLoopGapAbove;
            std::printf("%s: %d parts (torso: part %d), swim %.3f s in %d keys (%s %.2g mm, %.2g deg%s)",
                        o->out.c_str(), r.parts, r.torso, r.swim_seconds, r.swim_keys,
                        spread ? "the gait misses its start by" : "loop closure", r.loop_error_m * 1e3,
                        r.loop_error_rad * 57.29577951308232, spread ? ", spread over the loop" : "");
            if (r.follow_keys > 0)
              std::printf(", follow (brain \"%s\") %.2f s in %d keys, %.0f%% of the path%s", r.brain.c_str(),
                          r.follow_seconds, r.follow_keys, 100.0 * r.follow_progress,
                          r.follow_reached_end ? " (reached its end)" : "");
            std::printf(", %zu bytes\n", r.bytes);
            return 0;
          }};
}

}  // namespace evo::cli
