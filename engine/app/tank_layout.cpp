#include "app/tank_layout.h"

#include <algorithm>
#include <cmath>

namespace evo {

TankLayout lay_out_tank(const std::vector<float>& extents) {
  TankLayout t;
  const int count = int(extents.size());
  if (count == 0) return t;
  // columns x lane length ~ rows x lane width, with columns x rows >= count.
  t.columns = std::clamp(int(std::lround(std::sqrt(float(count) * kLaneWidthExtents / kLaneLengthExtents))), 1, count);
  t.rows = (count + t.columns - 1) / t.columns;
  std::vector<float> row_extent(size_t(t.rows), 1e-3f);
  for (int i = 0; i < count; ++i)
    row_extent[size_t(i / t.columns)] = std::max(row_extent[size_t(i / t.columns)], extents[size_t(i)]);
  float depth = 0.0f, width = 0.0f;
  for (float e : row_extent) {
    depth += kLaneWidthExtents * e;
    width = std::max(width, float(t.columns) * kLaneLengthExtents * e);
  }
  float z = -0.5f * depth;  // the back edge of the row being laid
  for (int row = 0; row < t.rows; ++row) {
    const float e = row_extent[size_t(row)];
    const float length = kLaneLengthExtents * e, lane_width = kLaneWidthExtents * e;
    for (int col = 0; col < t.columns && row * t.columns + col < count; ++col) {
      t.centres.emplace_back(-0.5f * float(t.columns) * length + (float(col) + 0.5f) * length, 0.0f,
                             z + 0.5f * lane_width);
      t.extents.push_back(e);
    }
    z += lane_width;
  }
  t.radius = 0.5f * std::sqrt(width * width + depth * depth);
  return t;
}

TankLayout lay_out_tank(int count, float extent) {
  return lay_out_tank(std::vector<float>(size_t(std::max(count, 0)), extent));
}

namespace {
// Back into [-half, half] by whole ranges of 2 half.
float wrap(float v, float half) {
  if (half <= 0.0f || std::fabs(v) <= half) return 0.0f;
  const float range = 2.0f * half;
  return -range * std::floor((v + half) / range);
}
}  // namespace

glm::vec3 lane_reach(const TankLayout& layout, size_t lane) {
  const float e = layout.extents[lane], inset = (1.0f + kLaneMarginExtents) * e;
  return {0.5f * kLaneLengthExtents * e - inset, 0.0f, 0.5f * kLaneWidthExtents * e - inset};
}

glm::vec3 wrap_into_lane(const glm::vec3& offset, const TankLayout& layout, size_t lane) {
  const glm::vec3 reach = lane_reach(layout, lane);
  return {wrap(offset.x, reach.x), 0.0f, wrap(offset.z, reach.z)};
}

}  // namespace evo
