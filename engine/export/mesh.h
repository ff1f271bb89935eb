#pragma once
// Triangle meshes for export: the capsule of one part, and (mesh_skinned.h) one smooth skin
// over a whole body. Plain arrays, ready to be copied into glTF buffers.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace evo::exporter {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit, one per position
  std::vector<uint32_t> indices;   // three per triangle, counter-clockwise seen from outside
};

// A capsule around the local z axis, centred on the origin: a cylinder of length `length`
// from z = -length/2 to +length/2 and a hemisphere of `radius` on each end. `segments`
// vertices around (>= 3), `rings` latitude steps per hemisphere (>= 1). Normals are exact
// (radial on the cylinder, from the cap centre on the caps), so shading is smooth across the
// seams. Poles are single vertices.
TriangleMesh make_capsule(double radius, double length, int segments = 16, int rings = 6);

// Corner-wise bounds of the positions (the accessor min/max glTF requires).
void bounds(const std::vector<glm::vec3>& points, glm::vec3* lo, glm::vec3* hi);

}  // namespace evo::exporter
