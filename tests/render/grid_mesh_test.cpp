// The water's screen grid and the sand's disc: counts, the screen covered corner to corner,
// and one winding throughout.
#include "render/grid_mesh.h"

#include <gtest/gtest.h>
#include <cmath>

namespace evo {
namespace {

// Twice the signed area of triangle t, its corners taken through `to_xy`.
template <class ToXy>
float twice_area(const GridMesh& g, size_t t, ToXy to_xy) {
  float x[3], y[3];
  for (int k = 0; k < 3; ++k)
    to_xy(g.vertices[2 * g.indices[t + size_t(k)]], g.vertices[2 * g.indices[t + size_t(k)] + 1], &x[k], &y[k]);
  return (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
}

TEST(GridMesh, TheScreenGridCoversTheScreenCounterClockwise) {
  const int nx = 48, ny = 28;  // the renderer's
  const GridMesh g = screen_grid(nx, ny);
  ASSERT_EQ(g.vertices.size(), size_t(2 * (nx + 1) * (ny + 1)));
  ASSERT_EQ(g.indices.size(), size_t(6 * nx * ny));
  EXPECT_EQ(g.vertices[0], -1.0f);
  EXPECT_EQ(g.vertices[1], -1.0f);
  EXPECT_EQ(g.vertices[g.vertices.size() - 2], 1.0f);
  EXPECT_EQ(g.vertices[g.vertices.size() - 1], 1.0f);
  double area = 0.0;
  for (size_t t = 0; t < g.indices.size(); t += 3) {
    const float a = twice_area(g, t, [](float u, float v, float* x, float* y) { *x = u, *y = v; });
    EXPECT_GT(a, 0.0f) << "triangle " << t / 3;
    area += 0.5 * double(a);
  }
  EXPECT_NEAR(area, 4.0, 1e-4);  // the NDC square, once
}

TEST(GridMesh, TheDiscGridHasItsRingsAndSpokesAndOneWinding) {
  const int rings = 40, spokes = 64;  // the renderer's
  const GridMesh g = disc_grid(rings, spokes);
  ASSERT_EQ(g.vertices.size(), size_t(2 * (rings + 1) * (spokes + 1)));
  ASSERT_EQ(g.indices.size(), size_t(6 * rings * spokes));
  for (uint32_t i : g.indices) EXPECT_LT(size_t(i), g.vertices.size() / 2);
  EXPECT_EQ(g.vertices[g.vertices.size() - 2], 1.0f);                 // the outer ring
  EXPECT_NEAR(g.vertices[g.vertices.size() - 1], 6.2831853f, 1e-6f);  // a full turn
  // As the sand shader places them (radius the square of the ring coordinate), every
  // triangle but those meeting at the centre has area and turns counter-clockwise; together they
  // are the inscribed 64-gon of the unit disc.
  double area = 0.0;
  int degenerate = 0;
  for (size_t t = 0; t < g.indices.size(); t += 3) {
    const float a = twice_area(g, t, [](float u, float ang, float* x, float* y) {
      *x = u * u * std::cos(ang);
      *y = u * u * std::sin(ang);
    });
    if (std::abs(a) < 1e-9f) {
      ++degenerate;
      continue;
    }
    EXPECT_GT(a, 0.0f) << "triangle " << t / 3;
    area += 0.5 * double(a);
  }
  EXPECT_EQ(degenerate, spokes);  // one a cell on the centre
  EXPECT_NEAR(area, 0.5 * spokes * std::sin(6.283185307179586 / spokes), 1e-4);
}

}  // namespace
}  // namespace evo
