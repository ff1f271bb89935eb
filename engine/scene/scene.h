#pragma once
// The render scene: plain data the engine fills and the renderer only draws (MuJoCo's mjv_/mjr_
// split). No GL anywhere in here. World frame: +Y up (as glTF and the path files), metres.
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace evo {

struct SceneCapsule {
  glm::vec3 centre{0.0f};    // centre of the capsule's axis
  glm::mat3 rotation{1.0f};  // columns: the part's x, y, z axes; the axis is z
  float radius = 0.15f;
  float length = 0.5f;     // cylinder length without the caps (0 draws a sphere)
  glm::vec3 colour{1.0f};  // albedo, sRGB 0-1 (the renderer linearises it)
  bool torso = false;      // drawn with markings (eyes, a back stripe)
  float emissive = 0.0f;   // 0 lit normally; 1 glows (path, target marker)
  int creature = 0;        // which SceneCreature it belongs to (-1: decoration)
};

struct SceneCreature {
  glm::vec3 centre_of_mass{0.0f};
  float extent = 1.0f;  // radius of a sphere that holds the whole body, m
  bool selected = false;
};

struct ScenePath {
  std::vector<glm::vec3> points;  // the piecewise-linear path, world
  int highlighted = -1;           // point under the cursor or being dragged (-1: none)
  bool editing = false;           // draw handles on every point
};

// What the camera should look at; the orbit camera follows it if the user asks to.
struct CameraHint {
  glm::vec3 focus{0.0f};
  float radius = 1.5f;  // how much of the scene should stay in view around focus
};

struct RenderScene {
  std::vector<SceneCapsule> capsules;
  std::vector<SceneCreature> creatures;
  ScenePath path;
  bool has_target = false;
  glm::vec3 target{0.0f};  // the heading rule's current target point
  float floor_y = -2.5f;   // height of the sand
  float time = 0.0f;       // seconds, drives caustics, plankton, pulses
  CameraHint camera;
};

}  // namespace evo
