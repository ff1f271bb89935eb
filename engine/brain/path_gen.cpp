#include "brain/path_gen.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/rng.h"

namespace evo {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A level turtle between pieces: position and yaw (heading (sin yaw, 0, cos yaw); yaw 0 = +z).
class Turtle {
 public:
  explicit Turtle(double step) : step_(step) { points_.push_back(p_); }

  void straight(double length) {
    // Points every half body length, so the drawn path and the tracker see the same line.
    const int n = std::max(1, int(std::ceil(length / 0.5)));
    const glm::dvec3 d = heading(0.0), p0 = p_;
    for (int i = 1; i <= n; ++i) points_.push_back(p0 + d * (length * i / n));
    p_ = p0 + d * length;
  }
  // A horizontal arc turning `angle` radians (positive: towards +x from +z) of radius r.
  void turn(double r, double angle) {
    const double s = angle > 0 ? 1.0 : -1.0, y0 = yaw_;
    const int n = std::max(2, int(std::ceil(std::abs(angle) * r / step_)));
    const glm::dvec3 p0 = p_;
    for (int i = 1; i <= n; ++i) {
      const double y = y0 + angle * i / n;
      points_.push_back(p0 +
                        glm::dvec3(r * (std::cos(y0) - std::cos(y)) / s, 0.0, r * (std::sin(y) - std::sin(y0)) / s));
    }
    yaw_ = y0 + angle;
    p_ = points_.back();
  }
  void corner(double angle) { yaw_ += angle; }
  // A vertical arc from pitch p0 to p1 (radians, positive up) of radius r, at constant yaw.
  void pitch_arc(double r, double p0, double p1) {
    const double s = p1 > p0 ? 1.0 : -1.0;
    const int n = std::max(2, int(std::ceil(std::abs(p1 - p0) * r / step_)));
    const glm::dvec3 o = p_, h(std::sin(yaw_), 0.0, std::cos(yaw_));
    for (int i = 1; i <= n; ++i) {
      const double p = p0 + (p1 - p0) * i / n;
      const double along = r * (std::sin(p) - std::sin(p0)) / s, up = r * (std::cos(p0) - std::cos(p)) / s;
      points_.push_back(o + h * along + glm::dvec3(0.0, up, 0.0));
    }
    p_ = points_.back();
  }
  // A straight at pitch p.
  void sloped(double length, double p) {
    const glm::dvec3 d = heading(p), p0 = p_;
    const int n = std::max(1, int(std::ceil(length / 0.5)));
    for (int i = 1; i <= n; ++i) points_.push_back(p0 + d * (length * i / n));
    p_ = p0 + d * length;
  }

  glm::dvec3 heading(double pitch) const {
    return {std::cos(pitch) * std::sin(yaw_), std::sin(pitch), std::cos(pitch) * std::cos(yaw_)};
  }
  const glm::dvec3& position() const { return p_; }
  int point_count() const { return int(points_.size()); }
  double length() const {
    double l = 0.0;
    for (size_t i = 1; i < points_.size(); ++i) l += glm::length(points_[i] - points_[i - 1]);
    return l;
  }
  const std::vector<glm::dvec3>& points() const { return points_; }

 private:
  double step_;
  glm::dvec3 p_{0.0};
  double yaw_ = 0.0;
  std::vector<glm::dvec3> points_;
};

double side(Rng& rng) { return rng.chance(0.5) ? 1.0 : -1.0; }

}  // namespace

GeneratedPath generate_path(uint64_t seed, const PathGenParams& g) {
  Rng rng(seed);
  GeneratedPath out;
  out.seed = seed;
  Turtle t(g.step_bl);
  const auto piece = [&](PieceKind kind, double radius, double angle) {
    out.pieces.push_back({kind, radius, angle, t.point_count() - 1});
  };
  const double target = rng.uniform(g.min_length_bl, g.max_length_bl);
  piece(PieceKind::Straight, 0.0, 0.0);
  t.straight(g.lead_in_bl);
  double length = g.lead_in_bl;
  while (length < target) {
    // Turns most often; the sharp pieces and climbs a fifth each of the rest.
    const double u = rng.uniform();
    if (u < 0.35) {
      const double r = rng.uniform(g.min_radius_bl, g.max_radius_bl), a = side(rng) * rng.uniform(30.0, 180.0);
      piece(PieceKind::Turn, r, a);
      t.turn(r, a * kDeg);
    } else if (u < 0.55) {
      const double a = side(rng) * rng.uniform(30.0, g.max_corner_deg);
      piece(PieceKind::Corner, 0.0, a);
      out.corner_points.push_back(t.point_count() - 1);
      t.corner(a * kDeg);
    } else if (u < 0.7) {
      const double r = rng.uniform(g.min_radius_bl, std::max(g.min_radius_bl, 1.5)), a = side(rng) * 180.0;
      piece(PieceKind::Hairpin, r, a);
      t.turn(r, a * kDeg);
    } else if (u < 0.85) {
      // Curving towards the vertex, turning sharply back, curving on the same way as before.
      const double r = rng.uniform(std::max(g.min_radius_bl, 1.5), 3.0), a = rng.uniform(45.0, 90.0), s = side(rng);
      piece(PieceKind::Cusp, r, -s * g.max_corner_deg);
      t.turn(r, s * a * kDeg);
      out.corner_points.push_back(t.point_count() - 1);
      t.corner(-s * g.max_corner_deg * kDeg);
      t.turn(r, s * a * kDeg);
    } else {
      const double r = rng.uniform(2.0, 4.0), slope = rng.uniform(15.0, g.max_slope_deg) * kDeg;
      const double run = rng.uniform(1.0, 4.0);
      // The height this climb gains: two pitch arcs and the sloped straight.
      const double rise = 2.0 * r * (1.0 - std::cos(slope)) + run * std::sin(slope);
      double dir = side(rng);
      if (std::abs(t.position().y + dir * rise) > kPathGenMaxDepthBl) dir = -dir;
      piece(PieceKind::Climb, r, dir * slope / kDeg);
      t.pitch_arc(r, 0.0, dir * slope);
      t.sloped(run, dir * slope);
      t.pitch_arc(r, dir * slope, 0.0);
    }
    const double gap = rng.uniform(1.5, 5.0);
    piece(PieceKind::Straight, 0.0, 0.0);
    t.straight(gap);
    length = t.length();
  }
  out.path = make_path(t.points(), "generated path " + std::to_string(seed), "generated " + std::to_string(seed));
  out.path.units = PathUnits::BodyLengths;
  return out;
}

}  // namespace evo
