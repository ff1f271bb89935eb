#pragma once
// The unit capsule mesh: a UV sphere cut at its equator into two caps; the vertex shader moves
// the caps apart by the cylinder length, so the band between the two equators is the cylinder.
#include <cstdint>
#include <vector>

namespace evo {

struct CapsuleVertex {
  float dir[3];  // unit direction from the cap centre; also the normal
  float end;     // 0: start cap (dir.z <= 0), 1: end cap (dir.z >= 0)
};

struct CapsuleMesh {
  std::vector<CapsuleVertex> vertices;
  std::vector<uint32_t> indices;  // counter-clockwise triangles seen from outside
};

// `segments` around the axis, `rings` latitude steps per cap.
CapsuleMesh make_capsule_mesh(int segments, int rings);

}  // namespace evo
