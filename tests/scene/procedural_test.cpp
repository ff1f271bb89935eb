// The textures baked at start-up: they tile across their edges.
#include "scene/procedural.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <vector>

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

TEST(Procedural, ACausticSliceBlendsTheTwoNearestFramesAsGlsLinearFilterDoes) {
  Texture3D t;
  t.size = 2;
  t.frames = 4;
  // Frame f's texels are 10 f, 10 f + 1, ...: each frame and texel tell apart.
  for (int f = 0; f < 4; ++f)
    for (int i = 0; i < 4; ++i) t.texels.push_back(uint8_t(10 * f + i));
  uint8_t out[8] = {};
  auto slice = [&](double loop, int stride = 1) {
    std::fill(out, out + 8, uint8_t(255));
    caustic_slice(t, loop, out, stride);
  };
  slice(2.5 / 4.0);  // frame 2's centre: frame 2 exactly
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{20, 21, 22, 23}));
  slice(3.0 / 4.0);  // half way from frame 2's centre to frame 3's
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{25, 26, 27, 28}));
  slice(0.0);  // the loop's start is half way from the last frame back to the first
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{15, 16, 17, 18}));
  slice(-1.0 + 0.75 / 4.0);  // a quarter of the way from frame 0 to frame 1, a loop earlier
  EXPECT_EQ(std::vector<uint8_t>(out, out + 4), (std::vector<uint8_t>{3, 4, 5, 6}));  // 2.5 + texel, rounded up
  slice(7.0 + 0.75 / 4.0);                                                            // and seven loops later
  EXPECT_EQ(out[0], 3);
  slice(2.5 / 4.0, 2);  // every other byte: the others untouched
  EXPECT_EQ(std::vector<uint8_t>(out, out + 8), (std::vector<uint8_t>{20, 255, 21, 255, 22, 255, 23, 255}));
}

}  // namespace
}  // namespace evo
