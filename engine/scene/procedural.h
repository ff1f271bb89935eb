#pragma once
// Textures the renderer bakes once at start-up instead of computing per pixel (a software
// renderer cannot afford noise in every fragment): all tile seamlessly, so they repeat over
// the endless sand. Plain CPU images, testable without GL.
#include <cstdint>
#include <vector>

namespace evo {

struct Texture2D {
  int size = 0;  // width = height
  int channels = 1;
  std::vector<uint8_t> texels;  // row-major, `channels` bytes a texel
};

struct Texture3D {
  int size = 0;                 // width = height
  int frames = 0;               // depth: animation frames of one loop
  std::vector<uint8_t> texels;  // one byte a texel, frame-major
};

// Caustic network: bright lines where light gathers, on the borders of `cells` x `cells`
// moving cells. Frame f is time f/frames of a loop: every cell point runs around a small
// closed orbit, so frame `frames` equals frame 0 and the animation loops.
Texture3D bake_caustics(int size, int frames, int cells, uint64_t seed);

// The loop at `loop` (in loops; any real, it wraps) as one frame of size x size bytes into
// out, `stride` bytes from one texel to the next: the two nearest frames blended as GL's
// linear filter in z with GL_REPEAT blends them (frame f's centre at (f + 0.5) / frames),
// rounded to the nearest byte. The renderer samples this 2D slice instead of the 3D texture:
// on Mesa's software renderer a 3D fetch costs twice the texels of a 2D one and a slower path.
void caustic_slice(const Texture3D& t, double loop, uint8_t* out, int stride = 1);

// Sand: RGB the surface normal (x, z in the plane, y up; encoded n * 0.5 + 0.5), A the
// albedo factor (grain and patches). Ripples cross the tile a whole number of times so the
// pattern tiles.
Texture2D bake_sand(int size, uint64_t seed);

// Smooth tileable value noise (four octaves), one channel.
Texture2D bake_noise(int size, int cells, uint64_t seed);

}  // namespace evo
