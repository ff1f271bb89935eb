#pragma once
// A rig and its clips as a glTF 2.0 model (tinygltf), and atomic writing as .glb or .gltf.
//
// Node layout (an engine sees a skeleton; every node, mesh, material and clip is named):
//   node 0                the creature (scene root, identity, never animated)
//   node 1 + i            part i's joint pivot "<part>_joint": at the part's joint anchor,
//                         axes the part's axes; child of its parent part's pivot (part 0's
//                         is the child of node 0). Clips animate these nodes' translation and
//                         rotation only, so a pivot's rotation is the joint's rotation.
//   node 1 + n + i        part i's capsule "<part>" (rigid variant): child of its pivot, at
//                         +length/2 along the pivot's z; extras hold genome_node, length, radius.
//   node 1 + n            (skinned variant, instead of the capsules) one smooth mesh over the
//                         whole body, skinned to the n pivots (skin "<creature>_skin").
// Node defaults are the rest pose, which is also the skinned mesh's bind pose.
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "export/rig.h"

namespace evo::exporter {

struct ExportOptions {
  bool skinned = false;
  int capsule_segments = 16;  // around each capsule
  int capsule_rings = 6;      // per hemisphere
  double skin_cell = 0.0;     // skinned variant's grid cell, m (0: from the smallest radius)
};

// Node indices of the layout above.
inline int pivot_node(int part) { return 1 + part; }
inline int capsule_node(int part, int part_count) { return 1 + part_count + part; }

// Builds the model. Throws std::invalid_argument when validate(rig, clips) finds a problem.
tinygltf::Model build_model(const Rig& rig, const std::vector<Clip>& clips, const ExportOptions& options = {});

// How a path is written, from its extension (case-insensitive): ".glb" binary; ".gltf" JSON
// with the buffer embedded as a data URI, or (side_buffer) in FILE.bin beside it. Throws
// InputError for any other extension.
enum class GltfFormat { Glb, Gltf };
GltfFormat format_for(const std::string& path);

// Writes atomically (temporary file beside the target, then rename): a failure leaves no
// file behind. A side buffer is written first, and removed again if the .gltf cannot be.
// Throws InputError naming the path.
void write_model(const tinygltf::Model& model, const std::string& path, bool side_buffer = false);

}  // namespace evo::exporter
