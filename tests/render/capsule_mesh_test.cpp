// The unit capsule mesh, placed as the capsule shader places it (shaders/capsule_vs.glsl):
// counts, unit normals, every vertex on the capsule's surface, triangles facing out.
#include "render/capsule_mesh.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace evo {
namespace {

// capsule_vs.glsl's local position of a vertex of a capsule of radius r, cylinder length len,
// its axis along z from -len/2 to len/2.
glm::vec3 place(const CapsuleVertex& v, float r, float len) {
  return glm::vec3(v.dir[0], v.dir[1], v.dir[2]) * r + glm::vec3(0.0f, 0.0f, (v.end - 0.5f) * len);
}

// Distance from p to the segment of the z axis from -len/2 to len/2.
float distance_to_axis(const glm::vec3& p, float len) {
  const float z = std::fmax(-0.5f * len, std::fmin(0.5f * len, p.z));
  return glm::distance(p, glm::vec3(0.0f, 0.0f, z));
}

TEST(CapsuleMesh, CountsForBothLevelsOfDetailTheRendererMakes) {
  // Rows: 2 (rings + 1) latitudes (the equator twice), segments + 1 vertices each (the seam
  // twice); two triangles per cell between neighbouring rows.
  for (const auto& [segments, rings] : {std::pair{20, 6}, std::pair{8, 2}}) {
    const CapsuleMesh m = make_capsule_mesh(segments, rings);
    const int rows = 2 * (rings + 1);
    EXPECT_EQ(int(m.vertices.size()), rows * (segments + 1));
    EXPECT_EQ(int(m.indices.size()), 6 * segments * (rows - 1));
    for (uint32_t i : m.indices) EXPECT_LT(i, m.vertices.size());
  }
  EXPECT_EQ(make_capsule_mesh(20, 6).vertices.size(), 294u);
  EXPECT_EQ(make_capsule_mesh(8, 2).indices.size(), 240u);
}

TEST(CapsuleMesh, NormalsAreUnitAndEachCapHoldsItsHalf) {
  const CapsuleMesh m = make_capsule_mesh(20, 6);
  int start = 0, end = 0;
  for (const CapsuleVertex& v : m.vertices) {
    EXPECT_NEAR(std::sqrt(v.dir[0] * v.dir[0] + v.dir[1] * v.dir[1] + v.dir[2] * v.dir[2]), 1.0f, 1e-6f);
    if (v.end == 0.0f) {
      EXPECT_LE(v.dir[2], 1e-6f);
      ++start;
    } else {
      EXPECT_EQ(v.end, 1.0f);
      EXPECT_GE(v.dir[2], -1e-6f);
      ++end;
    }
  }
  EXPECT_EQ(start, end);
  // The poles.
  EXPECT_NEAR(m.vertices.front().dir[2], -1.0f, 1e-6f);
  EXPECT_NEAR(m.vertices.back().dir[2], 1.0f, 1e-6f);
}

TEST(CapsuleMesh, EveryPlacedVertexLiesOnTheCapsuleItsNormalPointingOut) {
  const CapsuleMesh m = make_capsule_mesh(20, 6);
  for (const float r : {0.05f, 0.3f})
    for (const float len : {0.0f, 0.4f, 2.0f})
      for (const CapsuleVertex& v : m.vertices) {
        const glm::vec3 p = place(v, r, len);
        EXPECT_NEAR(distance_to_axis(p, len), r, 1e-5f);
        // The normal is the way from the nearest axis point to the vertex.
        const glm::vec3 foot{0.0f, 0.0f, std::fmax(-0.5f * len, std::fmin(0.5f * len, p.z))};
        EXPECT_NEAR(glm::distance(foot + r * glm::vec3(v.dir[0], v.dir[1], v.dir[2]), p), 0.0f, 1e-5f);
      }
}

TEST(CapsuleMesh, TrianglesFaceOutwardAndTheAreaApproachesTheCapsules) {
  const float r = 1.0f, len = 1.0f;
  const CapsuleMesh m = make_capsule_mesh(64, 16);
  double area = 0.0;
  int degenerate = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const CapsuleVertex &va = m.vertices[m.indices[t]], &vb = m.vertices[m.indices[t + 1]],
                        &vc = m.vertices[m.indices[t + 2]];
    const glm::vec3 a = place(va, r, len), b = place(vb, r, len), c = place(vc, r, len);
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float twice_area = glm::length(n);
    if (twice_area < 1e-7f) {  // the pole's fan: two corners on the pole
      ++degenerate;
      continue;
    }
    area += 0.5 * double(twice_area);
    // Outward: along the mean of the corners' normals.
    const glm::vec3 out = glm::vec3(va.dir[0] + vb.dir[0] + vc.dir[0], va.dir[1] + vb.dir[1] + vc.dir[1],
                                    va.dir[2] + vb.dir[2] + vc.dir[2]);
    EXPECT_GT(glm::dot(n, out), 0.0f) << "triangle " << t / 3;
  }
  EXPECT_EQ(degenerate, 2 * 64);  // one a cell at each pole
  // An inscribed polyhedron: a little less than 4 pi r^2 + 2 pi r len, by O(1 / segments^2).
  const double pi = 3.14159265358979323846;
  const double exact = 4.0 * pi * r * r + 2.0 * pi * r * len;
  EXPECT_LT(area, exact);
  EXPECT_GT(area, 0.99 * exact);
}

}  // namespace
}  // namespace evo
