#include "export/mesh_skin.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace evo::exporter {

namespace {

struct Segment {
  glm::dvec3 a, b;
  double radius;
};

std::vector<Segment> segments(const Rig& rig) {
  std::vector<Segment> s;
  for (const RigPart& p : rig.parts) {
    const glm::dvec3 z = p.rest.rotation * glm::dvec3(0, 0, 1);
    s.push_back({p.rest.translation, p.rest.translation + z * p.length, p.radius});
  }
  return s;
}

double capsule_distance(const Segment& s, const glm::dvec3& p) {
  const glm::dvec3 d = s.b - s.a;
  const double t = std::clamp(glm::dot(p - s.a, d) / glm::dot(d, d), 0.0, 1.0);
  return glm::length(p - (s.a + d * t)) - s.radius;
}

// Polynomial smooth minimum: equal to min(a, b) once they differ by more than k.
double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double union_distance(const std::vector<Segment>& segs, const glm::dvec3& p, double blend) {
  double d = capsule_distance(segs[0], p);
  for (size_t i = 1; i < segs.size(); ++i) d = smooth_min(d, capsule_distance(segs[i], p), blend);
  return d;
}

glm::dvec3 gradient(const std::vector<Segment>& segs, const glm::dvec3& p, double blend, double h) {
  glm::dvec3 g;
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 e(0.0);
    e[a] = h;
    g[a] = union_distance(segs, p + e, blend) - union_distance(segs, p - e, blend);
  }
  return g / (2.0 * h);
}

}  // namespace

double body_distance(const Rig& rig, const glm::dvec3& p, double blend) {
  return union_distance(segments(rig), p, blend);
}

SkinnedMesh make_skinned_mesh(const Rig& rig, double cell) {
  SkinnedMesh out;
  const std::vector<Segment> segs = segments(rig);
  double min_radius = segs[0].radius, mean_radius = 0.0;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const Segment& s : segs) {
    min_radius = std::min(min_radius, s.radius);
    mean_radius += s.radius / double(segs.size());
    lo = glm::min(lo, glm::min(s.a, s.b) - s.radius);
    hi = glm::max(hi, glm::max(s.a, s.b) + s.radius);
  }
  const double blend = 0.5 * min_radius;
  constexpr int kMaxCells = 128;
  if (!(cell > 0.0)) cell = min_radius / 3.0;
  const glm::dvec3 extent = hi - lo;
  cell = std::max(cell, std::max({extent.x, extent.y, extent.z}) / (kMaxCells - 4));
  // Two cells of margin, so the surface never touches the grid's border.
  lo -= 2.0 * cell;
  glm::ivec3 dim;  // grid points per axis
  for (int a = 0; a < 3; ++a) dim[a] = int(std::ceil((extent[a] + 4.0 * cell) / cell)) + 1;

  auto point = [&](int i, int j, int k) { return lo + glm::dvec3(i, j, k) * cell; };
  auto pidx = [&](int i, int j, int k) { return (size_t(k) * size_t(dim.y) + size_t(j)) * size_t(dim.x) + size_t(i); };
  std::vector<double> f(size_t(dim.x) * size_t(dim.y) * size_t(dim.z));
  for (int k = 0; k < dim.z; ++k)
    for (int j = 0; j < dim.y; ++j)
      for (int i = 0; i < dim.x; ++i) f[pidx(i, j, k)] = union_distance(segs, point(i, j, k), blend);

  // Surface nets: one vertex per cell the surface crosses, at the mean of the crossings on
  // the cell's edges, then pulled onto the surface along the gradient.
  const glm::ivec3 cells = dim - 1;
  auto cidx = [&](int i, int j, int k) {
    return (size_t(k) * size_t(cells.y) + size_t(j)) * size_t(cells.x) + size_t(i);
  };
  std::vector<int32_t> vertex_of(size_t(cells.x) * size_t(cells.y) * size_t(cells.z), -1);
  static const int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int k = 0; k < cells.z; ++k)
    for (int j = 0; j < cells.y; ++j)
      for (int i = 0; i < cells.x; ++i) {
        double v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = f[pidx(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2])];
          inside += v[c] < 0.0;
        }
        if (inside == 0 || inside == 8) continue;
        glm::dvec3 sum(0.0);
        int crossings = 0;
        for (const auto& e : kEdge) {
          const double a = v[e[0]], b = v[e[1]];
          if ((a < 0.0) == (b < 0.0)) continue;
          const double t = a / (a - b);
          const glm::dvec3 pa(kCorner[e[0]][0], kCorner[e[0]][1], kCorner[e[0]][2]);
          const glm::dvec3 pb(kCorner[e[1]][0], kCorner[e[1]][1], kCorner[e[1]][2]);
          sum += pa + (pb - pa) * t;
          ++crossings;
        }
        glm::dvec3 p = point(i, j, k) + sum / double(crossings) * cell;
        for (int it = 0; it < 3; ++it) {
          const glm::dvec3 g = gradient(segs, p, blend, 0.1 * cell);
          const double gg = glm::dot(g, g);
          if (gg < 1e-12) break;
          const glm::dvec3 step = g * (union_distance(segs, p, blend) / gg);
          p -= glm::length(step) > cell ? step * (cell / glm::length(step)) : step;
        }
        vertex_of[cidx(i, j, k)] = int32_t(out.mesh.positions.size());
        out.mesh.positions.push_back(glm::vec3(p));
        glm::dvec3 g = gradient(segs, p, blend, 0.1 * cell);
        out.mesh.normals.push_back(glm::vec3(glm::length(g) > 0.0 ? glm::normalize(g) : glm::dvec3(0, 0, 1)));
      }

  // A quad across every grid edge with a sign change, joining the four cells around it,
  // wound so it faces the outside (the end of the edge where the distance is positive).
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (int k = 0; k < dim.z; ++k)
      for (int j = 0; j < dim.y; ++j)
        for (int i = 0; i < dim.x; ++i) {
          glm::ivec3 g0(i, j, k);
          // The four cells around the edge must exist.
          if (g0[axis] >= cells[axis] || g0[u] < 1 || g0[w] < 1 || g0[u] >= cells[u] || g0[w] >= cells[w]) continue;
          glm::ivec3 g1 = g0;
          g1[axis] += 1;
          const double a = f[pidx(g0.x, g0.y, g0.z)], b = f[pidx(g1.x, g1.y, g1.z)];
          if ((a < 0.0) == (b < 0.0)) continue;
          glm::ivec3 c[4] = {g0, g0, g0, g0};
          c[1][u] -= 1;
          c[2][u] -= 1;
          c[2][w] -= 1;
          c[3][w] -= 1;
          int32_t q[4];
          bool ok = true;
          for (int n = 0; n < 4; ++n) {
            q[n] = vertex_of[cidx(c[n].x, c[n].y, c[n].z)];
            ok = ok && q[n] >= 0;
          }
          if (!ok) continue;
          // c[0..3] circle the edge counter-clockwise seen from +axis; flip when outside is -axis.
          if (b < 0.0) std::swap(q[1], q[3]);
          out.mesh.indices.insert(out.mesh.indices.end(), {uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2]),
                                                           uint32_t(q[0]), uint32_t(q[2]), uint32_t(q[3])});
        }
  }

  // Joint weights from the distance to each capsule's surface.
  const double sigma = 0.15 * mean_radius;
  const size_t parts = segs.size();
  out.joints.resize(out.mesh.positions.size());
  out.weights.resize(out.mesh.positions.size());
  std::vector<std::pair<double, int>> near(parts);
  for (size_t v = 0; v < out.mesh.positions.size(); ++v) {
    const glm::dvec3 p(out.mesh.positions[v]);
    for (size_t i = 0; i < parts; ++i) near[i] = {capsule_distance(segs[i], p), int(i)};
    std::sort(near.begin(), near.end());
    const size_t used = std::min<size_t>(4, parts);
    double w[4] = {0, 0, 0, 0}, total = 0.0;
    for (size_t s = 0; s < used; ++s) {
      w[s] = std::exp(-(near[s].first - near[0].first) / sigma);
      if (w[s] < 1e-3) w[s] = 0.0;  // negligible influences are dropped, not kept tiny
      total += w[s];
    }
    std::array<uint8_t, 4> jn{};
    glm::vec4 wt(0.0f);
    float rest = 1.0f;
    for (size_t s = 1; s < 4; ++s) {
      if (s < used && w[s] > 0.0) {
        wt[int(s)] = float(w[s] / total);
        jn[s] = uint8_t(near[s].second);
      }
      rest -= wt[int(s)];
    }
    jn[0] = uint8_t(near[0].second);
    wt[0] = rest;  // the largest weight takes the rounding, so the floats sum to exactly 1
    out.joints[v] = jn;
    out.weights[v] = wt;
  }

  // Each triangle is coloured as the part that dominates its corners.
  out.triangle_part.resize(out.mesh.indices.size() / 3);
  std::vector<double> score(parts);
  for (size_t t = 0; t < out.triangle_part.size(); ++t) {
    std::fill(score.begin(), score.end(), 0.0);
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = out.mesh.indices[3 * t + size_t(c)];
      for (int s = 0; s < 4; ++s) score[out.joints[v][size_t(s)]] += out.weights[v][s];
    }
    out.triangle_part[t] = int(std::max_element(score.begin(), score.end()) - score.begin());
  }
  return out;
}

}  // namespace evo::exporter
