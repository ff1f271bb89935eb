#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <map>

#include "export/mesh.h"
#include "export/mesh_skin.h"
#include "export/rig.h"
#include "export_fixtures.h"
#include "genome/expand.h"

namespace evo::exporter {
namespace {

glm::dvec3 corner(const TriangleMesh& m, size_t t, int c) {
  return glm::dvec3(m.positions[m.indices[3 * t + size_t(c)]]);
}

glm::dvec3 face_normal(const TriangleMesh& m, size_t t) {
  return glm::cross(corner(m, t, 1) - corner(m, t, 0), corner(m, t, 2) - corner(m, t, 0));
}

// Every undirected edge used by exactly two triangles, once in each direction: a closed,
// consistently wound surface.
int bad_edges(const TriangleMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < m.indices.size() / 3; ++t)
    for (int c = 0; c < 3; ++c) directed[{m.indices[3 * t + size_t(c)], m.indices[3 * t + size_t((c + 1) % 3)]}]++;
  int bad = 0;
  for (const auto& [e, n] : directed) {
    auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  return bad;
}

TEST(Capsule, VerticesLieOnTheCapsuleWithExactNormals) {
  const double r = 0.15, l = 0.6;
  const TriangleMesh m = make_capsule(r, l, 12, 5);
  ASSERT_EQ(m.positions.size(), 2u + 12u * 2u * 5u);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::dvec3 p(m.positions[i]), n(m.normals[i]);
    const glm::dvec3 axis_point(0.0, 0.0, std::clamp(p.z, -0.5 * l, 0.5 * l));
    EXPECT_NEAR(glm::length(p - axis_point), r, 1e-6);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
    // The normal points from the nearest axis point through the vertex.
    EXPECT_NEAR(glm::dot(n, glm::normalize(p - axis_point)), 1.0, 1e-6);
  }
  glm::vec3 lo, hi;
  bounds(m.positions, &lo, &hi);
  EXPECT_NEAR(lo.z, -(0.5 * l + r), 1e-6);
  EXPECT_NEAR(hi.z, 0.5 * l + r, 1e-6);
  EXPECT_NEAR(hi.x, r, 1e-6);
}

TEST(Capsule, ClosedAndWoundCounterClockwiseFromOutside) {
  const TriangleMesh m = make_capsule(0.1, 0.4, 16, 6);
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_EQ(m.indices.size() / 3, size_t(2 * 16 + 16 * 2 * (2 * 6 - 1)));
  EXPECT_EQ(bad_edges(m), 0);
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const glm::dvec3 centroid = (corner(m, t, 0) + corner(m, t, 1) + corner(m, t, 2)) / 3.0;
    const glm::dvec3 axis_point(0.0, 0.0, std::clamp(centroid.z, -0.2, 0.2));
    EXPECT_GT(glm::dot(face_normal(m, t), centroid - axis_point), 0.0) << "triangle " << t;
  }
}

TEST(SkinnedMesh, SmoothClosedSurfaceOverTheWholeBody) {
  const Rig rig = make_rig(expand(test::finned_genome()), 0);
  const double cell = 0.04;
  const SkinnedMesh s = make_skinned_mesh(rig, cell);
  const TriangleMesh& m = s.mesh;
  ASSERT_GT(m.positions.size(), 1000u);
  ASSERT_EQ(s.joints.size(), m.positions.size());
  ASSERT_EQ(s.weights.size(), m.positions.size());
  ASSERT_EQ(s.triangle_part.size() * 3, m.indices.size());
  EXPECT_EQ(bad_edges(m), 0);
  const double blend = 0.5 * 0.1;  // half the smallest radius, as make_skinned_mesh
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(body_distance(rig, glm::dvec3(m.positions[i]), blend), 0.0, 1e-3) << "vertex " << i;
    EXPECT_NEAR(glm::length(glm::dvec3(m.normals[i])), 1.0, 1e-5);
    const glm::vec4 w = s.weights[i];
    EXPECT_FLOAT_EQ(w.x + w.y + w.z + w.w, 1.0f);
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(w[k], 0.0f);
      EXPECT_LT(s.joints[i][size_t(k)], rig.parts.size());
    }
  }
  // Faces point outwards: along the surface normal at their corners.
  size_t outward = 0;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const glm::dvec3 n = glm::dvec3(m.normals[m.indices[3 * t]]) + glm::dvec3(m.normals[m.indices[3 * t + 1]]) +
                         glm::dvec3(m.normals[m.indices[3 * t + 2]]);
    outward += glm::dot(face_normal(m, t), n) > 0.0;
  }
  EXPECT_EQ(outward, m.indices.size() / 3);
}

TEST(SkinnedMesh, MidPartVerticesFollowOnePartAndJointsBlendTwo) {
  const Rig rig = make_rig(expand(test::finned_genome()), 0);
  const SkinnedMesh s = make_skinned_mesh(rig, 0.04);
  // The tail's first segment (part 1) joins the torso (part 0) at the torso's end.
  const RigPart& tail = rig.parts[1];
  const glm::dvec3 a = tail.rest.translation, z = tail.rest.rotation * glm::dvec3(0, 0, 1);
  int mid_checked = 0, joint_checked = 0;
  for (size_t i = 0; i < s.mesh.positions.size(); ++i) {
    const glm::dvec3 p(s.mesh.positions[i]);
    const double along = glm::dot(p - a, z);
    const double radial = glm::length((p - a) - z * along);
    if (radial < 0.8 * tail.radius) continue;  // not on the tail's side
    if (std::abs(along - 0.5 * tail.length) < 0.03) {
      EXPECT_EQ(s.joints[i][0], 1) << "vertex " << i;
      EXPECT_GT(s.weights[i][0], 0.95f);
      ++mid_checked;
    }
  }
  // Where the two surfaces meet (the fillet round the joint), torso and tail share a vertex.
  auto surface_distance = [&](const RigPart& part, const glm::dvec3& p) {
    const glm::dvec3 s0 = part.rest.translation, axis = part.rest.rotation * glm::dvec3(0, 0, 1);
    const double t = std::clamp(glm::dot(p - s0, axis), 0.0, part.length);
    return glm::length(p - (s0 + axis * t)) - part.radius;
  };
  for (size_t i = 0; i < s.mesh.positions.size(); ++i) {
    const glm::dvec3 p(s.mesh.positions[i]);
    if (std::abs(surface_distance(rig.parts[0], p)) > 0.02 || std::abs(surface_distance(tail, p)) > 0.02) continue;
    float tail_w = 0, torso_w = 0;
    for (int k = 0; k < 4; ++k) {
      if (s.joints[i][size_t(k)] == 1) tail_w += s.weights[i][k];
      if (s.joints[i][size_t(k)] == 0) torso_w += s.weights[i][k];
    }
    EXPECT_GT(tail_w + torso_w, 0.99f) << "only the two parts that meet there";
    EXPECT_GT(tail_w, 0.25f);
    EXPECT_GT(torso_w, 0.25f);
    ++joint_checked;
  }
  EXPECT_GT(mid_checked, 5);
  EXPECT_GT(joint_checked, 5);
}

TEST(Rig, ColoursPerGenomeNodeAndTorsoStandsOut) {
  const BodyPlan plan = expand(test::finned_genome());
  const Rig rig = make_rig(plan, 0, "finned");
  ASSERT_EQ(rig.parts.size(), 5u);  // torso, two tail segments, two fins
  EXPECT_EQ(rig.parts[0].name, "torso");
  EXPECT_EQ(validate(rig, {}), "");
  for (size_t i = 1; i < rig.parts.size(); ++i) {
    EXPECT_EQ(rig.parts[i].name, "part_" + std::to_string(i));
    EXPECT_EQ(rig.parts[i].colour, node_colour(rig.parts[i].genome_node));
    // The torso is warm (red over blue), every other part cool.
    EXPECT_GT(rig.parts[i].colour.z, rig.parts[i].colour.x);
    // Rest pose: pivot at the planned start, axes the planned axes.
    EXPECT_NEAR(glm::length(rig.parts[i].rest.translation - plan.parts[i].start), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(rig.parts[i].rest.rotation * glm::dvec3(0, 0, 1) - plan.parts[i].axis()), 0.0, 1e-12);
  }
  EXPECT_GT(rig.parts[0].colour.x, rig.parts[0].colour.z);
  EXPECT_NE(node_colour(1), node_colour(2));
}

}  // namespace
}  // namespace evo::exporter
