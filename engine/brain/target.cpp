#include "brain/target.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace evo {

HeadingTarget heading_target(const Path& path, const PathPoint& closest, const glm::dvec3& com,
                             const glm::dvec3& velocity, double min_lookahead, double lookahead_time) {
  const glm::dvec3 n = path.direction(closest.segment);
  HeadingTarget out;
  out.lookahead = std::max(glm::dot(velocity, n) * lookahead_time, min_lookahead);
  const double plane = glm::dot(n, com) + out.lookahead;
  const double window_end = closest.arc + kTargetSearchFactor * out.lookahead;

  auto finish = [&](const PathPoint& p) {
    out.point = p;
    out.point.distance = glm::length(p.point - com);
    return out;
  };
  // Walk forward from the closest point; `prev_*` is the last place visited.
  double prev_arc = closest.arc;
  double prev_value = glm::dot(n, closest.point) - plane;
  if (prev_value >= 0.0) return finish(closest);
  PathPoint furthest = closest;
  double furthest_value = prev_value;
  for (int i = closest.segment + 1; i <= path.segments(); ++i) {
    const bool past_window = path.arc[size_t(i)] > window_end;
    const double arc = past_window ? window_end : path.arc[size_t(i)];
    const PathPoint here = point_at_arc(path, arc);
    const double value = glm::dot(n, here.point) - plane;
    if (value >= 0.0) {
      // Linear between prev and here: both lie on one segment.
      const double f = prev_value / (prev_value - value);
      return finish(point_at_arc(path, prev_arc + f * (arc - prev_arc)));
    }
    if (value > furthest_value) {
      furthest_value = value;
      furthest = here;
    }
    if (past_window) return finish(furthest);
    prev_arc = arc;
    prev_value = value;
  }
  out.at_end = true;
  return finish(point_at_arc(path, path.length()));
}

}  // namespace evo
