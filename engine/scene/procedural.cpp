#include "scene/procedural.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace evo {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// Hash of a lattice cell on a torus of `period` cells: wrapping makes the texture tile.
uint64_t cell_hash(int x, int y, int period, uint64_t seed) {
  x = ((x % period) + period) % period;
  y = ((y % period) + period) % period;
  return stream_seed(seed, uint64_t(x), uint64_t(y));
}

double unit(uint64_t h, int k) { return double((h >> (8 * k)) & 0xffff) / 65535.0; }

uint8_t to_byte(double v) { return uint8_t(std::clamp(std::lround(v * 255.0), 0l, 255l)); }

// Tileable value noise with `period` cells across [0, 1).
double value_noise(double u, double v, int period, uint64_t seed) {
  const double x = u * period, y = v * period;
  const int ix = int(std::floor(x)), iy = int(std::floor(y));
  const double fx = x - ix, fy = y - iy;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  auto h = [&](int a, int b) { return unit(cell_hash(ix + a, iy + b, period, seed), 0); };
  const double top = h(0, 0) + (h(1, 0) - h(0, 0)) * sx;
  const double bottom = h(0, 1) + (h(1, 1) - h(0, 1)) * sx;
  return top + (bottom - top) * sy;
}

double fbm(double u, double v, int period, uint64_t seed) {
  double sum = 0.0, amp = 0.5, norm = 0.0;
  for (int o = 0; o < 4; ++o) {
    sum += amp * value_noise(u, v, period << o, seed + uint64_t(o));
    norm += amp;
    amp *= 0.5;
  }
  return sum / norm;
}

}  // namespace

Texture3D bake_caustics(int size, int frames, int cells, uint64_t seed) {
  Texture3D t;
  t.size = size;
  t.frames = frames;
  t.texels.resize(size_t(size) * size_t(size) * size_t(frames));
  const double cell_px = double(size) / double(cells);
  for (int f = 0; f < frames; ++f) {
    const double phase = kTwoPi * double(f) / double(frames);
    // Cell points of this frame (one per cell, on a closed orbit).
    std::vector<double> px(size_t(cells * cells)), py(size_t(cells * cells));
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        const uint64_t h = cell_hash(i, j, cells, seed);
        const double a = kTwoPi * unit(h, 0), r = 0.18 + 0.17 * unit(h, 2);
        const int turns = 1 + int(h >> 60) % 2;  // whole turns per loop, so the loop closes
        const double ang = a + phase * turns * ((h >> 59) & 1 ? 1 : -1);
        px[size_t(j * cells + i)] = i + 0.5 + 0.5 * unit(h, 4) - 0.25 + r * std::cos(ang);
        py[size_t(j * cells + i)] = j + 0.5 + 0.5 * unit(h, 5) - 0.25 + r * std::sin(ang);
      }
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const double cx = (x + 0.5) / cell_px, cy = (y + 0.5) / cell_px;
        const int ix = int(std::floor(cx)), iy = int(std::floor(cy));
        double f1 = 1e9, f2 = 1e9;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int ci = ix + di, cj = iy + dj;
            const int wi = ((ci % cells) + cells) % cells, wj = ((cj % cells) + cells) % cells;
            const double qx = px[size_t(wj * cells + wi)] + (ci - wi);
            const double qy = py[size_t(wj * cells + wi)] + (cj - wj);
            const double d = std::hypot(qx - cx, qy - cy);
            if (d < f1) {
              f2 = f1;
              f1 = d;
            } else if (d < f2) {
              f2 = d;
            }
          }
        const double edge = f2 - f1;
        // Sharp bright filaments with a softer glow around them.
        const double v = 0.8 * std::exp(-edge * edge * 110.0) + 0.2 * std::exp(-edge * 5.0);
        t.texels[(size_t(f) * size_t(size) + size_t(y)) * size_t(size) + size_t(x)] = to_byte(v);
      }
  }
  return t;
}

void caustic_slice(const Texture3D& t, double loop, uint8_t* out, int stride) {
  if (t.frames <= 0 || t.size <= 0) return;
  const double w = loop * double(t.frames) - 0.5;
  const double below = std::floor(w);
  const double weight = w - below;
  const int f0 = int(((long long)(below) % t.frames + t.frames) % t.frames);
  const int f1 = (f0 + 1) % t.frames;
  const size_t texels = size_t(t.size) * size_t(t.size);
  const uint8_t* a = t.texels.data() + size_t(f0) * texels;
  const uint8_t* b = t.texels.data() + size_t(f1) * texels;
  // Fixed point in 1/256ths: the same blend for every texel, cheap enough for every frame.
  const int wb = int(std::lround(weight * 256.0)), wa = 256 - wb;
  for (size_t i = 0; i < texels; ++i) out[i * size_t(stride)] = uint8_t((wa * a[i] + wb * b[i] + 128) >> 8);
}

Texture2D bake_sand(int size, uint64_t seed) {
  Texture2D t;
  t.size = size;
  t.channels = 4;
  t.texels.resize(size_t(size) * size_t(size) * 4);
  std::vector<double> height(size_t(size) * size_t(size));
  auto at = [&](int x, int y) -> double& {
    x = ((x % size) + size) % size;
    y = ((y % size) + size) % size;
    return height[size_t(y) * size_t(size) + size_t(x)];
  };
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = double(x) / size, v = double(y) / size;
      // Ripples: 7 crests across and 3 down the tile, bent by noise.
      const double warp = fbm(u, v, 4, seed) - 0.5;
      const double ripple = std::sin(kTwoPi * (7.0 * u + 3.0 * v + 1.6 * warp));
      const double sharp = std::pow(0.5 + 0.5 * ripple, 1.6);  // crests narrower than troughs
      at(x, y) = 0.6 * sharp + 0.25 * fbm(u, v, 8, seed + 10) + 0.05 * unit(cell_hash(x, y, size, seed + 20), 0);
    }
  const double strength = 2.2;  // height units per texel to slope
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double dx = (at(x + 1, y) - at(x - 1, y)) * 0.5 * strength;
      const double dz = (at(x, y + 1) - at(x, y - 1)) * 0.5 * strength;
      double nx = -dx, ny = 1.0, nz = -dz;
      const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      nx /= len;
      ny /= len;
      nz /= len;
      const double u = double(x) / size, v = double(y) / size;
      const double grain = unit(cell_hash(x, y, size, seed + 30), 1);
      const double patches = fbm(u, v, 3, seed + 40);
      const double albedo = 0.80 + 0.12 * patches + 0.10 * (grain - 0.5) + 0.10 * (at(x, y) - 0.45);
      uint8_t* p = &t.texels[(size_t(y) * size_t(size) + size_t(x)) * 4];
      p[0] = to_byte(nx * 0.5 + 0.5);
      p[1] = to_byte(ny * 0.5 + 0.5);
      p[2] = to_byte(nz * 0.5 + 0.5);
      p[3] = to_byte(albedo);
    }
  return t;
}

Texture2D bake_noise(int size, int cells, uint64_t seed) {
  Texture2D t;
  t.size = size;
  t.channels = 1;
  t.texels.resize(size_t(size) * size_t(size));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      t.texels[size_t(y) * size_t(size) + size_t(x)] = to_byte(fbm(double(x) / size, double(y) / size, cells, seed));
  return t;
}

}  // namespace evo
