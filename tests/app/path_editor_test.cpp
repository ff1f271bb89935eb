// Sketching and editing paths with mouse events, without a window.
#include "app/path_editor.h"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

namespace evo {
namespace {

TEST(PathEditor, ASketchAddsPointsAtTheSpacingAndEndsWhereTheButtonCameUp) {
  PathEditor e;
  e.height = 0.5f;
  e.spacing = 1.0f;
  e.press({0, -3, 0}, false);
  for (int i = 1; i <= 45; ++i) e.drag({0.1f * float(i), -3.0f, 0.0f});  // 4.5 m along x
  EXPECT_TRUE(e.sketching());
  e.release();
  ASSERT_EQ(e.points().size(), 6u);  // 0, 1, 2, 3, 4 and the end at 4.5
  EXPECT_NEAR(e.points()[1].x, 1.0f, 1e-5f);
  EXPECT_NEAR(e.points().back().x, 4.5f, 1e-5f);
  for (const glm::vec3& p : e.points()) EXPECT_FLOAT_EQ(p.y, 0.5f);  // on the drawing plane
  EXPECT_NEAR(PathEditor::length(e.points()), 4.5f, 1e-4f);
}

TEST(PathEditor, ATypedDepthIsClampedAndNotANumberIsRefused) {
  PathEditor e;
  e.set_height(-3.5f);
  EXPECT_EQ(e.height, -3.5f);
  e.set_height(std::nanf(""));
  EXPECT_EQ(e.height, -3.5f);
  e.set_height(1e9f);
  EXPECT_EQ(e.height, PathEditor::kMaxHeight);
  e.set_height(-std::numeric_limits<float>::infinity());
  EXPECT_EQ(e.height, PathEditor::kMaxHeight);
  e.set_height(-1e9f);
  EXPECT_EQ(e.height, PathEditor::kMinHeight);
  e.press({1.0f, 7.0f, 2.0f}, false);  // new points lie on the drawing plane
  e.drag({2.0f, 7.0f, 2.0f});
  e.release();
  ASSERT_FALSE(e.points().empty());
  EXPECT_EQ(e.points()[0].y, PathEditor::kMinHeight);
}

TEST(PathEditor, AStrayClickKeepsTheOldPath) {
  PathEditor e;
  e.set_points({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}});
  e.press({10, 0, 10}, false);  // far from every point: starts a sketch
  e.release();
  EXPECT_EQ(e.points().size(), 3u);
}

TEST(PathEditor, DraggingAPointMovesItHorizontallyAndCancelPutsItBack) {
  PathEditor e;
  e.set_points({{0, 1, 0}, {2, 1.5f, 0}, {4, 1, 0}});
  e.press({2.1f, 0, 0.1f}, false);  // within pick_radius of point 1
  EXPECT_EQ(e.dragged(), 1);
  e.drag({2.0f, 0.0f, 3.0f});
  EXPECT_EQ(e.points()[1], glm::vec3(2.0f, 1.5f, 3.0f));  // keeps its own height
  e.cancel();
  EXPECT_EQ(e.points()[1], glm::vec3(2.0f, 1.5f, 0.0f));
  e.press({2.0f, 0, 0.0f}, false);
  e.drag({2.0f, 0.0f, -1.0f});
  e.release();
  EXPECT_EQ(e.points()[1].z, -1.0f);
  EXPECT_EQ(e.dragged(), -1);
}

TEST(PathEditor, EraseDeletesThePointUnderTheCursorOnly) {
  PathEditor e;
  e.set_points({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}});
  e.press({3.0f, 0, 0}, true);  // 1 m from the nearest: nothing under the cursor
  EXPECT_EQ(e.points().size(), 3u);
  e.press({3.9f, 0, 0.1f}, true);
  ASSERT_EQ(e.points().size(), 2u);
  EXPECT_EQ(e.points()[1].x, 2.0f);
}

TEST(PathEditor, PickTakesTheNearestWithinTheRadiusAndHoverFollowsIt) {
  PathEditor e;
  e.pick_radius = 0.5f;
  e.set_points({{0, 0, 0}, {0.6f, 0, 0}});
  EXPECT_EQ(e.pick({0.35f, 7.0f, 0}), 1);  // height does not matter
  EXPECT_EQ(e.pick({0.25f, 0, 0}), 0);
  EXPECT_EQ(e.pick({0.3f, 0, 0.6f}), -1);
  e.hover({0.55f, 0, 0});
  EXPECT_EQ(e.hovered(), 1);
  e.reverse();
  EXPECT_EQ(e.points()[0].x, 0.6f);
}

}  // namespace
}  // namespace evo
