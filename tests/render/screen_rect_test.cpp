// The scissor rectangle of the near-sand pass: it holds every pixel of the circles it is given,
// not much more, and the whole viewport when a circle reaches behind the camera.
#include "render/screen_rect.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

#include "scene/orbit_camera.h"

namespace evo {
namespace {

constexpr int kWidth = 640, kHeight = 360;

glm::mat4 view_proj(const OrbitCamera& cam) { return cam.projection(float(kWidth) / kHeight) * cam.view(); }

// The pixel (x right, y up from the bottom) where a point lands.
glm::vec2 pixel(const glm::mat4& vp, const glm::vec3& p) {
  const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return (ndc * 0.5f + 0.5f) * glm::vec2(kWidth, kHeight);
}

TEST(ScreenRect, HoldsEveryPointOfTheCirclesAndLittleMore) {
  OrbitCamera cam;
  cam.target = {0.0f, -2.0f, 0.0f};
  cam.distance = 8.0f;
  const float floor_y = -2.5f;
  const glm::mat4 vp = view_proj(cam);
  const std::vector<glm::vec3> circles = {{0.5f, 0.0f, 1.0f}, {-1.0f, 1.0f, 0.4f}};
  glm::ivec4 rect;
  ASSERT_TRUE(screen_rect(circles, floor_y, vp, kWidth, kHeight, &rect));
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& c : circles)
    for (int k = 0; k < 360; ++k) {
      const float a = 6.2831853f * float(k) / 360.0f;
      const glm::vec2 p = pixel(vp, {c.x + c.z * std::cos(a), floor_y, c.y + c.z * std::sin(a)});
      EXPECT_GE(p.x, float(rect.x));
      EXPECT_GE(p.y, float(rect.y));
      EXPECT_LE(p.x, float(rect.x + rect.z));
      EXPECT_LE(p.y, float(rect.y + rect.w));
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  // The 16-gon is 2 per cent wider than its circle; with the pixel of margin each side and
  // the rounding, a few pixels more than the circles' own box.
  EXPECT_LE(float(rect.z), 1.05f * (hi.x - lo.x) + 4.0f);
  EXPECT_LE(float(rect.w), 1.05f * (hi.y - lo.y) + 4.0f);
  EXPECT_GT(float(rect.z), hi.x - lo.x);
}

TEST(ScreenRect, ACircleOffScreenIsEmptyAndOneBehindTheCameraTakesTheWholeViewport) {
  OrbitCamera cam;
  cam.target = {0.0f, -2.0f, 0.0f};
  cam.yaw = 0.0f;  // looking along -z from +z
  const glm::mat4 vp = view_proj(cam);
  glm::ivec4 rect{-1};
  // Far to the side, in front of the camera: clipped to nothing.
  EXPECT_FALSE(screen_rect({{200.0f, -20.0f, 1.0f}}, -2.5f, vp, kWidth, kHeight, &rect));
  EXPECT_FALSE(screen_rect({}, -2.5f, vp, kWidth, kHeight, &rect));
  // Around the eye's foot and wide: part of it lies behind the camera.
  const glm::vec3 eye = cam.eye();
  ASSERT_TRUE(screen_rect({{eye.x, eye.z, 20.0f}}, -2.5f, vp, kWidth, kHeight, &rect));
  EXPECT_EQ(rect, glm::ivec4(0, 0, kWidth, kHeight));
}

}  // namespace
}  // namespace evo
