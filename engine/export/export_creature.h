#pragma once
// The whole export of one creature: simulate, sample the clips, build and write the glTF.
// What `evoquarium export` and the sandbox call.
#include <optional>
#include <string>

#include "brain/path.h"
#include "genome/creature.h"

namespace evo::exporter {

struct CreatureExportOptions {
  double fps = 30.0;  // key rate of the clips
  // Longest "follow" run (it stops early at the path's end); 0: three times what the stage-1
  // gait needs for the path's length, within [20 s, 600 s], as `evoquarium follow`.
  double follow_seconds = 0.0;
  bool skinned = false;      // one smooth skinned mesh instead of rigid capsules
  bool side_buffer = false;  // .gltf only: buffer in FILE.bin instead of embedded
  std::string path_file;     // "" = no "follow" clip
  std::optional<Path> path;  // or the path itself (used instead of path_file when set)
  std::string brain;         // which of the creature's brains follows ("" = the first)
  std::string source;        // the creature's file, for error messages ("" = its name)
};

struct CreatureExportReport {
  int parts = 0;
  int torso = 0;
  int swim_keys = 0;
  double swim_seconds = 0.0;  // = the controller period
  double loop_error_m = 0.0;  // see SwimSample
  double loop_error_rad = 0.0;
  int follow_keys = 0;  // 0 when there is no "follow" clip
  double follow_seconds = 0.0;
  double follow_progress = 0.0;  // share of the path reached
  bool follow_reached_end = false;
  std::string brain;  // the brain that followed
  size_t bytes = 0;   // size of the written file (the .gltf with its .bin)
};

// Throws InputError for a bad path file, an output that is not .glb/.gltf or cannot be
// written, a path with a creature that has no brain (or not the one named), a brain that does
// not fit the body; std::runtime_error if the simulation blows up. Writes nothing unless
// everything succeeded.
CreatureExportReport export_creature(const Creature& creature, const std::string& out,
                                     const CreatureExportOptions& options = {});

}  // namespace evo::exporter
