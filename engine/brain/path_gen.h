#pragma once
// Seeded paths in body lengths for measuring how well a brain follows paths it never saw (the
// course benchmark, brain/course.h): a lead-in straight, then random pieces with straights
// between them, until the path is long enough:
//   turn     a smooth arc of radius 1-6 BL turning 30-180 degrees either way;
//   corner   a sharp vertex of 30-120 degrees;
//   hairpin  a U-turn: an arc of 180 degrees and radius 1-1.5 BL;
//   cusp     an arc curving into a sharp 120-degree vertex and an arc curving out of it (a
//            heart's top);
//   climb    up or down: a pitch arc (radius 2-4 BL) to a slope of 15-40 degrees, a straight,
//            and an arc back to level.
// Turns, corners, hairpins and cusps are horizontal (about +Y); a path climbs and dives only in
// climbs, which end level, so the turtle is always level between pieces. Depth stays within
// ±kPathGenMaxDepthBl of the start (a climb goes the other way when it would leave that band).
// Deterministic: the same seed gives the same path, bit for bit (core/rng.h).
//
// Seeds: the course benchmark uses kCourseSeedBase + i for its path i (i < 1000). Anything
// that trains on generated paths must take its seeds from outside that range, so that the
// benchmark's paths stay unseen.
#include <cstdint>
#include <string>
#include <vector>

#include "brain/path.h"

namespace evo {

inline constexpr uint64_t kCourseSeedBase = 1000000000ull;
inline constexpr double kPathGenMaxDepthBl = 6.0;

struct PathGenParams {
  double min_length_bl = 40.0;  // the length is drawn in [min, max], then pieces are added until
  double max_length_bl = 60.0;  // it is reached (30-90 s at about 1 BL/s)
  double lead_in_bl = 3.0;      // the creature is placed heading along the first segment
  double step_bl = 0.25;        // spacing of the points on arcs
  double min_radius_bl = 1.0;
  double max_radius_bl = 6.0;
  double max_corner_deg = 120.0;
  double max_slope_deg = 40.0;
};

enum class PieceKind { Straight, Turn, Corner, Hairpin, Cusp, Climb };

struct PathPiece {
  PieceKind kind = PieceKind::Straight;
  double radius_bl = 0.0;  // turns, hairpins, the cusp's arcs, the climb's pitch arcs; 0 otherwise
  double angle_deg = 0.0;  // signed turn (corner: the vertex's turn; climb: the slope)
  int first_point = 0;     // index in the path's points where the piece starts
};

struct GeneratedPath {
  Path path;  // units BodyLengths, unscaled (scale_to_body before following)
  uint64_t seed = 0;
  std::vector<PathPiece> pieces;
  std::vector<int> corner_points;  // indices of the sharp vertices (corners and cusps)
};

GeneratedPath generate_path(uint64_t seed, const PathGenParams& params = {});

}  // namespace evo
