#pragma once
// The orbit camera: it circles a target point at a distance (drag to orbit, wheel to zoom) and
// can glide after a moving creature. Pure maths, no GL: the renderer takes its matrices and the
// path editor its picking rays.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace evo {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

class OrbitCamera {
 public:
  // Limits: never under the target's horizon by more than a little, never straight overhead
  // (the up vector would flip), never inside a creature or out past the fog.
  static constexpr float kMinPitch = -0.35f, kMaxPitch = 1.45f;  // rad
  static constexpr float kMinDistance = 0.8f, kMaxDistance = 60.0f;

  glm::vec3 target{0.0f};
  float yaw = 0.6f;       // rad, about +Y; 0 looks along -Z
  float pitch = 0.35f;    // rad, positive looks down on the target
  float distance = 6.0f;  // m
  float fov_y = 0.87f;    // rad (50 degrees)
  float near_plane = 0.05f, far_plane = 200.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Mouse drag of (dx, dy) pixels in a viewport `height` pixels tall: a drag over the whole
  // height turns the camera by about 180 degrees, whatever the window size.
  void orbit(float dx_pixels, float dy_pixels, float viewport_height);
  // One wheel notch zooms by 12 per cent; positive notches move closer.
  void zoom(float notches);
  // Glides the target towards `point`: exponential smoothing with time constant tau seconds,
  // so the follow speed does not depend on the frame rate. It aims ahead by the point's
  // smoothed velocity times about tau, which cancels the smoothing's lag behind a steady swimmer
  // (without it a creature at 7.5 m/s ran 2.6 m ahead of the target, out of the frame); a
  // jump faster than kMaxFollowSpeed (another creature, a wrap) restarts the estimate.
  void follow(const glm::vec3& point, float dt, float tau = 0.35f);
  static constexpr float kMaxFollowSpeed = 30.0f;  // m/s
  // Moves the target and sets the distance so a sphere of `radius` around `point` fits.
  void frame(const glm::vec3& point, float radius);

  // The ray through pixel (px, py) of a width x height viewport, py downward from the top.
  Ray pixel_ray(float px, float py, float width, float height) const;

 private:
  glm::vec3 followed_{0.0f};        // the point follow() saw last
  glm::vec3 followed_speed_{0.0f};  // its smoothed velocity, m/s
  bool has_followed_ = false;
};

// Where the ray meets the horizontal plane y = height; false when it runs parallel or away.
bool intersect_plane_y(const Ray& ray, float height, glm::vec3* hit);

// Where `world` lands in a width x height viewport (py from the top); false behind the camera.
bool project_to_pixel(const OrbitCamera& camera, const glm::vec3& world, float width, float height, glm::vec2* pixel);

}  // namespace evo
