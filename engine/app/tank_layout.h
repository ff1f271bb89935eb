#pragma once
// Where a generation swims together in the tank: one lane per creature, parallel to +x (each
// creature is turned to swim along +x, app/tank_generation.h), laid out in a grid on the
// floor, row by row. A row's lanes are alike, sized from the largest body in that row (so one
// big body does not spread the whole group), wider and longer than its bounding sphere, so
// bodies kept inside their lanes never touch; one that reaches a lane's end comes back in at
// the other end (the display moves, the simulation does not).
#include <vector>

#include <glm/vec3.hpp>

namespace evo {

inline constexpr float kLaneLengthExtents = 7.0f;  // lane length / body extent
inline constexpr float kLaneWidthExtents = 3.5f;   // lane width / body extent
// Water kept between a body and its lane's edge, in extents: bodies in neighbouring lanes
// stay at least twice this apart, however they swim.
inline constexpr float kLaneMarginExtents = 0.25f;

struct TankLayout {
  int columns = 0, rows = 0;
  std::vector<glm::vec3> centres;  // lane i's centre (y = 0), i in rank order
  std::vector<float> extents;      // lane i's body extent, m: the largest in its row
  float lane_length(size_t lane) const { return kLaneLengthExtents * extents[lane]; }  // along x
  float lane_width(size_t lane) const { return kLaneWidthExtents * extents[lane]; }    // along z
  glm::vec3 middle{0.0f};                                                              // of the whole grid
  float radius = 0.0f;  // of a circle on the floor around middle that holds every lane
};

// Lanes for creatures whose bounding spheres are `extents` metres, in lane order. The grid
// is about as deep as it is wide (columns of long lanes, rows of narrow ones), centred on the
// origin, filled row by row from the back (-z).
TankLayout lay_out_tank(const std::vector<float>& extents);
// The same for `count` bodies of one extent.
TankLayout lay_out_tank(int count, float extent);

// How far a body's centre may go from lane `lane`'s centre, along x and z: the lane's half
// less the row's extent and the margin.
glm::vec3 lane_reach(const TankLayout& layout, size_t lane);

// The shift (x and z, whole lengths of the reach) that brings a body's centre `offset` from
// its lane's centre back within lane_reach: a centre past one end re-enters at the other.
// Zero while it is within.
glm::vec3 wrap_into_lane(const glm::vec3& offset, const TankLayout& layout, size_t lane);

}  // namespace evo
