#include "scene/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace evo {

glm::vec3 OrbitCamera::eye() const {
  const float cp = std::cos(pitch);
  // yaw 0 puts the eye on +Z looking along -Z.
  const glm::vec3 back{cp * std::sin(yaw), std::sin(pitch), cp * std::cos(yaw)};
  return target + distance * back;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(fov_y, std::max(aspect, 1e-3f), near_plane, far_plane);
}

void OrbitCamera::orbit(float dx, float dy, float viewport_height) {
  const float per_pixel = 3.14159265f / std::max(viewport_height, 1.0f);
  yaw -= dx * per_pixel;
  pitch = std::clamp(pitch + dy * per_pixel, kMinPitch, kMaxPitch);
  const float two_pi = 6.28318531f;
  yaw = std::fmod(yaw, two_pi);
  if (yaw < 0.0f) yaw += two_pi;
}

void OrbitCamera::zoom(float notches) {
  distance = std::clamp(distance * std::pow(0.88f, notches), kMinDistance, kMaxDistance);
}

void OrbitCamera::follow(const glm::vec3& point, float dt, float tau) {
  const float a = tau > 0.0f ? 1.0f - std::exp(-std::max(dt, 0.0f) / tau) : 1.0f;
  if (has_followed_ && dt > 0.0f) {
    const glm::vec3 v = (point - followed_) / dt;
    if (glm::length(v) > kMaxFollowSpeed) followed_speed_ = glm::vec3(0.0f);
    else followed_speed_ += (v - followed_speed_) * a;
  }
  followed_ = point;
  has_followed_ = true;
  // The lead that leaves a steady mover exactly centred at this frame rate: dt (1 - a) / a
  // (tau as dt -> 0).
  const float lead = a > 0.0f ? std::max(dt, 0.0f) * (1.0f - a) / a : 0.0f;
  target += (point + followed_speed_ * lead - target) * a;
}

void OrbitCamera::frame(const glm::vec3& point, float radius) {
  target = point;
  has_followed_ = false;
  followed_speed_ = glm::vec3(0.0f);
  // The sphere fits the vertical field of view with a 40 per cent margin.
  distance = std::clamp(1.4f * radius / std::sin(0.5f * fov_y), kMinDistance, kMaxDistance);
}

Ray OrbitCamera::pixel_ray(float px, float py, float width, float height) const {
  const float aspect = width / std::max(height, 1.0f);
  const float x_ndc = 2.0f * (px + 0.5f) / std::max(width, 1.0f) - 1.0f;
  const float y_ndc = 1.0f - 2.0f * (py + 0.5f) / std::max(height, 1.0f);
  const glm::mat4 inv = glm::inverse(projection(aspect) * view());
  glm::vec4 a = inv * glm::vec4(x_ndc, y_ndc, -1.0f, 1.0f);
  glm::vec4 b = inv * glm::vec4(x_ndc, y_ndc, 1.0f, 1.0f);
  a /= a.w;
  b /= b.w;
  Ray r;
  r.origin = glm::vec3(a);
  r.direction = glm::normalize(glm::vec3(b) - glm::vec3(a));
  return r;
}

bool intersect_plane_y(const Ray& ray, float height, glm::vec3* hit) {
  if (std::abs(ray.direction.y) < 1e-6f) return false;
  const float t = (height - ray.origin.y) / ray.direction.y;
  if (t <= 0.0f) return false;
  *hit = ray.origin + t * ray.direction;
  return true;
}

bool project_to_pixel(const OrbitCamera& camera, const glm::vec3& world, float width, float height, glm::vec2* pixel) {
  const glm::vec4 clip = camera.projection(width / std::max(height, 1.0f)) * camera.view() * glm::vec4(world, 1.0f);
  if (clip.w <= 1e-6f) return false;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  pixel->x = (ndc.x + 1.0f) * 0.5f * width - 0.5f;
  pixel->y = (1.0f - ndc.y) * 0.5f * height - 0.5f;
  return true;
}

}  // namespace evo
