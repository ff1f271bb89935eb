#pragma once
// One smooth skin over a whole body for the skinned glTF variant: the surface of the smooth
// union of the rig's capsules (rest pose), extracted with surface nets on a regular grid, with
// up to four joint weights per vertex.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "export/mesh.h"
#include "export/rig.h"

namespace evo::exporter {

struct SkinnedMesh {
  TriangleMesh mesh;                           // rig frame (the bind pose)
  std::vector<std::array<uint8_t, 4>> joints;  // part indices, one set per vertex
  std::vector<glm::vec4> weights;              // matching weights, each set sums to 1
  std::vector<int> triangle_part;              // per triangle: the part it is coloured as
};

// Signed distance (m, negative inside) to the smooth union of the rig's capsules. The union
// is rounded over `blend` metres where capsules meet, so joints get a fillet, not a crease.
double body_distance(const Rig& rig, const glm::dvec3& p, double blend);

// cell: grid spacing, m; 0 picks a third of the smallest radius (coarsened so the grid stays
// within 128 cells a side). Weights: a vertex follows the capsules nearest to its surface,
// w_i ∝ exp(-(d_i - d_min) / σ) with σ = 0.15 × the mean radius, so a vertex on one part
// moves rigidly with it and one at a joint blends the two parts smoothly.
SkinnedMesh make_skinned_mesh(const Rig& rig, double cell = 0.0);

}  // namespace evo::exporter
