#include "brain/path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "core/json_parse.h"

namespace evo {

namespace {

constexpr size_t kMaxPathFileBytes = 16u << 20;

std::string index_field(const std::string& base, size_t i) { return base + "[" + std::to_string(i) + "]"; }

// Closest point on segment k to p.
PathPoint closest_on_segment(const Path& path, int k, const glm::dvec3& p, double t_lo, double t_hi) {
  const glm::dvec3 a = path.points[size_t(k)], b = path.points[size_t(k) + 1];
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = std::clamp(glm::dot(p - a, ab) / len2, t_lo, t_hi);
  PathPoint r;
  r.segment = k;
  r.t = t;
  r.point = a + ab * t;
  r.arc = path.arc[size_t(k)] + t * path.segment_length(k);
  r.distance = glm::length(p - r.point);
  return r;
}

}  // namespace

const char* path_units_name(PathUnits units) { return units == PathUnits::BodyLengths ? "body_lengths" : "metres"; }

glm::dvec3 Path::direction(int k) const { return (points[size_t(k) + 1] - points[size_t(k)]) / segment_length(k); }

Path make_path(const std::vector<glm::dvec3>& points, const std::string& source, const std::string& name) {
  if (points.size() > kMaxPathPoints)
    throw InputError(input_message(
        source, "points", std::to_string(points.size()) + " points, at most " + std::to_string(kMaxPathPoints)));
  Path path;
  path.name = name;
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3& q = points[i];
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(q[c]))
        throw InputError(
            input_message(source, index_field(index_field("points", i), size_t(c)), "must be a finite number"));
      if (std::abs(q[c]) > kMaxPathCoordinate)
        throw InputError(input_message(source, index_field(index_field("points", i), size_t(c)),
                                       "beyond ±" + std::to_string(int(kMaxPathCoordinate)) + " m"));
    }
    if (!path.points.empty() && glm::length(q - path.points.back()) < kPathPointMerge) continue;
    path.points.push_back(q);
  }
  if (path.points.size() < 2)
    throw InputError(input_message(
        source, "points", "a path needs at least 2 distinct points, got " + std::to_string(path.points.size())));
  path.arc.resize(path.points.size());
  path.arc[0] = 0.0;
  for (size_t i = 1; i < path.points.size(); ++i)
    path.arc[i] = path.arc[i - 1] + glm::length(path.points[i] - path.points[i - 1]);
  return path;
}

Path path_from_json_text(const std::string& text, const std::string& source) {
  // The guarded parser caps nesting (a path needs 3 levels) and names line and column.
  const nlohmann::ordered_json parsed = parse_json_document(text, source);
  const JsonField<nlohmann::ordered_json> doc(parsed, source);
  std::string name;
  if (const auto field = doc.find("name")) name = field->string();
  PathUnits units = PathUnits::Metres;
  if (const auto field = doc.find("units")) {
    const std::string text_units = field->string();
    if (text_units == "body_lengths") units = PathUnits::BodyLengths;
    else if (text_units != "metres")
      field->fail(nlohmann::json(text_units).dump() + " is not \"metres\" or \"body_lengths\"");
  }
  const auto field = doc["points"];
  const size_t count = field.array_size(0, kMaxPathPoints, "points");
  std::vector<glm::dvec3> points;
  points.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const auto point = field[i];
    point.array_size(3, 3, "values");  // [x, y, z]
    glm::dvec3 q;
    for (size_t c = 0; c < 3; ++c) q[int(c)] = point[c].number();
    points.push_back(q);
  }
  Path path = make_path(points, source, name);
  path.units = units;
  return path;
}

Path load_path(const std::string& file) { return path_from_json_text(read_file(file, kMaxPathFileBytes), file); }

std::string path_to_json_text(const Path& path) {
  // One point per line; numbers as nlohmann writes them (they read back bit for bit).
  using J = nlohmann::ordered_json;
  std::string out = "{\n";
  if (!path.name.empty()) out += "  \"name\": " + J(path.name).dump() + ",\n";
  const bool body_lengths = path.units == PathUnits::BodyLengths;
  if (body_lengths) out += "  \"units\": \"body_lengths\",\n";
  out += "  \"points\": [\n";
  for (size_t i = 0; i < path.points.size(); ++i) {
    const glm::dvec3 p = body_lengths && path.unit_m != 1.0 ? path.points[i] / path.unit_m : path.points[i];
    out += "    [" + J(p.x).dump() + ", " + J(p.y).dump() + ", " + J(p.z).dump() + "]";
    out += i + 1 < path.points.size() ? ",\n" : "\n";
  }
  return out + "  ]\n}\n";
}

void save_path(const std::string& file, const Path& path) { write_file_atomic(file, path_to_json_text(path)); }

Path scale_to_body(const Path& path, double body_length, const std::string& source) {
  if (path.units == PathUnits::Metres) return path;
  if (!std::isfinite(body_length) || body_length <= 0.0) {
    char got[64];
    std::snprintf(got, sizeof got, "%g", body_length);
    throw InputError(
        input_message(source, "units", "body_lengths needs a creature's body length, got " + std::string(got)));
  }
  if (body_length == path.unit_m) return path;
  // One multiplication per coordinate (the file's coordinates times body_length when unscaled):
  // a saved path then reads back within a rounding of what was loaded.
  const double factor = body_length / path.unit_m;
  std::vector<glm::dvec3> points;
  points.reserve(path.points.size());
  for (const glm::dvec3& p : path.points) points.push_back(path.unit_m == 1.0 ? p * body_length : p * factor);
  char scale[64];
  std::snprintf(scale, sizeof scale, " (scaled to a body length of %.4g m)", body_length);
  try {
    Path scaled = make_path(points, source, path.name);
    scaled.units = path.units;
    scaled.unit_m = body_length;
    return scaled;
  } catch (const InputError& e) {
    throw InputError(e.what() + std::string(scale));
  }
}

Path load_path_for_body(const std::string& file, double body_length) {
  return scale_to_body(load_path(file), body_length, file);
}

PathPoint closest_point(const Path& path, const glm::dvec3& p) {
  return closest_point_in_arc_range(path, p, 0.0, path.length());
}

PathPoint closest_point_in_arc_range(const Path& path, const glm::dvec3& p, double arc_lo, double arc_hi) {
  arc_lo = std::clamp(arc_lo, 0.0, path.length());
  arc_hi = std::clamp(arc_hi, arc_lo, path.length());
  PathPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  // First segment whose end lies at or beyond arc_lo.
  int k = int(std::lower_bound(path.arc.begin() + 1, path.arc.end(), arc_lo) - path.arc.begin()) - 1;
  for (; k < path.segments() && path.arc[size_t(k)] <= arc_hi; ++k) {
    const double len = path.segment_length(k);
    const double t_lo = std::clamp((arc_lo - path.arc[size_t(k)]) / len, 0.0, 1.0);
    const double t_hi = std::clamp((arc_hi - path.arc[size_t(k)]) / len, 0.0, 1.0);
    const PathPoint c = closest_on_segment(path, k, p, t_lo, t_hi);
    if (c.distance < best.distance) best = c;
  }
  return best;
}

PathPoint point_at_arc(const Path& path, double arc) {
  arc = std::clamp(arc, 0.0, path.length());
  int k = int(std::lower_bound(path.arc.begin() + 1, path.arc.end(), arc) - path.arc.begin()) - 1;
  k = std::clamp(k, 0, path.segments() - 1);
  PathPoint r;
  r.segment = k;
  r.t = std::clamp((arc - path.arc[size_t(k)]) / path.segment_length(k), 0.0, 1.0);
  r.point = path.points[size_t(k)] + (path.points[size_t(k) + 1] - path.points[size_t(k)]) * r.t;
  r.arc = arc;
  return r;
}

double path_progress(const Path& path, double arc) { return std::clamp(arc / path.length(), 0.0, 1.0); }

}  // namespace evo
