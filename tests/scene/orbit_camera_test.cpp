// The orbit camera's maths: the view and projection matrices the renderer draws with, picking
// rays, limits, frame-rate independent follow.
#include "scene/orbit_camera.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace evo {
namespace {

TEST(OrbitCamera, CentrePixelRayPointsAtTheTarget) {
  OrbitCamera cam;
  cam.target = {1.0f, -0.5f, 2.0f};
  cam.yaw = 0.9f;
  cam.pitch = 0.4f;
  cam.distance = 7.0f;
  // Pixel centres: the middle of a 200 x 100 viewport lies between pixels 99 and 100.
  const Ray r = cam.pixel_ray(99.5f, 49.5f, 200.0f, 100.0f);
  const glm::vec3 to_target = glm::normalize(cam.target - cam.eye());
  EXPECT_GT(glm::dot(r.direction, to_target), 0.99999f);
  EXPECT_NEAR(glm::length(r.direction), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(cam.eye(), cam.target), 7.0f, 1e-4f);
}

TEST(OrbitCamera, PickingAPlanePointAndProjectingItBackRoundTrips) {
  OrbitCamera cam;
  cam.pitch = 0.6f;
  for (float px : {100.0f, 640.0f, 1100.0f})
    for (float py : {420.0f, 600.0f}) {
      glm::vec3 hit;
      ASSERT_TRUE(intersect_plane_y(cam.pixel_ray(px, py, 1280, 720), -1.0f, &hit));
      EXPECT_NEAR(hit.y, -1.0f, 1e-4f);
      glm::vec2 back;
      ASSERT_TRUE(project_to_pixel(cam, hit, 1280, 720, &back));
      EXPECT_NEAR(back.x, px, 0.05f);
      EXPECT_NEAR(back.y, py, 0.05f);
    }
}

TEST(OrbitCamera, RaysAwayFromOrParallelToThePlaneMissIt) {
  glm::vec3 hit;
  EXPECT_FALSE(intersect_plane_y(Ray{{0, 0, 0}, {0, 1, 0}}, -1.0f, &hit));
  EXPECT_FALSE(intersect_plane_y(Ray{{0, 0, 0}, {1, 0, 0}}, -1.0f, &hit));
  ASSERT_TRUE(intersect_plane_y(Ray{{0, 0, 0}, glm::normalize(glm::vec3(1, -1, 0))}, -2.0f, &hit));
  EXPECT_NEAR(hit.x, 2.0f, 1e-5f);
}

TEST(OrbitCamera, OrbitAndZoomStayInsideTheirLimits) {
  OrbitCamera cam;
  cam.orbit(0.0f, 1e6f, 720.0f);
  EXPECT_FLOAT_EQ(cam.pitch, OrbitCamera::kMaxPitch);
  cam.orbit(0.0f, -1e6f, 720.0f);
  EXPECT_FLOAT_EQ(cam.pitch, OrbitCamera::kMinPitch);
  // A drag over the viewport's height turns by half a turn, whatever its size.
  OrbitCamera a, b;
  a.orbit(720.0f, 0.0f, 720.0f);
  b.orbit(1440.0f, 0.0f, 1440.0f);
  EXPECT_NEAR(a.yaw, b.yaw, 1e-5f);
  EXPECT_NEAR(std::fmod(a.yaw - 0.6f + 4.0f * 3.14159265f, 2.0f * 3.14159265f), 3.14159265f, 1e-4f);
  for (int i = 0; i < 100; ++i) cam.zoom(1.0f);
  EXPECT_FLOAT_EQ(cam.distance, OrbitCamera::kMinDistance);
  for (int i = 0; i < 100; ++i) cam.zoom(-1.0f);
  EXPECT_FLOAT_EQ(cam.distance, OrbitCamera::kMaxDistance);
  OrbitCamera c;
  c.zoom(1.0f);
  EXPECT_NEAR(c.distance, 6.0f * 0.88f, 1e-5f);
}

TEST(OrbitCamera, FollowIsExponentialAndIndependentOfTheFrameRate) {
  OrbitCamera fast, slow;
  const glm::vec3 goal{10.0f, 0.0f, 0.0f};
  for (int i = 0; i < 120; ++i) fast.follow(goal, 1.0f / 120.0f, 0.5f);  // 1 s at 120 Hz
  for (int i = 0; i < 10; ++i) slow.follow(goal, 0.1f, 0.5f);            // 1 s at 10 Hz
  const float expected = 10.0f * (1.0f - std::exp(-2.0f));               // 1 s = 2 tau
  EXPECT_NEAR(fast.target.x, expected, 1e-3f);
  EXPECT_NEAR(slow.target.x, expected, 1e-3f);
}

TEST(OrbitCamera, FollowKeepsUpWithASteadySwimmerAndRestartsAfterAJump) {
  OrbitCamera cam;
  glm::vec3 p{0.0f};
  for (int i = 0; i < 300; ++i) {  // 5 s at 60 Hz, 7.5 m/s along x
    p.x += 7.5f / 60.0f;
    cam.follow(p, 1.0f / 60.0f);
  }
  // Plain smoothing would trail by v tau = 2.6 m; aiming ahead leaves the lag of the velocity's
  // own smoothing, gone after 5 s.
  EXPECT_NEAR(cam.target.x, p.x, 0.05f);
  // A jump (the creature wraps to the tank's far end) is not taken for a speed.
  const glm::vec3 far{-20.0f, 0.0f, 0.0f};
  cam.follow(far, 1.0f / 60.0f);
  for (int i = 0; i < 240; ++i) cam.follow(far, 1.0f / 60.0f);
  EXPECT_NEAR(cam.target.x, far.x, 0.05f);
}

TEST(OrbitCamera, FrameFitsTheSphereInTheFieldOfView) {
  OrbitCamera cam;
  cam.frame({1, 2, 3}, 2.0f);
  EXPECT_EQ(cam.target, glm::vec3(1, 2, 3));
  // The sphere's angular radius seen from the camera stays inside half the field of view.
  EXPECT_LT(std::asin(2.0f / cam.distance), 0.5f * cam.fov_y);
  EXPECT_GT(std::asin(2.0f / cam.distance), 0.5f * 0.5f * cam.fov_y);
}

TEST(OrbitCamera, ViewIsARigidMotionThatPutsTheTargetStraightAheadLevel) {
  OrbitCamera cam;
  cam.target = {1.0f, -0.5f, 2.0f};
  cam.yaw = 0.0f;
  cam.pitch = 0.0f;
  cam.distance = 5.0f;
  // yaw 0, pitch 0: the eye on +z of the target, looking along -z.
  EXPECT_LT(glm::distance(cam.eye(), glm::vec3(1.0f, -0.5f, 7.0f)), 1e-5f);
  cam.yaw = 0.9f;
  cam.pitch = 0.4f;
  const glm::mat4 v = cam.view();
  const glm::mat3 r(v);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::length(r[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(r[i], r[(i + 1) % 3]), 0.0f, 1e-5f);
  }
  EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-5f);  // a rotation, no mirror
  const glm::vec4 eye = v * glm::vec4(cam.eye(), 1.0f);
  const glm::vec4 target = v * glm::vec4(cam.target, 1.0f);
  EXPECT_LT(glm::length(glm::vec3(eye)), 1e-5f);
  EXPECT_LT(glm::distance(glm::vec3(target), glm::vec3(0.0f, 0.0f, -5.0f)), 1e-5f);
  // No roll: the screen's x axis is level in the world, and world up is up on the screen.
  EXPECT_NEAR(r[1][0], 0.0f, 1e-6f);
  EXPECT_GT((r * glm::vec3(0, 1, 0)).y, 0.0f);
}

TEST(OrbitCamera, ProjectionMapsTheNearAndFarPlanesAndTheEdgesOfTheView) {
  OrbitCamera cam;
  const float aspect = 16.0f / 9.0f;
  const glm::mat4 p = cam.projection(aspect);
  auto ndc = [&](const glm::vec3& view_point) {
    const glm::vec4 clip = p * glm::vec4(view_point, 1.0f);
    EXPECT_NEAR(clip.w, -view_point.z, 1e-4f);  // perspective divide by the depth
    return glm::vec3(clip) / clip.w;
  };
  EXPECT_NEAR(ndc({0.0f, 0.0f, -cam.near_plane}).z, -1.0f, 1e-5f);
  EXPECT_NEAR(ndc({0.0f, 0.0f, -cam.far_plane}).z, 1.0f, 1e-5f);
  const float half = std::tan(0.5f * cam.fov_y);
  for (const float depth : {1.0f, 10.0f, 90.0f}) {
    EXPECT_NEAR(ndc({0.0f, half * depth, -depth}).y, 1.0f, 1e-5f);  // the top edge of the view
    EXPECT_NEAR(ndc({aspect * half * depth, 0.0f, -depth}).x, 1.0f, 1e-5f);
    EXPECT_NEAR(ndc({-aspect * half * depth, -half * depth, -depth}).x, -1.0f, 1e-5f);
  }
  // A degenerate viewport does not make a matrix of infinities.
  EXPECT_EQ(cam.projection(0.0f), cam.projection(1e-3f));
}

}  // namespace
}  // namespace evo
