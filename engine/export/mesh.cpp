#include "export/mesh.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace evo::exporter {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TriangleMesh make_capsule(double radius, double length, int segments, int rings) {
  segments = std::max(segments, 3);
  rings = std::max(rings, 1);
  TriangleMesh m;
  const double half = 0.5 * length;

  // Vertex rows from the bottom pole (z = -half - radius) to the top pole: the bottom
  // hemisphere's rings up to its equator at z = -half, then the top hemisphere's rings from
  // its equator at z = +half. The band between the two equators is the cylinder.
  m.positions.push_back({0.0f, 0.0f, float(-half - radius)});
  m.normals.push_back({0.0f, 0.0f, -1.0f});
  auto add_ring = [&](double polar, double centre_z) {  // polar: angle from +z, (0, π)
    const double s = std::sin(polar), c = std::cos(polar);
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * kPi * j / segments;
      const glm::dvec3 n(s * std::cos(a), s * std::sin(a), c);
      const glm::dvec3 p = n * radius + glm::dvec3(0.0, 0.0, centre_z);
      m.positions.push_back(glm::vec3(p));
      m.normals.push_back(glm::vec3(n));
    }
  };
  for (int r = 1; r <= rings; ++r) add_ring(kPi - 0.5 * kPi * r / rings, -half);
  for (int r = 0; r < rings; ++r) add_ring(0.5 * kPi - 0.5 * kPi * r / rings, half);
  const uint32_t top = uint32_t(m.positions.size());
  m.positions.push_back({0.0f, 0.0f, float(half + radius)});
  m.normals.push_back({0.0f, 0.0f, 1.0f});

  const uint32_t seg = uint32_t(segments);
  const uint32_t rows = uint32_t(2 * rings);
  auto at = [&](uint32_t row, uint32_t j) { return 1 + row * seg + j % seg; };
  // Bottom fan: seen from below (outside), pole -> ring must run clockwise about +z.
  for (uint32_t j = 0; j < seg; ++j) m.indices.insert(m.indices.end(), {0u, at(0, j + 1), at(0, j)});
  for (uint32_t row = 0; row + 1 < rows; ++row)
    for (uint32_t j = 0; j < seg; ++j) {
      const uint32_t a = at(row, j), b = at(row, j + 1), c = at(row + 1, j), d = at(row + 1, j + 1);
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  for (uint32_t j = 0; j < seg; ++j) m.indices.insert(m.indices.end(), {top, at(rows - 1, j), at(rows - 1, j + 1)});
  return m;
}

void bounds(const std::vector<glm::vec3>& points, glm::vec3* lo, glm::vec3* hi) {
  glm::vec3 a(0.0f), b(0.0f);
  if (!points.empty()) a = b = points.front();
  for (const glm::vec3& p : points) {
    a = glm::min(a, p);
    b = glm::max(b, p);
  }
  *lo = a;
  *hi = b;
}

}  // namespace evo::exporter
