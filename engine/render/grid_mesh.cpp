#include "render/grid_mesh.h"

namespace evo {

GridMesh screen_grid(int nx, int ny) {
  GridMesh g;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      g.vertices.push_back(-1.0f + 2.0f * float(i) / float(nx));
      g.vertices.push_back(-1.0f + 2.0f * float(j) / float(ny));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = uint32_t(j * (nx + 1) + i), b = a + 1, c = a + uint32_t(nx + 1), d = c + 1;
      g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
    }
  return g;
}

GridMesh disc_grid(int rings, int spokes) {
  GridMesh g;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= spokes; ++s) {
      g.vertices.push_back(float(r) / float(rings));
      g.vertices.push_back(6.2831853f * float(s) / float(spokes));
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < spokes; ++s) {
      const uint32_t a = uint32_t(r * (spokes + 1) + s), b = a + 1;
      const uint32_t c = a + uint32_t(spokes + 1), d = c + 1;
      g.indices.insert(g.indices.end(), {a, d, b, a, c, d});
    }
  return g;
}

}  // namespace evo
