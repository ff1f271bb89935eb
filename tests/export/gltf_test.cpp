// Round trips: build and write a model, read it back with tinygltf, compare with what went in.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <set>

#include "core/error.h"
#include "export/gltf_writer.h"
#include "export/sample.h"
#include "export/sample_follow.h"
#include "export_fixtures.h"
#include "genome/expand.h"
#include "scratch_dir.h"

namespace evo::exporter {
namespace {

tinygltf::Model load(const std::string& file) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = format_for(file) == GltfFormat::Glb ? loader.LoadBinaryFromFile(&m, &err, &warn, file)
                                                      : loader.LoadASCIIFromFile(&m, &err, &warn, file);
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(err, "");
  return m;
}

// An accessor's float components, tightly packed.
std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors.at(size_t(accessor));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& v = m.bufferViews.at(size_t(a.bufferView));
  const size_t n = a.count * size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers.at(size_t(v.buffer)).data.data() + v.byteOffset + a.byteOffset, n * 4);
  return out;
}

struct Fixture {
  BodyPlan plan = expand(test::finned_genome());
  SwimSample swim = sample_swim(plan);
  Rig rig = make_rig(plan, swim.torso, "finned");
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// World pose of every part at key k, composed from the animated pivots' local TRS.
std::vector<Rigid> animated_world(const tinygltf::Model& m, const tinygltf::Animation& anim, const Rig& rig, size_t k) {
  const size_t n = rig.parts.size();
  std::vector<Rigid> local(n);
  for (const tinygltf::AnimationChannel& c : anim.channels) {
    const int part = c.target_node - 1;
    EXPECT_GE(part, 0);
    EXPECT_LT(part, int(n));
    const std::vector<float> v = floats(m, anim.samplers[size_t(c.sampler)].output);
    if (c.target_path == "translation")
      local[size_t(part)].translation = glm::dvec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
    else if (c.target_path == "rotation")
      local[size_t(part)].rotation = glm::dquat(v[4 * k + 3], v[4 * k], v[4 * k + 1], v[4 * k + 2]);
    else ADD_FAILURE() << "unexpected channel " << c.target_path;
  }
  std::vector<Rigid> world(n);
  for (size_t i = 0; i < n; ++i)
    world[i] = rig.parts[i].parent < 0 ? local[i] : world[size_t(rig.parts[i].parent)] * local[i];
  return world;
}

// Keys read back (times, and world poses composed from the pivots' local TRS) are the clip's.
void expect_clip_round_trip(const tinygltf::Model& m, const tinygltf::Animation& anim, const Clip& clip,
                            const Rig& rig) {
  const size_t n = rig.parts.size(), keys = clip.times.size();
  EXPECT_EQ(anim.name, clip.name);
  EXPECT_EQ(anim.channels.size(), 2 * n);  // translation and rotation of every pivot
  for (const tinygltf::AnimationSampler& s : anim.samplers) {
    EXPECT_EQ(s.interpolation, "LINEAR");
    const tinygltf::Accessor& in = m.accessors[size_t(s.input)];
    ASSERT_EQ(in.count, keys);
    EXPECT_EQ(in.minValues.at(0), float(clip.times.front()));
    EXPECT_EQ(in.maxValues.at(0), float(clip.times.back()));
    const std::vector<float> t = floats(m, s.input);
    for (size_t k = 0; k < keys; ++k) EXPECT_EQ(t[k], float(clip.times[k]));
  }
  for (size_t k = 0; k < keys; ++k) {
    const std::vector<Rigid> world = animated_world(m, anim, rig, k);
    for (size_t i = 0; i < n; ++i) {
      const PartPose& want = clip.poses[k][i];
      // float32 storage: ~1e-7 relative, composed over up to three levels.
      const double scale = 1.0 + glm::length(want.translation);
      EXPECT_LT(glm::length(world[i].translation - want.translation), 2e-6 * scale) << "key " << k << " part " << i;
      EXPECT_GT(std::abs(glm::dot(glm::normalize(world[i].rotation), want.rotation)), 1.0 - 1e-9);
    }
  }
}

void expect_swim_round_trip(const tinygltf::Model& m, const Fixture& f) {
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& anim = m.animations[0];
  EXPECT_EQ(anim.name, "swim");
  expect_clip_round_trip(m, anim, f.swim.clip, f.rig);
  const size_t keys = f.swim.clip.times.size();
  for (const tinygltf::AnimationSampler& s : anim.samplers) {
    EXPECT_EQ(floats(m, s.input).back(), float(f.plan.period));  // exactly one period
    // Seamless loop: the last key is the first, bit for bit.
    const std::vector<float> v = floats(m, s.output);
    const size_t width = v.size() / keys;
    for (size_t c = 0; c < width; ++c) EXPECT_EQ(v[c], v[(keys - 1) * width + c]);
  }
}

void expect_names_and_materials(const tinygltf::Model& m, const Fixture& f) {
  std::set<std::string> names;
  for (const tinygltf::Node& node : m.nodes) {
    EXPECT_FALSE(node.name.empty());
    EXPECT_TRUE(names.insert(node.name).second) << "duplicate node name " << node.name;
  }
  for (const tinygltf::Mesh& mesh : m.meshes) EXPECT_FALSE(mesh.name.empty());
  ASSERT_EQ(m.materials.size(), f.rig.parts.size());
  const tinygltf::Material& torso = m.materials[size_t(f.swim.torso)];
  EXPECT_EQ(torso.name, "torso");
  EXPECT_NEAR(torso.pbrMetallicRoughness.baseColorFactor[0], torso_colour().x, 1e-12);
  for (size_t i = 0; i < f.rig.parts.size(); ++i) {
    const tinygltf::Node& pivot = m.nodes[size_t(pivot_node(int(i)))];
    EXPECT_EQ(pivot.name, f.rig.parts[i].name + "_joint");
    const int parent = f.rig.parts[i].parent;
    const tinygltf::Node& up = m.nodes[size_t(parent < 0 ? 0 : pivot_node(parent))];
    EXPECT_EQ(std::count(up.children.begin(), up.children.end(), pivot_node(int(i))), 1);
  }
}

TEST(GltfRoundTrip, RigidGlb) {
  const Fixture& f = fixture();
  test::ScratchDir dir("rigid");
  const std::string file = dir.file("finned.glb");
  write_model(build_model(f.rig, {f.swim.clip}), file);
  EXPECT_EQ(dir.entries(), 1);  // no temporary left behind
  const tinygltf::Model m = load(file);
  const size_t n = f.rig.parts.size();
  EXPECT_EQ(m.nodes.size(), 1 + 2 * n);
  EXPECT_EQ(m.meshes.size(), n);
  EXPECT_EQ(m.skins.size(), 0u);
  expect_names_and_materials(m, f);
  expect_swim_round_trip(m, f);
  for (size_t i = 0; i < n; ++i) {
    const tinygltf::Node& cap = m.nodes[size_t(capsule_node(int(i), int(n)))];
    EXPECT_EQ(cap.name, f.rig.parts[i].name);
    ASSERT_EQ(cap.translation.size(), 3u);
    EXPECT_DOUBLE_EQ(cap.translation[2], 0.5 * f.rig.parts[i].length);
    EXPECT_EQ(cap.extras.Get("genome_node").GetNumberAsInt(), f.rig.parts[i].genome_node);
    const tinygltf::Primitive& prim = m.meshes[size_t(cap.mesh)].primitives.at(0);
    EXPECT_EQ(prim.material, int(i));
    const tinygltf::Accessor& pos = m.accessors[size_t(prim.attributes.at("POSITION"))];
    EXPECT_NEAR(pos.maxValues[2], 0.5 * f.rig.parts[i].length + f.rig.parts[i].radius, 1e-6);
    EXPECT_EQ(prim.attributes.count("NORMAL"), 1u);
  }
  // The rest pose in the node defaults composes back to the rig's rest pose.
  for (size_t i = 0; i < n; ++i) {
    Rigid w;
    for (int p = int(i); p >= 0; p = f.rig.parts[size_t(p)].parent) {
      const tinygltf::Node& node = m.nodes[size_t(pivot_node(p))];
      const Rigid local{glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]),
                        glm::dvec3(node.translation[0], node.translation[1], node.translation[2])};
      w = local * w;
    }
    EXPECT_LT(glm::length(w.translation - f.rig.parts[i].rest.translation), 1e-12);
  }
}

TEST(GltfRoundTrip, EmbeddedAndSideBufferGltf) {
  const Fixture& f = fixture();
  test::ScratchDir dir("json");
  const tinygltf::Model built = build_model(f.rig, {f.swim.clip});
  write_model(built, dir.file("embedded.gltf"));
  EXPECT_EQ(dir.entries(), 1);
  write_model(built, dir.file("side.gltf"), /*side_buffer=*/true);
  ASSERT_TRUE(std::filesystem::exists(dir.file("side.bin")));
  EXPECT_EQ(std::filesystem::file_size(dir.file("side.bin")), built.buffers[0].data.size());
  EXPECT_EQ(dir.entries(), 3);
  for (const char* name : {"embedded.gltf", "side.gltf"}) {
    const tinygltf::Model m = load(dir.file(name));
    EXPECT_EQ(m.nodes.size(), built.nodes.size());
    EXPECT_EQ(m.buffers.at(0).data, built.buffers[0].data);
    expect_swim_round_trip(m, f);
  }
}

TEST(GltfRoundTrip, SkinnedGlb) {
  const Fixture& f = fixture();
  test::ScratchDir dir("skinned");
  const std::string file = dir.file("finned.glb");
  ExportOptions opt;
  opt.skinned = true;
  write_model(build_model(f.rig, {f.swim.clip}, opt), file);
  const tinygltf::Model m = load(file);
  const size_t n = f.rig.parts.size();
  EXPECT_EQ(m.nodes.size(), 2 + n);
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.skins.size(), 1u);
  expect_names_and_materials(m, f);
  expect_swim_round_trip(m, f);
  const tinygltf::Skin& skin = m.skins[0];
  ASSERT_EQ(skin.joints.size(), n);
  const tinygltf::Node& mesh_node = m.nodes[1 + n];
  EXPECT_EQ(mesh_node.skin, 0);
  EXPECT_EQ(m.scenes[0].nodes, (std::vector<int>{0, int(1 + n)}));
  // Inverse bind matrix times the joint's rest world transform is the identity.
  const std::vector<float> ibm = floats(m, skin.inverseBindMatrices);
  for (size_t i = 0; i < n; ++i) {
    glm::mat4 inv;
    std::memcpy(&inv[0][0], ibm.data() + 16 * i, 64);
    const RigPart& p = f.rig.parts[i];
    const glm::dmat4 world = glm::translate(glm::dmat4(1.0), p.rest.translation) * glm::mat4_cast(p.rest.rotation);
    const glm::dmat4 id = glm::dmat4(inv) * world;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(id[c][r], c == r ? 1.0 : 0.0, 1e-5);
  }
  // Every primitive shares one set of skinned vertices; one primitive per part.
  const tinygltf::Mesh& mesh = m.meshes[0];
  EXPECT_EQ(mesh.primitives.size(), n);
  for (const tinygltf::Primitive& prim : mesh.primitives) {
    EXPECT_EQ(prim.attributes.at("POSITION"), mesh.primitives[0].attributes.at("POSITION"));
    EXPECT_EQ(prim.attributes.count("JOINTS_0"), 1u);
    EXPECT_EQ(prim.attributes.count("WEIGHTS_0"), 1u);
  }
}

TEST(GltfRoundTrip, SwimAndFollowClips) {
  const Fixture& f = fixture();
  const Creature creature = test::finned_with_brain();
  const Network brain(NetworkShape{f.plan.dof(), creature.brains[0].hidden}, creature.brains[0].weights);
  const FollowCourse course = make_course(f.plan, make_path({{0, 0, 0}, {2, 0, 0}, {3, 1, 1}}, "test"));
  FollowSampling opt;
  opt.seconds = 2.0;
  const FollowSample follow = sample_follow(course, &brain, FollowParams{}, opt);
  test::ScratchDir dir("follow");
  for (bool skinned : {false, true}) {
    const std::string file = dir.file(skinned ? "skinned.glb" : "rigid.gltf");
    ExportOptions eo;
    eo.skinned = skinned;
    write_model(build_model(f.rig, {f.swim.clip, follow.clip}, eo), file);
    const tinygltf::Model m = load(file);
    ASSERT_EQ(m.animations.size(), 2u);
    EXPECT_EQ(m.animations[0].name, "swim");
    EXPECT_EQ(m.animations[1].name, "follow");
    expect_clip_round_trip(m, m.animations[0], f.swim.clip, f.rig);
    expect_clip_round_trip(m, m.animations[1], follow.clip, f.rig);
    EXPECT_NEAR(m.accessors[size_t(m.animations[1].samplers[0].input)].maxValues[0], 2.0, 1e-6);
  }
}

TEST(GltfWrite, FailuresLeaveNoFile) {
  const Fixture& f = fixture();
  test::ScratchDir dir("fail");
  const tinygltf::Model built = build_model(f.rig, {f.swim.clip});
  EXPECT_THROW(write_model(built, dir.file("missing_dir/finned.glb")), InputError);
  EXPECT_THROW(write_model(built, dir.file("finned.obj")), InputError);
  EXPECT_THROW(write_model(built, dir.file("missing_dir/finned.gltf"), true), InputError);
  EXPECT_EQ(dir.entries(), 0);
  // A directory in the way of the output: nothing is written, the directory stays.
  std::filesystem::create_directory(dir.file("taken.glb"));
  EXPECT_THROW(write_model(built, dir.file("taken.glb")), InputError);
  EXPECT_EQ(dir.entries(), 1);
  try {
    write_model(built, dir.file("missing_dir/finned.glb"));
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("finned.glb"), std::string::npos);
  }
}

TEST(GltfBuild, RejectsInconsistentInput) {
  const Fixture& f = fixture();
  Clip bad = f.swim.clip;
  bad.poses[3].pop_back();
  EXPECT_THROW(build_model(f.rig, {bad}), std::invalid_argument);
  bad = f.swim.clip;
  bad.times[2] = bad.times[1];
  EXPECT_THROW(build_model(f.rig, {bad}), std::invalid_argument);
  Rig rig = f.rig;
  rig.parts[2].parent = 3;
  EXPECT_THROW(build_model(rig, {}), std::invalid_argument);
}

}  // namespace
}  // namespace evo::exporter
