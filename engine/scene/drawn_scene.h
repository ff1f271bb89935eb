#pragma once
// The finished list of what is drawn, built from a RenderScene (MuJoCo's mjv_updateScene; the
// renderer is mjr_render): the scene's capsules with the path, handles and target marker
// appended, and the capsules that shadow the sand chosen. The renderer (engine/render) only
// draws it. No GL.
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace evo {

// How many capsules shadow the sand: the near-sand shader's caster arrays hold this many
// (shaders/sand.glsl, kMaxCasters).
inline constexpr int kMaxShadowCasters = 16;

struct DrawnScene {
  std::vector<SceneCapsule> capsules;  // the scene's, in order, then its decorations
  std::vector<SceneCreature> creatures;
  std::vector<int> shadow_casters;  // indices into capsules, nearest the focus first
  float floor_y = -2.5f;
  float time = 0.0f;
};

// The capsules of `scene` that cast shadows, as indices into scene.capsules: the creatures'
// (scenery and decorations do not), and in a crowd only the selected creature's (none when
// none is selected): shadows of the whole group would spread the near-sand patch, and its
// caster loop, over most of the sand (on llvmpipe 70 of 110 ms a frame, measured). Nearest
// `focus` (the camera's target) first, at most kMaxShadowCasters.
std::vector<int> shadow_casters(const RenderScene& scene, const glm::vec3& focus);

// Everything `scene` draws, with the camera looking at `focus`, into *out (its storage reused
// from frame to frame).
void build_drawn_scene(const RenderScene& scene, const glm::vec3& focus, DrawnScene* out);

}  // namespace evo
