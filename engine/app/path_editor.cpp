#include "app/path_editor.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace evo {

namespace {
float horizontal_distance(const glm::vec3& a, const glm::vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }
}  // namespace

void PathEditor::set_height(float h) {
  if (std::isfinite(h)) height = std::clamp(h, kMinHeight, kMaxHeight);
}

void PathEditor::set_points(const std::vector<glm::vec3>& p) {
  points_ = p;
  hovered_ = dragged_ = -1;
  sketching_ = false;
}

void PathEditor::reverse() { std::reverse(points_.begin(), points_.end()); }

int PathEditor::pick(const glm::vec3& hit) const {
  int best = -1;
  float best_d = pick_radius;
  for (int i = 0; i < int(points_.size()); ++i) {
    const float d = horizontal_distance(points_[i], hit);
    if (d <= best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

bool PathEditor::remove(int index) {
  if (index < 0 || index >= int(points_.size())) return false;
  points_.erase(points_.begin() + index);
  hovered_ = dragged_ = -1;
  return true;
}

void PathEditor::hover(const glm::vec3& hit) {
  if (!busy()) hovered_ = pick(hit);
}

void PathEditor::press(const glm::vec3& hit, bool erase) {
  const int picked = pick(hit);
  if (erase) {
    remove(picked);
    return;
  }
  if (picked >= 0) {
    dragged_ = picked;
    drag_origin_ = points_[picked];
    return;
  }
  sketching_ = true;
  last_hit_ = on_plane(hit);
  sketch_.assign(1, last_hit_);
}

void PathEditor::drag(const glm::vec3& hit) {
  if (dragged_ >= 0) {
    // A dragged point keeps its own height (a loaded 3D path stays 3D).
    points_[dragged_].x = hit.x;
    points_[dragged_].z = hit.z;
  } else if (sketching_) {
    last_hit_ = on_plane(hit);
    if (horizontal_distance(sketch_.back(), hit) >= spacing) sketch_.push_back(last_hit_);
  }
}

void PathEditor::release() {
  if (sketching_) {
    // The stroke ends where the button came up, unless that is almost the last point.
    if (horizontal_distance(sketch_.back(), last_hit_) >= 0.25f * spacing) sketch_.push_back(last_hit_);
    if (sketch_.size() >= 2) points_ = sketch_;
    sketch_.clear();
    sketching_ = false;
  }
  dragged_ = -1;
}

void PathEditor::cancel() {
  if (dragged_ >= 0) points_[dragged_] = drag_origin_;
  dragged_ = -1;
  sketching_ = false;
  sketch_.clear();
}

float PathEditor::length(const std::vector<glm::vec3>& points) {
  float total = 0.0f;
  for (size_t i = 1; i < points.size(); ++i) total += glm::distance(points[i - 1], points[i]);
  return total;
}

}  // namespace evo
