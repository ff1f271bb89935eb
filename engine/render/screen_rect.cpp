#include "render/screen_rect.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

namespace evo {

bool screen_rect(const std::vector<glm::vec3>& circles, float floor_y, const glm::mat4& view_proj, int width,
                 int height, glm::ivec4* rect) {
  constexpr int kSides = 16;
  const float out = 1.0f / std::cos(3.14159265f / kSides);  // the 16-gon's corner radius
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& c : circles)
    for (int k = 0; k < kSides; ++k) {
      const float a = 6.2831853f * float(k) / kSides;
      const glm::vec4 clip =
          view_proj * glm::vec4(c.x + out * c.z * std::cos(a), floor_y, c.y + out * c.z * std::sin(a), 1.0f);
      if (clip.w < 1e-3f) {
        *rect = glm::ivec4(0, 0, width, height);
        return true;
      }
      const glm::vec2 ndc = glm::vec2(clip) / clip.w;
      lo = glm::min(lo, ndc);
      hi = glm::max(hi, ndc);
    }
  const glm::vec2 size{float(width), float(height)};
  // A pixel of margin on each side for the rasteriser's rounding.
  const glm::vec2 a = glm::clamp((lo * 0.5f + 0.5f) * size - 1.0f, glm::vec2(0.0f), size);
  const glm::vec2 b = glm::clamp((hi * 0.5f + 0.5f) * size + 1.0f, glm::vec2(0.0f), size);
  const int x0 = int(std::floor(a.x)), y0 = int(std::floor(a.y));
  const int x1 = int(std::ceil(b.x)), y1 = int(std::ceil(b.y));
  if (x1 <= x0 || y1 <= y0) return false;
  *rect = glm::ivec4(x0, y0, x1 - x0, y1 - y0);
  return true;
}

}  // namespace evo
