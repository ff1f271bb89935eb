#pragma once
// The path a creature follows (Shim & Kim 2005, §7; docs/stage2.md): a piecewise-linear 3D
// polyline.
//
// File format (assets/paths/*.path.json):  {"points": [[x, y, z], ...]}  in metres, +Y up as
// glTF. An optional "name" string is allowed; other keys are ignored. An optional "units":
// "metres" (the default) or "body_lengths": a path of the second kind is drawn for any
// creature and scaled to the body length of the one that follows it (scale_to_body).
//
// Frame: path coordinates are simulation coordinates, unchanged. The simulation has the same
// axes (+Y up) and nothing in it depends on "up" (gravity is off: neutral buoyancy), so no
// mapping is needed; genome expansion lays a creature's root along world z, but a creature
// is turned onto the path's first segment before it follows it (brain/follow.h), so the rest
// pose's axis does not matter either.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace evo {

// Limits on input (why: a path of a few hundred metres at most is what a 1-2 m creature can
// follow in a sensible time; a coordinate beyond 1 km is a unit mistake, and the simulation
// treats 10 km from the origin as a blow-up).
inline constexpr size_t kMaxPathPoints = 100000;
inline constexpr double kMaxPathCoordinate = 1000.0;  // m, |x|, |y|, |z|
// Consecutive points closer than this are one point: a zero-length segment has no direction.
inline constexpr double kPathPointMerge = 1e-6;  // m

// What one unit of a path file's coordinates is.
enum class PathUnits { Metres, BodyLengths };
const char* path_units_name(PathUnits units);  // "metres", "body_lengths": as in the file

struct Path {
  std::string name;
  PathUnits units = PathUnits::Metres;
  // Metres per unit of the file: points are the file's coordinates times this. 1 for a path in
  // metres and for one in body lengths not yet scaled to a creature; the body length once it is.
  double unit_m = 1.0;
  std::vector<glm::dvec3> points;  // at least 2, no two consecutive ones closer than kPathPointMerge
  std::vector<double> arc;         // arc[i]: length along the path from points[0] to points[i]

  int segments() const { return int(points.size()) - 1; }
  double length() const { return arc.empty() ? 0.0 : arc.back(); }
  // Unit direction of segment k (points[k] -> points[k+1]).
  glm::dvec3 direction(int k) const;
  double segment_length(int k) const { return arc[size_t(k) + 1] - arc[size_t(k)]; }
};

// A point on the path: on segment `segment` at parameter t in [0, 1], `arc` metres from the
// start, `distance` from the query point.
struct PathPoint {
  int segment = 0;
  double t = 0.0;
  glm::dvec3 point{0.0};
  double arc = 0.0;
  double distance = 0.0;
};

// Builds a path from points: merges consecutive duplicates, checks values. Throws InputError
// "SOURCE: points: ..." when fewer than 2 distinct points remain or a value is not finite or
// out of range.
Path make_path(const std::vector<glm::dvec3>& points, const std::string& source = "path", const std::string& name = "");

// Throws InputError "FILE: FIELD: problem" (one line) for anything malformed: not JSON, not an
// object, no "points", a point that is not 3 numbers, non-finite or huge values, fewer than 2
// distinct points, more than kMaxPathPoints points, "units" neither "metres" nor "body_lengths".
// A path in body lengths comes back unscaled (unit_m 1): see scale_to_body.
Path load_path(const std::string& file);
Path path_from_json_text(const std::string& text, const std::string& source_name);
// Writes the file's coordinates: a path in body lengths is written in body lengths (its
// points divided by unit_m) with its "units", so it reads back for any creature.
std::string path_to_json_text(const Path& path);
void save_path(const std::string& file, const Path& path);  // atomic

// The path as a creature `body_length` metres long follows it: one in body lengths rescaled so
// that a unit is body_length metres (whatever it was scaled to before), one in metres as it
// is. Throws InputError "SOURCE: points: ..." if the scaled path is degenerate (fewer than 2
// distinct points, a coordinate beyond kMaxPathCoordinate) and "SOURCE: units: ..." for a body
// length that is not a positive finite number.
Path scale_to_body(const Path& path, double body_length, const std::string& source);
// load_path, then scale_to_body.
Path load_path_for_body(const std::string& file, double body_length);

// The point of the whole path closest to p (the first one, lowest arc, on a tie).
PathPoint closest_point(const Path& path, const glm::dvec3& p);
// The closest point among the path's points whose arc length lies in [arc_lo, arc_hi]
// (clamped to [0, length]). Used to track a creature along a path that comes back near
// itself (a heart's cusp, a tight spiral) without jumping to another pass.
PathPoint closest_point_in_arc_range(const Path& path, const glm::dvec3& p, double arc_lo, double arc_hi);

// The point `arc` metres along the path (clamped to [0, length]).
PathPoint point_at_arc(const Path& path, double arc);

// Share of the path's length that `arc` represents, in [0, 1].
double path_progress(const Path& path, double arc);

}  // namespace evo
