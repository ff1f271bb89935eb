#pragma once
// The target point of the heading rule (Shim & Kim 2005, §7, Fig. 8, after Rivals et al. 1993).
//
// Take the path segment closest to the centre of mass, with unit direction n. The plane with
// normal n through the tip of the velocity vector, c + v·(1 s), cuts the path at the target T.
// Faster means looking further, as a driver does.
//
// Decisions where the paper is silent:
// - Minimum look-ahead: the plane lies at least `min_lookahead` metres ahead of the centre
//   of mass along n (the driver passes 1 body length), so a creature at rest, or one swimming
//   backwards, still has a target ahead on the path instead of beside or behind it.
// - The cut is searched forward along the path from the closest point; the first place where
//   the path reaches the plane is T. A path that ends before reaching it gives its end point.
// - A path that turns back before reaching the plane (a hairpin tighter than the look-ahead)
//   would otherwise send T to some much later pass; the search stops after
//   kTargetSearchFactor look-ahead distances of arc, and then T is the point of that stretch
//   furthest along n (the apex of the hairpin).
#include <glm/vec3.hpp>

#include "brain/path.h"

namespace evo {

inline constexpr double kTargetSearchFactor = 4.0;

struct HeadingTarget {
  PathPoint point;         // T on the path (distance: from the centre of mass)
  double lookahead = 0.0;  // distance of the plane ahead of the centre of mass along n, m
  bool at_end = false;     // the path ended before the plane: T is the end point
};

// `closest`: the closest point of the path to `com` (global or tracked, see path.h);
// `velocity`: the centre of mass velocity, m/s.
HeadingTarget heading_target(const Path& path, const PathPoint& closest, const glm::dvec3& com,
                             const glm::dvec3& velocity, double min_lookahead, double lookahead_time = 1.0);

}  // namespace evo
