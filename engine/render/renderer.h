#pragma once
// Draws a finished scene (scene/drawn_scene.h) with OpenGL 3.3 core: the open water (a screen
// grid), the sand (a disc of rings around the camera) with the shadows the scene chose, the
// creatures, scenery, path and target (instanced capsules at two levels of detail) and
// drifting specks. It only draws; it owns its GL objects and must be created and used with a
// current context.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "render/shader.h"
#include "scene/drawn_scene.h"
#include "scene/orbit_camera.h"
#include "scene/procedural.h"

namespace evo {

// Towards the sun through the surface: high and a little to the side, so shafts lean and
// shadows fall beside the creature rather than hidden under it.
inline const glm::vec3 kSunDirection{0.30519f, 0.94419f, 0.12398f};  // normalize(.32, .99, .13)

struct RenderSettings {
  // The 3D scene is drawn at this fraction of the window's resolution, then scaled up (the
  // UI stays sharp). 1 on a GPU; Mesa's software renderer pays per pixel, and at 0.5 shades a
  // quarter of them. Renderer() picks the default from GL_RENDERER; EVQ_RENDER_SCALE overrides
  // it. The sandbox lowers it under load (app/resolution_governor.h) unless the variable is set.
  float render_scale = 1.0f;
  bool particles = true;
  int particle_count = 1200;
  float surface_height = 14.0f;  // the water surface above the sand, m (sets caustics, shafts)
  bool profile = false;          // time every pass (glFinish after each: for measuring only)
};

class Renderer {
 public:
  // Loads the shaders from shader_dir (find_shader_dir()); throws InputError on any failure.
  explicit Renderer(const std::string& shader_dir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws into the default framebuffer, width x height pixels (replacing what was there);
  // with ui_layer (a texture of the same size, premultiplied: render/ui_layer.h) laid over.
  void draw(const DrawnScene& scene, const OrbitCamera& camera, int width, int height, GLuint ui_layer = 0);
  // Recompiles the shaders from disk; on failure keeps the old ones and returns the error.
  std::string reload();

  RenderSettings settings;
  // This GL's default render scale (before any change to settings), and whether
  // EVQ_RENDER_SCALE set it: then it stays put.
  float default_scale() const { return default_scale_; }
  bool scale_pinned() const { return scale_pinned_; }

  // With settings.profile: wall ms spent per pass, summed over profiled_frames, and in the
  // last frame drawn.
  enum Pass { kWater, kSand, kCapsules, kParticles, kPresent, kPassCount };
  static const char* pass_name(int pass);
  double pass_ms[kPassCount] = {};
  double frame_pass_ms[kPassCount] = {};
  int profiled_frames = 0;

 private:
  struct Programs {
    ShaderProgram water, sand, sand_near, capsule, particles, present, present_ui;
  };
  struct Lod {
    GLuint vao = 0, vbo = 0, ibo = 0;
    GLsizei indices = 0;
  };
  static void load_programs(const std::string& dir, Programs* p);
  void make_lod(Lod* lod, int segments, int rings);
  void make_grids();
  void bake_textures();
  void bind_common(const ShaderProgram& p, const glm::mat4& view_proj, const glm::vec3& eye, float time,
                   float surface_y) const;
  // Sets the near-sand program's casters and ring (that program in use); returns the circles
  // on the sand (xz centre, radius) outside which they change nothing.
  std::vector<glm::vec3> set_near_sand(const DrawnScene& scene);
  void draw_capsules(const Lod& lod, const std::vector<SceneCapsule>& capsules, const DrawnScene& scene);
  void ensure_target(int width, int height);
  void update_caustics(float time);  // this frame's two caustic layers into caustics_tex_

  std::string dir_;
  float default_scale_ = 1.0f;
  bool scale_pinned_ = false;
  Programs programs_;
  Lod detailed_, simple_;
  GLuint instance_vbo_ = 0;
  size_t instance_capacity_ = 0;
  GLuint empty_vao_ = 0;
  GLuint water_vao_ = 0, water_vbo_ = 0, water_ibo_ = 0;
  GLsizei water_indices_ = 0;
  GLuint sand_vao_ = 0, sand_vbo_ = 0, sand_ibo_ = 0;
  GLsizei sand_indices_ = 0;
  GLuint caustics_tex_ = 0, sand_tex_ = 0, noise_tex_ = 0;
  Texture3D caustics_;                  // the baked loop; caustics_tex_ holds one frame of it
  std::vector<uint8_t> caustic_frame_;  // rg: the two layers' frames, as uploaded
  float caustics_time_ = -1.0f;         // the time caustics_tex_ shows
  GLuint fbo_ = 0, fbo_colour_ = 0, fbo_depth_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
  std::vector<SceneCapsule> creatures_, scenery_;
  std::vector<float> staging_;
};

}  // namespace evo
