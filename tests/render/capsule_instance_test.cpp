// The instance record the capsule shader reads (shaders/capsule_vs.glsl): each field at its
// attribute's place, and the mesh placed from the record lands on the capsule that picking and
// the shadows see (axis from centre - z len/2 to centre + z len/2).
#include "render/capsule_instance.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "render/capsule_mesh.h"
#include "scene/decorations.h"

namespace evo {
namespace {

TEST(CapsuleInstance, EachFieldIsWhereItsShaderAttributeReadsIt) {
  SceneCapsule c;
  c.centre = {1, 2, 3};
  c.radius = 0.25f;
  c.rotation = glm::mat3(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0));
  c.length = 0.75f;
  c.torso = true;
  c.emissive = 0.5f;
  c.colour = {0.1f, 0.2f, 0.3f};
  float f[kFloatsPerInstance];
  pack_capsule_instance(c, true, f);
  const float want[kFloatsPerInstance] = {
      1,    2,    3,    0.25f,  // i_centre: centre, radius
      0,    1,    0,    0.75f,  // i_axis_x: x axis, cylinder length
      0,    0,    1,    1,      // i_axis_y: y axis, torso
      1,    0,    0,    0.5f,   // i_axis_z: z axis, emissive
      0.1f, 0.2f, 0.3f, 1,      // i_colour: colour, selected
  };
  for (int i = 0; i < kFloatsPerInstance; ++i) EXPECT_EQ(f[i], want[i]) << "float " << i;
  c.torso = false;
  pack_capsule_instance(c, false, f);
  EXPECT_EQ(f[11], 0.0f);  // i_axis_y.w: torso
  EXPECT_EQ(f[19], 0.0f);  // i_colour.w: selected
}

TEST(CapsuleInstance, TheMeshPlacedFromARecordLiesOnTheSegmentsCapsule) {
  const glm::vec3 a{0.5f, -1.0f, 2.0f}, b{1.5f, 0.2f, 1.0f};
  const float r = 0.2f;
  const SceneCapsule c = segment_capsule(a, b, r, kPathColour, 0.0f);
  float f[kFloatsPerInstance];
  pack_capsule_instance(c, false, f);
  const CapsuleMesh m = make_capsule_mesh(20, 6);
  const glm::vec3 centre{f[0], f[1], f[2]};
  const glm::mat3 rot(glm::vec3(f[4], f[5], f[6]), glm::vec3(f[8], f[9], f[10]), glm::vec3(f[12], f[13], f[14]));
  for (const CapsuleVertex& v : m.vertices) {
    // capsule_vs.glsl: local = a_dir r + (0, 0, (a_end - 0.5) len); world = centre + rot local.
    const glm::vec3 dir{v.dir[0], v.dir[1], v.dir[2]};
    const glm::vec3 world = centre + rot * (dir * f[3] + glm::vec3(0.0f, 0.0f, (v.end - 0.5f) * f[7]));
    const glm::vec3 ab = b - a;
    const float s = std::fmax(0.0f, std::fmin(1.0f, glm::dot(world - a, ab) / glm::dot(ab, ab)));
    EXPECT_NEAR(glm::distance(world, a + s * ab), r, 1e-5f);
    EXPECT_NEAR(glm::length(rot * dir), 1.0f, 1e-5f);  // the normal the shader lights with
  }
}

}  // namespace
}  // namespace evo
