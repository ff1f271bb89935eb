// The textures baked at start-up: they tile across their edges.
#include "scene/procedural.h"

#include <gtest/gtest.h>
#include <cmath>

namespace evo {
namespace {

// Mean absolute difference between columns a and b of one channel.
double column_diff(const std::vector<uint8_t>& t, int size, int channels, int a, int b, int ch,
                   size_t frame_offset = 0) {
  double s = 0.0;
  for (int y = 0; y < size; ++y)
    s += std::abs(int(t[frame_offset + (size_t(y) * size + a) * channels + ch]) -
                  int(t[frame_offset + (size_t(y) * size + b) * channels + ch]));
  return s / size;
}

TEST(Procedural, TexturesTileAcrossTheirEdges) {
  // Across the wrap (last column to first) the change is like any neighbouring columns'.
  const Texture2D noise = bake_noise(64, 4, 3);
  const double inner = column_diff(noise.texels, 64, 1, 30, 31, 0);
  EXPECT_LT(column_diff(noise.texels, 64, 1, 63, 0, 0), 3.0 * inner + 1.0);
  EXPECT_GT(column_diff(noise.texels, 64, 1, 0, 32, 0), inner);  // and it does vary

  const Texture2D sand = bake_sand(64, 5);
  for (int ch : {0, 3})
    EXPECT_LT(column_diff(sand.texels, 64, 4, 63, 0, ch), 3.0 * column_diff(sand.texels, 64, 4, 30, 31, ch) + 2.0);
  for (size_t i = 1; i < sand.texels.size(); i += 4) EXPECT_GT(sand.texels[i], 160);  // normals up

  const Texture3D c = bake_caustics(64, 4, 4, 9);
  ASSERT_EQ(c.texels.size(), 64u * 64u * 4u);
  EXPECT_LT(column_diff(c.texels, 64, 1, 63, 0, 0), 3.0 * column_diff(c.texels, 64, 1, 30, 31, 0) + 2.0);
  int bright = 0, dark = 0;
  for (uint8_t v : c.texels) {
    if (v > 150) ++bright;
    if (v < 60) ++dark;
  }
  EXPECT_GT(bright, 0);                       // filaments
  EXPECT_GT(dark, int(c.texels.size()) / 3);  // and mostly dark cells between them
}

}  // namespace
}  // namespace evo
