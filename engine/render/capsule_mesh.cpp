#include "render/capsule_mesh.h"

#include <cmath>

namespace evo {

CapsuleMesh make_capsule_mesh(int segments, int rings) {
  CapsuleMesh m;
  const double pi = 3.14159265358979323846;
  // Latitude rows from the start pole (z = -1) to the end pole (z = +1); the equator appears
  // twice, once for each cap.
  const int rows = 2 * (rings + 1);
  for (int row = 0; row < rows; ++row) {
    const bool end_cap = row > rings;
    const int k = end_cap ? row - 1 : row;  // 0..2*rings along the latitude
    const double lat = -0.5 * pi + pi * double(k) / double(2 * rings);
    for (int s = 0; s <= segments; ++s) {
      const double lon = 2.0 * pi * double(s) / double(segments);
      CapsuleVertex v;
      v.dir[0] = float(std::cos(lat) * std::cos(lon));
      v.dir[1] = float(std::cos(lat) * std::sin(lon));
      v.dir[2] = float(std::sin(lat));
      v.end = end_cap ? 1.0f : 0.0f;
      m.vertices.push_back(v);
    }
  }
  const int stride = segments + 1;
  for (int row = 0; row + 1 < rows; ++row)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(row * stride + s), b = a + 1;
      const uint32_t c = a + uint32_t(stride), d = c + 1;
      // Rows go up in z, longitude turns counter-clockwise about +z: (a, b, d) faces outward.
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  return m;
}

}  // namespace evo
