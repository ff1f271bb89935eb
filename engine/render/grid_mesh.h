#pragma once
// The two static grids the renderer draws the water and the sand on: 2D vertices with
// triangle indices, made once at start-up. Pure maths, no GL.
#include <cstdint>
#include <vector>

namespace evo {

struct GridMesh {
  std::vector<float> vertices;  // two floats a vertex
  std::vector<uint32_t> indices;
};

// Open water: nx x ny cells over the screen, vertices in normalised device coordinates from
// (-1, -1) to (1, 1), row by row from the bottom; triangles counter-clockwise on screen.
GridMesh screen_grid(int nx, int ny);

// Sand: rings x spokes cells of a disc, vertices (ring / rings, angle in rad), the sand
// shader turning them into positions (ring radius growing with the square of its index, so
// a ring spacing stays a few per cent of the distance from the camera).
GridMesh disc_grid(int rings, int spokes);

}  // namespace evo
