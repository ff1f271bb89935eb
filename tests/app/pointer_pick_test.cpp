// Where the pointer touches the water at the creature's depth.
#include "app/pointer_pick.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>

namespace evo {
namespace {

TEST(PointerPick, APointAtTheCreaturesDepthProjectedToAPixelPicksBackToItself) {
  OrbitCamera cam;
  cam.target = {0.5f, -0.3f, 1.0f};
  cam.yaw = 1.1f;
  cam.pitch = 0.5f;
  cam.distance = 8.0f;
  const float depth = -0.3f;
  for (float x : {-3.0f, 0.0f, 2.5f})
    for (float z : {-2.0f, 0.0f, 3.0f}) {
      const glm::vec3 world(cam.target.x + x, depth, cam.target.z + z);
      glm::vec2 px;
      ASSERT_TRUE(project_to_pixel(cam, world, 1280.0f, 720.0f, &px));
      const std::optional<glm::vec3> hit = pointer_on_water(cam, px.x, px.y, 1280.0f, 720.0f, depth);
      ASSERT_TRUE(hit.has_value()) << x << " " << z;
      EXPECT_NEAR(hit->y, depth, 1e-5f);
      EXPECT_LT(glm::distance(*hit, world), 2e-3f) << x << " " << z;
    }
}

TEST(PointerPick, NoTargetAboveTheHorizonOrPastTheCamerasReach) {
  OrbitCamera cam;
  cam.pitch = 0.1f;  // looking nearly level: the top of the view is sky, its middle far away
  cam.distance = 5.0f;
  const float depth = cam.target.y;
  // Top row: the ray climbs away from a plane below the eye.
  EXPECT_FALSE(pointer_on_water(cam, 640.0f, 0.0f, 1280.0f, 720.0f, depth).has_value());
  // Pixel by pixel down the middle column the hit comes nearer; the first hits are refused as
  // too far, the rest lie within reach, and none beyond it is ever returned.
  bool refused_far = false, accepted = false;
  for (float py = 0.0f; py < 720.0f; py += 1.0f) {
    const Ray ray = cam.pixel_ray(640.0f, py, 1280.0f, 720.0f);
    glm::vec3 plane_hit;
    const bool on_plane = intersect_plane_y(ray, depth, &plane_hit);
    const std::optional<glm::vec3> hit = pointer_on_water(cam, 640.0f, py, 1280.0f, 720.0f, depth);
    if (on_plane && glm::distance(plane_hit, ray.origin) > kMaxPointerReach) {
      refused_far = true;
      EXPECT_FALSE(hit.has_value());
    }
    if (hit) {
      accepted = true;
      EXPECT_LE(glm::distance(*hit, ray.origin), kMaxPointerReach);
    }
  }
  EXPECT_TRUE(refused_far);
  EXPECT_TRUE(accepted);
}

}  // namespace
}  // namespace evo
