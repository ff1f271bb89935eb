#include "export/gltf_writer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "export/mesh.h"
#include "export/mesh_skin.h"

namespace evo::exporter {

namespace {

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;

// Appends raw data to buffer 0 as its own 4-byte aligned buffer view; returns the view.
int add_view(tinygltf::Model& m, const void* data, size_t bytes, int target, const std::string& name) {
  std::vector<unsigned char>& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView v;
  v.name = name;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& m, int view, int component, int type, size_t count, const std::string& name,
                 std::vector<double> lo = {}, std::vector<double> hi = {}) {
  tinygltf::Accessor a;
  a.name = name;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.minValues = std::move(lo);
  a.maxValues = std::move(hi);
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

int add_vec3(tinygltf::Model& m, const std::vector<glm::vec3>& v, int target, const std::string& name,
             bool with_bounds) {
  const int view = add_view(m, v.data(), v.size() * sizeof(glm::vec3), target, name);
  std::vector<double> lo, hi;
  if (with_bounds) {
    glm::vec3 a, b;
    bounds(v, &a, &b);
    lo = {a.x, a.y, a.z};
    hi = {b.x, b.y, b.z};
  }
  return add_accessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(), name, lo, hi);
}

int add_indices(tinygltf::Model& m, const std::vector<uint32_t>& idx, size_t vertex_count, const std::string& name) {
  const auto [lo_it, hi_it] = std::minmax_element(idx.begin(), idx.end());
  const double bottom = idx.empty() ? 0.0 : double(*lo_it), top = idx.empty() ? 0.0 : double(*hi_it);
  if (vertex_count <= 65535) {
    std::vector<uint16_t> small(idx.begin(), idx.end());
    const int view = add_view(m, small.data(), small.size() * 2, kElementArrayBuffer, name);
    return add_accessor(m, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, idx.size(), name,
                        {bottom}, {top});
  }
  const int view = add_view(m, idx.data(), idx.size() * 4, kElementArrayBuffer, name);
  return add_accessor(m, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size(), name, {bottom},
                      {top});
}

std::vector<double> quat_xyzw(const glm::dquat& q) { return {q.x, q.y, q.z, q.w}; }
std::vector<double> vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Local transform of part i's pivot (relative to its parent's pivot, or to the root node).
Rigid local_pose(const Rig& rig, const std::vector<PartPose>& world, size_t i) {
  const int parent = rig.parts[i].parent;
  return parent < 0 ? world[i] : world[size_t(parent)].inverse() * world[i];
}

int add_material(tinygltf::Model& m, const RigPart& p) {
  tinygltf::Material mat;
  mat.name = p.name;
  mat.pbrMetallicRoughness.baseColorFactor = {p.colour.x, p.colour.y, p.colour.z, 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.45;  // wet skin: a soft highlight
  m.materials.push_back(mat);
  return int(m.materials.size()) - 1;
}

void add_capsules(tinygltf::Model& m, const Rig& rig, const ExportOptions& opt) {
  const int n = int(rig.parts.size());
  for (int i = 0; i < n; ++i) {
    const RigPart& p = rig.parts[size_t(i)];
    const TriangleMesh cap = make_capsule(p.radius, p.length, opt.capsule_segments, opt.capsule_rings);
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = add_vec3(m, cap.positions, kArrayBuffer, p.name + "_positions", true);
    prim.attributes["NORMAL"] = add_vec3(m, cap.normals, kArrayBuffer, p.name + "_normals", false);
    prim.indices = add_indices(m, cap.indices, cap.positions.size(), p.name + "_indices");
    prim.material = i;
    tinygltf::Mesh mesh;
    mesh.name = p.name + "_capsule";
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);

    tinygltf::Node& node = m.nodes[size_t(capsule_node(i, n))];
    node.name = p.name;
    node.mesh = int(m.meshes.size()) - 1;
    node.translation = {0.0, 0.0, 0.5 * p.length};
    tinygltf::Value::Object extras;
    extras["genome_node"] = tinygltf::Value(p.genome_node);
    extras["length"] = tinygltf::Value(p.length);
    extras["radius"] = tinygltf::Value(p.radius);
    node.extras = tinygltf::Value(extras);
    m.nodes[size_t(pivot_node(i))].children.push_back(capsule_node(i, n));
  }
}

void add_skin(tinygltf::Model& m, const Rig& rig, const ExportOptions& opt) {
  const int n = int(rig.parts.size());
  const SkinnedMesh sm = make_skinned_mesh(rig, opt.skin_cell);
  const size_t vc = sm.mesh.positions.size();
  const int pos = add_vec3(m, sm.mesh.positions, kArrayBuffer, rig.name + "_positions", true);
  const int nrm = add_vec3(m, sm.mesh.normals, kArrayBuffer, rig.name + "_normals", false);
  const int jv = add_view(m, sm.joints.data(), vc * 4, kArrayBuffer, rig.name + "_joints");
  const int jnt =
      add_accessor(m, jv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, vc, rig.name + "_joints");
  const int wv = add_view(m, sm.weights.data(), vc * sizeof(glm::vec4), kArrayBuffer, rig.name + "_weights");
  const int wgt = add_accessor(m, wv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, vc, rig.name + "_weights");

  // One mesh; one primitive per part (sharing the vertex data) so each part keeps its material.
  tinygltf::Mesh mesh;
  mesh.name = rig.name + "_skin";
  for (int i = 0; i < n; ++i) {
    std::vector<uint32_t> idx;
    for (size_t t = 0; t < sm.triangle_part.size(); ++t)
      if (sm.triangle_part[t] == i)
        idx.insert(idx.end(), sm.mesh.indices.begin() + long(3 * t), sm.mesh.indices.begin() + long(3 * t + 3));
    if (idx.empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes = {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}};
    prim.indices = add_indices(m, idx, vc, rig.parts[size_t(i)].name + "_skin_indices");
    prim.material = i;
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);

  // Inverse bind matrices: the inverse of each pivot's world transform in the rest pose.
  std::vector<glm::mat4> ibm;
  for (const RigPart& p : rig.parts) {
    const glm::dmat4 world = glm::translate(glm::dmat4(1.0), p.rest.translation) * glm::mat4_cast(p.rest.rotation);
    ibm.push_back(glm::mat4(glm::inverse(world)));
  }
  const int iv = add_view(m, ibm.data(), ibm.size() * sizeof(glm::mat4), 0, rig.name + "_inverse_bind");
  tinygltf::Skin skin;
  skin.name = rig.name + "_skin";
  skin.inverseBindMatrices =
      add_accessor(m, iv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, ibm.size(), skin.name + "_inverse_bind");
  skin.skeleton = pivot_node(0);
  for (int i = 0; i < n; ++i) skin.joints.push_back(pivot_node(i));
  m.skins.push_back(skin);

  tinygltf::Node& node = m.nodes[size_t(1 + n)];
  node.name = rig.name + "_skin";
  node.mesh = int(m.meshes.size()) - 1;
  node.skin = 0;
}

void add_clip(tinygltf::Model& m, const Rig& rig, const Clip& clip) {
  const size_t n = rig.parts.size(), keys = clip.times.size();
  tinygltf::Animation anim;
  anim.name = clip.name;
  std::vector<float> t(clip.times.begin(), clip.times.end());
  const float t0 = t.front(), t1 = t.back();
  const int tv = add_view(m, t.data(), t.size() * 4, 0, clip.name + "_time");
  const int input =
      add_accessor(m, tv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, keys, clip.name + "_time", {t0}, {t1});
  for (size_t i = 0; i < n; ++i) {
    std::vector<glm::vec3> tr(keys);
    std::vector<glm::vec4> rot(keys);
    glm::dquat prev(1, 0, 0, 0);
    for (size_t k = 0; k < keys; ++k) {
      const Rigid local = local_pose(rig, clip.poses[k], i);
      glm::dquat q = glm::normalize(local.rotation);
      // Neighbouring keys in one hemisphere, so interpolation takes the short way.
      if (k > 0 && glm::dot(q, prev) < 0.0) q = -q;
      prev = q;
      tr[k] = glm::vec3(local.translation);
      rot[k] = glm::vec4(float(q.x), float(q.y), float(q.z), float(q.w));
    }
    const std::string base = clip.name + "_" + rig.parts[i].name;
    const int trv = add_view(m, tr.data(), keys * sizeof(glm::vec3), 0, base + "_translation");
    const int rov = add_view(m, rot.data(), keys * sizeof(glm::vec4), 0, base + "_rotation");
    const int tra =
        add_accessor(m, trv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, keys, base + "_translation");
    const int roa = add_accessor(m, rov, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, keys, base + "_rotation");
    for (auto [accessor, path] : {std::pair{tra, "translation"}, std::pair{roa, "rotation"}}) {
      tinygltf::AnimationSampler s;
      s.input = input;
      s.output = accessor;
      s.interpolation = "LINEAR";
      anim.samplers.push_back(s);
      tinygltf::AnimationChannel c;
      c.sampler = int(anim.samplers.size()) - 1;
      c.target_node = pivot_node(int(i));
      c.target_path = path;
      anim.channels.push_back(c);
    }
  }
  m.animations.push_back(anim);
}

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

tinygltf::Model build_model(const Rig& rig, const std::vector<Clip>& clips, const ExportOptions& opt) {
  const std::string problem = validate(rig, clips);
  if (!problem.empty()) throw std::invalid_argument("glTF export: " + problem);
  const int n = int(rig.parts.size());

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "Evoquarium";
  m.buffers.resize(1);
  m.buffers[0].name = rig.name;
  m.nodes.resize(size_t(opt.skinned ? 2 + n : 1 + 2 * n));

  m.nodes[0].name = rig.name;
  m.nodes[0].children.push_back(pivot_node(0));
  std::vector<PartPose> rest;
  for (const RigPart& p : rig.parts) rest.push_back(p.rest);
  for (int i = 0; i < n; ++i) {
    const RigPart& p = rig.parts[size_t(i)];
    tinygltf::Node& node = m.nodes[size_t(pivot_node(i))];
    node.name = p.name + "_joint";
    const Rigid local = local_pose(rig, rest, size_t(i));
    node.translation = vec(local.translation);
    node.rotation = quat_xyzw(glm::normalize(local.rotation));
    if (p.parent >= 0) m.nodes[size_t(pivot_node(p.parent))].children.push_back(pivot_node(i));
    add_material(m, p);
  }

  tinygltf::Scene scene;
  scene.name = rig.name;
  scene.nodes.push_back(0);
  if (opt.skinned) {
    add_skin(m, rig, opt);
    scene.nodes.push_back(1 + n);  // a skinned mesh node is a scene root: engines ignore its transform
  } else {
    add_capsules(m, rig, opt);
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  for (const Clip& c : clips) add_clip(m, rig, c);
  return m;
}

GltfFormat format_for(const std::string& path) {
  const std::string e = lower_extension(path);
  if (e == ".glb") return GltfFormat::Glb;
  if (e == ".gltf") return GltfFormat::Gltf;
  throw InputError(input_message(path, "", "the output must end in .glb or .gltf"));
}

void write_model(const tinygltf::Model& model, const std::string& path, bool side_buffer) {
  const GltfFormat format = format_for(path);
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  const bool binary = format == GltfFormat::Glb;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
    throw InputError(input_message(path, "", "tinygltf could not serialise the model"));
  if (binary || !side_buffer) {
    write_file_atomic(path, out.str());
    return;
  }
  // Side buffer: tinygltf's stream writer always embeds, so point the buffer at FILE.bin here.
  std::filesystem::path bin = std::filesystem::path(path).replace_extension(".bin");
  nlohmann::json doc = nlohmann::json::parse(out.str());
  doc["buffers"][0]["uri"] = bin.filename().string();
  const std::vector<unsigned char>& data = model.buffers.at(0).data;
  write_file_atomic(bin.string(), std::string_view(reinterpret_cast<const char*>(data.data()), data.size()));
  try {
    write_file_atomic(path, doc.dump(2) + "\n");
  } catch (...) {
    std::remove(bin.string().c_str());
    throw;
  }
}

}  // namespace evo::exporter
