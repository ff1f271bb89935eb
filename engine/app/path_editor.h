#pragma once
// Sketching and editing a path with the mouse, as plain logic the GUI feeds with floor hits
// (testable without a window). Points live on the horizontal plane y = height, the swimming
// depth; the renderer drops their shadow onto the sand.
#include <vector>

#include <glm/vec3.hpp>

namespace evo {

class PathEditor {
 public:
  static constexpr float kMinHeight = -20.0f, kMaxHeight = 20.0f;  // the depth field's range, m

  float height = 0.0f;        // y of the drawing plane, m
  float spacing = 0.6f;       // a sketch adds a point once the cursor is this far from the last
  float pick_radius = 0.35f;  // how close (m, horizontally) the cursor must be to grab a point

  const std::vector<glm::vec3>& points() const { return points_; }
  void set_points(const std::vector<glm::vec3>& p);
  void clear() {
    points_.clear();
    hovered_ = dragged_ = -1;
    sketching_ = false;
  }
  // The depth field's value: clamped to its range; NaN and infinities are refused (the old
  // height stays). ImGui clamps a typed value by comparing, which NaN passes.
  void set_height(float h);
  void reverse();

  // Mouse events with the cursor's hit on the drawing plane. Pressing on a point grabs it
  // (moving it while dragged) or, with erase, deletes it; pressing elsewhere starts a new
  // sketch, which replaces the path on release if it holds at least 2 points (a stray click
  // on the sand keeps the old path).
  void hover(const glm::vec3& hit);
  void press(const glm::vec3& hit, bool erase);
  void drag(const glm::vec3& hit);
  void release();
  void cancel();  // drops a sketch in progress, puts a dragged point back

  bool busy() const { return sketching_ || dragged_ >= 0; }
  bool sketching() const { return sketching_; }
  int hovered() const { return hovered_; }
  int dragged() const { return dragged_; }
  // The path to draw now: the sketch in progress while sketching, else the points.
  const std::vector<glm::vec3>& visible() const { return sketching_ ? sketch_ : points_; }
  // The nearest point within pick_radius of hit (horizontally), or -1.
  int pick(const glm::vec3& hit) const;
  bool remove(int index);
  // Length of the polyline, m.
  static float length(const std::vector<glm::vec3>& points);

 private:
  glm::vec3 on_plane(const glm::vec3& hit) const { return {hit.x, height, hit.z}; }

  std::vector<glm::vec3> points_;
  std::vector<glm::vec3> sketch_;
  glm::vec3 drag_origin_{0.0f};
  glm::vec3 last_hit_{0.0f};
  int hovered_ = -1;
  int dragged_ = -1;
  bool sketching_ = false;
};

}  // namespace evo
