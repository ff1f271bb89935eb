#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "render/capsule_instance.h"
#include "render/capsule_mesh.h"
#include "render/grid_mesh.h"
#include "render/screen_rect.h"
#include "scene/procedural.h"

namespace evo {

namespace {
constexpr float kSandRadius = 150.0f;        // m: past the fog (transmittance e^-8 there)
constexpr GLuint kInstanceAttribute = 2;     // first of the five per-instance attributes
constexpr float kCoarseBelowPixels = 5.0f;   // a capsule's radius on screen, in scene pixels
constexpr double kCausticLoopSeconds = 7.0;  // s per loop of the caustic animation
}  // namespace

const char* Renderer::pass_name(int pass) {
  static const char* names[] = {"water", "sand", "capsules", "particles", "present"};
  return pass >= 0 && pass < kPassCount ? names[pass] : "?";
}

Renderer::Renderer(const std::string& shader_dir) : dir_(shader_dir) {
  std::string gl_renderer;
  if (const GLubyte* r = glGetString(GL_RENDERER)) gl_renderer = reinterpret_cast<const char*>(r);
  if (gl_renderer.find("llvmpipe") != std::string::npos || gl_renderer.find("softpipe") != std::string::npos)
    settings.render_scale = 0.5f;
  if (const char* env = std::getenv("EVQ_RENDER_SCALE")) {
    const float v = std::strtof(env, nullptr);
    if (v >= 0.1f && v <= 2.0f) {
      settings.render_scale = v;
      scale_pinned_ = true;
    }
  }
  default_scale_ = settings.render_scale;
  load_programs(dir_, &programs_);
  bake_textures();
  glGenVertexArrays(1, &empty_vao_);
  glGenBuffers(1, &instance_vbo_);
  // Creatures get the round mesh; scenery, path and markers (many, small) the coarse one.
  make_lod(&detailed_, 20, 6);
  make_lod(&simple_, 8, 2);
  make_grids();
}

Renderer::~Renderer() {
  for (Lod* l : {&detailed_, &simple_}) {
    glDeleteVertexArrays(1, &l->vao);
    glDeleteBuffers(1, &l->vbo);
    glDeleteBuffers(1, &l->ibo);
  }
  const GLuint buffers[] = {instance_vbo_, water_vbo_, water_ibo_, sand_vbo_, sand_ibo_};
  glDeleteBuffers(5, buffers);
  const GLuint arrays[] = {empty_vao_, water_vao_, sand_vao_};
  glDeleteVertexArrays(3, arrays);
  const GLuint textures[] = {caustics_tex_, sand_tex_, noise_tex_};
  glDeleteTextures(3, textures);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (fbo_colour_) glDeleteTextures(1, &fbo_colour_);
  if (fbo_depth_) glDeleteRenderbuffers(1, &fbo_depth_);
}

void Renderer::load_programs(const std::string& dir, Programs* p) {
  p->water.load(dir, "water_vs.glsl", "water_fs.glsl");
  p->sand.load(dir, "sand_vs.glsl", "sand_fs.glsl");
  p->sand_near.load(dir, "sand_vs.glsl", "sand_near_fs.glsl");
  p->capsule.load(dir, "capsule_vs.glsl", "capsule_fs.glsl");
  p->particles.load(dir, "particles_vs.glsl", "particles_fs.glsl");
  p->present.load(dir, "present_vs.glsl", "present_fs.glsl");
  p->present_ui.load(dir, "present_vs.glsl", "present_ui_fs.glsl");
}

std::string Renderer::reload() {
  try {
    Programs fresh;
    load_programs(dir_, &fresh);
    // All compiled: swap them in (the old ones go with `fresh`).
    programs_.water.swap(fresh.water);
    programs_.sand.swap(fresh.sand);
    programs_.sand_near.swap(fresh.sand_near);
    programs_.capsule.swap(fresh.capsule);
    programs_.particles.swap(fresh.particles);
    programs_.present.swap(fresh.present);
    programs_.present_ui.swap(fresh.present_ui);
    return {};
  } catch (const InputError& e) {
    return e.what();
  }
}

void Renderer::make_lod(Lod* lod, int segments, int rings) {
  const CapsuleMesh mesh = make_capsule_mesh(segments, rings);
  lod->indices = GLsizei(mesh.indices.size());
  glGenVertexArrays(1, &lod->vao);
  glBindVertexArray(lod->vao);
  glGenBuffers(1, &lod->vbo);
  glBindBuffer(GL_ARRAY_BUFFER, lod->vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(CapsuleVertex)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(CapsuleVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(CapsuleVertex),
                        reinterpret_cast<void*>(offsetof(CapsuleVertex, end)));
  glGenBuffers(1, &lod->ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lod->ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)), mesh.indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
}

namespace {
// A static mesh of 2D vertices with indices, as one vertex array.
void upload_grid(const std::vector<float>& v, const std::vector<uint32_t>& idx, GLuint* vao, GLuint* vbo, GLuint* ibo) {
  glGenVertexArrays(1, vao);
  glBindVertexArray(*vao);
  glGenBuffers(1, vbo);
  glBindBuffer(GL_ARRAY_BUFFER, *vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glGenBuffers(1, ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, *ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(uint32_t)), idx.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
}

}  // namespace

void Renderer::make_grids() {
  // Open water: a vertex every ~2 degrees of view. Sand: ring spacing a few per cent of the
  // distance from the camera.
  const GridMesh water = screen_grid(48, 28);
  water_indices_ = GLsizei(water.indices.size());
  upload_grid(water.vertices, water.indices, &water_vao_, &water_vbo_, &water_ibo_);
  const GridMesh sand = disc_grid(40, 64);
  sand_indices_ = GLsizei(sand.indices.size());
  upload_grid(sand.vertices, sand.indices, &sand_vao_, &sand_vbo_, &sand_ibo_);
}

void Renderer::bake_textures() {
  // The caustic cells are ~0.9 m on a 7 m tile (8 cells of 32 texels); 24 frames make a loop
  // whose frame-to-frame motion the linear filter in z blends.
  // The shaders read one frame of it at a time, two layers in r and g (update_caustics).
  caustics_ = bake_caustics(256, 24, 8, 0xCA057ull);
  caustic_frame_.assign(size_t(caustics_.size) * size_t(caustics_.size) * 2, 0);
  glGenTextures(1, &caustics_tex_);
  glBindTexture(GL_TEXTURE_2D, caustics_tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, caustics_.size, caustics_.size, 0, GL_RG, GL_UNSIGNED_BYTE,
               caustic_frame_.data());
  // No mipmaps: a trilinear fetch is twice the texel reads on a software renderer; the fog
  // hides the far caustics' aliasing.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);

  auto upload_2d = [](const Texture2D& t, GLuint* id) {
    glGenTextures(1, id);
    glBindTexture(GL_TEXTURE_2D, *id);
    const GLenum format = t.channels == 4 ? GL_RGBA : GL_RED;
    const GLint internal = t.channels == 4 ? GL_RGBA8 : GL_R8;
    glTexImage2D(GL_TEXTURE_2D, 0, internal, t.size, t.size, 0, format, GL_UNSIGNED_BYTE, t.texels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  };
  upload_2d(bake_sand(512, 0x5A2Dull), &sand_tex_);
  upload_2d(bake_noise(256, 8, 0x2015Eull), &noise_tex_);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::update_caustics(float time) {
  if (time == caustics_time_) return;
  caustics_time_ = time;
  // The two layers run through the loop at different speeds (common.glsl, caustics()).
  const double loop = double(time) / kCausticLoopSeconds;
  caustic_slice(caustics_, loop, caustic_frame_.data(), 2);
  caustic_slice(caustics_, 0.5 - 0.8 * loop, caustic_frame_.data() + 1, 2);
  glBindTexture(GL_TEXTURE_2D, caustics_tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, caustics_.size, caustics_.size, GL_RG, GL_UNSIGNED_BYTE,
                  caustic_frame_.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::ensure_target(int width, int height) {
  if (fbo_ && width == fbo_w_ && height == fbo_h_) return;
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenTextures(1, &fbo_colour_);
    glGenRenderbuffers(1, &fbo_depth_);
  }
  glBindTexture(GL_TEXTURE_2D, fbo_colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, fbo_depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fbo_colour_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fbo_depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the offscreen framebuffer is incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  fbo_w_ = width;
  fbo_h_ = height;
}

void Renderer::bind_common(const ShaderProgram& p, const glm::mat4& view_proj, const glm::vec3& eye, float time,
                           float surface_y) const {
  p.use();
  glUniform1f(p.uniform("u_time"), time);
  glUniform3fv(p.uniform("u_eye"), 1, glm::value_ptr(eye));
  glUniform3fv(p.uniform("u_sun"), 1, glm::value_ptr(kSunDirection));
  glUniform1f(p.uniform("u_surface_y"), surface_y);
  glUniformMatrix4fv(p.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, caustics_tex_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, noise_tex_);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, sand_tex_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(p.uniform("u_caustics"), 0);
  glUniform1i(p.uniform("u_noise"), 1);
  glUniform1i(p.uniform("u_sand"), 2);
}

std::vector<glm::vec3> Renderer::set_near_sand(const DrawnScene& scene) {
  const ShaderProgram& p = programs_.sand_near;
  std::vector<glm::vec3> circles;
  const int n = int(scene.shadow_casters.size());  // chosen by the scene (scene/drawn_scene.h)
  std::vector<float> ca(size_t(4 * kMaxShadowCasters), 0.0f), cb(size_t(4 * kMaxShadowCasters), 0.0f);
  // One circle on the sand around every shadow: the near patch must cover it.
  glm::vec2 lo(1e30f), hi(-1e30f);
  float reach = 0.0f;
  const glm::vec2 lean = glm::vec2(kSunDirection.x, kSunDirection.z) / kSunDirection.y;
  for (int i = 0; i < n; ++i) {
    const SceneCapsule& c = scene.capsules[size_t(scene.shadow_casters[size_t(i)])];
    const glm::vec3 half = c.rotation[2] * (0.5f * c.length);
    const glm::vec3 ends[2] = {c.centre - half, c.centre + half};
    for (int k = 0; k < 3; ++k) {
      ca[4 * i + k] = ends[0][k];
      cb[4 * i + k] = ends[1][k];
    }
    ca[4 * i + 3] = c.radius;
    for (const glm::vec3& e : ends) {
      const float height = std::max(e.y - scene.floor_y, 0.0f);
      const glm::vec2 q = glm::vec2(e.x, e.z) - lean * height;
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
      reach = std::max(reach, 1.5f * c.radius + 0.18f * height + 0.2f);
    }
  }
  const glm::vec2 mid = 0.5f * (lo + hi);
  if (n > 0) circles.emplace_back(mid.x, mid.y, 0.5f * glm::length(hi - lo) + reach);
  glUniform1i(p.uniform("u_caster_count"), n);
  glUniform4fv(p.uniform("u_caster_a"), kMaxShadowCasters, ca.data());
  glUniform4fv(p.uniform("u_caster_b"), kMaxShadowCasters, cb.data());

  glm::vec4 ring(0.0f);
  for (const SceneCreature& sc : scene.creatures)
    if (sc.selected) {
      ring = glm::vec4(sc.centre_of_mass.x, scene.floor_y, sc.centre_of_mass.z, std::max(0.6f * sc.extent, 0.3f));
      // Its glow, exp(-5 d) * 0.05, is under one 8-bit step 0.8 m off the line.
      circles.emplace_back(ring.x, ring.z, ring.w + 0.8f);
      break;
    }
  glUniform4fv(p.uniform("u_ring"), 1, glm::value_ptr(ring));
  const glm::vec3 ring_colour(0.45f, 0.95f, 1.0f);
  glUniform3fv(p.uniform("u_ring_colour"), 1, glm::value_ptr(ring_colour));
  return circles;
}

void Renderer::draw_capsules(const Lod& lod, const std::vector<SceneCapsule>& capsules, const DrawnScene& scene) {
  if (capsules.empty()) return;
  staging_.resize(capsules.size() * kFloatsPerInstance);
  float* f = staging_.data();
  for (const SceneCapsule& c : capsules) {
    // In a crowd the selected creature's rim brightens (capsule_fs.glsl); alone it needs none.
    const bool selected = scene.creatures.size() > 1 && c.creature >= 0 && c.creature < int(scene.creatures.size()) &&
                          scene.creatures[size_t(c.creature)].selected;
    pack_capsule_instance(c, selected, f);
    f += kFloatsPerInstance;
  }
  glBindVertexArray(lod.vao);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  const size_t bytes = staging_.size() * sizeof(float);
  if (bytes > instance_capacity_) {
    instance_capacity_ = std::max(bytes, 2 * instance_capacity_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(instance_capacity_), nullptr, GL_STREAM_DRAW);
  }
  // Orphan-free streaming: a draw per LOD, each uploading its own instances first.
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), staging_.data());
  for (GLuint k = 0; k < 5; ++k) {
    glEnableVertexAttribArray(kInstanceAttribute + k);
    glVertexAttribPointer(kInstanceAttribute + k, 4, GL_FLOAT, GL_FALSE, kFloatsPerInstance * sizeof(float),
                          reinterpret_cast<void*>(size_t(k) * 4 * sizeof(float)));
    glVertexAttribDivisor(kInstanceAttribute + k, 1);
  }
  glDrawElementsInstanced(GL_TRIANGLES, lod.indices, GL_UNSIGNED_INT, nullptr, GLsizei(capsules.size()));
}

void Renderer::draw(const DrawnScene& scene, const OrbitCamera& camera, int width, int height, GLuint ui_layer) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  const float scale = std::clamp(settings.render_scale, 0.1f, 2.0f);
  // Always offscreen, also at scale 1: the present pass adds the vignette.
  const int window_w = width, window_h = height;
  width = std::max(1, int(std::lround(float(width) * scale)));
  height = std::max(1, int(std::lround(float(height) * scale)));
  ensure_target(width, height);
  update_caustics(scene.time);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  using clock = std::chrono::steady_clock;
  auto mark = clock::now();
  auto lap = [&](int pass) {
    if (!settings.profile) return;
    glFinish();
    const auto now = clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - mark).count();
    pass_ms[pass] += ms;
    frame_pass_ms[pass] = ms;
    mark = now;
  };
  if (settings.profile) {
    glFinish();
    mark = clock::now();
    ++profiled_frames;
  }

  glViewport(0, 0, width, height);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);  // every colour pixel is covered, at the latest by the water

  const glm::mat4 view_proj = camera.projection(float(width) / float(height)) * camera.view();
  const glm::vec3 eye = camera.eye();
  const float surface_y = scene.floor_y + settings.surface_height;

  // 1. Creatures first (nearest), so the sand behind them fails the depth test early.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  creatures_.clear();
  scenery_.clear();
  // Creatures get the round mesh, unless they are small on screen in a crowd (a generation):
  // a part under kCoarseBelowPixels in radius has too few pixels to show the finer facets.
  const float pixels_per_radian = float(height) / camera.fov_y;
  for (const SceneCapsule& c : scene.capsules) {
    const bool small =
        scene.creatures.size() > 1 && c.radius * pixels_per_radian < kCoarseBelowPixels * glm::distance(c.centre, eye);
    (c.creature >= 0 && !small ? creatures_ : scenery_).push_back(c);
  }
  bind_common(programs_.capsule, view_proj, eye, scene.time, surface_y);
  draw_capsules(detailed_, creatures_, scene);
  draw_capsules(simple_, scenery_, scene);
  lap(kCapsules);

  // 2. The sand: a disc around the point under the camera. First the patch around the
  // creatures, with their shadows and the selection ring, scissored to the rectangle it
  // covers on screen; then the whole disc without that code, whose depth test (the same
  // vertices, GL_LESS) rejects the patch's pixels before they are shaded.
  glDisable(GL_CULL_FACE);
  auto bind_sand = [&](const ShaderProgram& p) {
    bind_common(p, view_proj, eye, scene.time, surface_y);
    glUniform2f(p.uniform("u_centre"), eye.x, eye.z);
    glUniform1f(p.uniform("u_floor_y"), scene.floor_y);
    glUniform1f(p.uniform("u_radius"), kSandRadius);
  };
  glBindVertexArray(sand_vao_);
  bind_sand(programs_.sand_near);
  glm::ivec4 rect;
  if (screen_rect(set_near_sand(scene), scene.floor_y, view_proj, width, height, &rect)) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, rect.y, rect.z, rect.w);
    glDrawElements(GL_TRIANGLES, sand_indices_, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_SCISSOR_TEST);
  }
  bind_sand(programs_.sand);
  glDrawElements(GL_TRIANGLES, sand_indices_, GL_UNSIGNED_INT, nullptr);
  lap(kSand);

  // 3. Open water wherever nothing else is: its grid sits at the far plane (depth 1, the
  // cleared value), so GL_LEQUAL passes only the pixels nothing has covered.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  bind_common(programs_.water, view_proj, eye, scene.time, surface_y);
  const glm::mat4 inv_view_proj = glm::inverse(view_proj);
  glUniformMatrix4fv(programs_.water.uniform("u_inv_view_proj"), 1, GL_FALSE, glm::value_ptr(inv_view_proj));
  glBindVertexArray(water_vao_);
  glDrawElements(GL_TRIANGLES, water_indices_, GL_UNSIGNED_INT, nullptr);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  lap(kWater);

  // 4. Drifting specks, additive, never writing depth.
  if (settings.particles && settings.particle_count > 0) {
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_PROGRAM_POINT_SIZE);
    bind_common(programs_.particles, view_proj, eye, scene.time, surface_y);
    glUniform3fv(programs_.particles.uniform("u_centre"), 1, glm::value_ptr(camera.target));
    glUniform1f(programs_.particles.uniform("u_box"), 14.0f);
    glUniform1f(programs_.particles.uniform("u_viewport_h"), float(height));
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_POINTS, 0, settings.particle_count);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }
  lap(kParticles);
  glBindVertexArray(0);
  glUseProgram(0);

  {
    // Scale up into the window; the bilinear filter softens edges like a little anti-aliasing.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, window_w, window_h);
    glDisable(GL_DEPTH_TEST);
    const ShaderProgram& present = ui_layer ? programs_.present_ui : programs_.present;
    present.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, fbo_colour_);
    glUniform1i(present.uniform("u_scene"), 0);
    if (ui_layer) {
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, ui_layer);
      glUniform1i(present.uniform("u_ui"), 1);
      glActiveTexture(GL_TEXTURE0);
    }
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
  }
  glViewport(0, 0, window_w, window_h);
  lap(kPresent);
}

}  // namespace evo
