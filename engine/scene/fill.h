#pragma once
// Filling a RenderScene from the simulation: a Swimmer's current pose or a BodyPlan's rest
// pose, coloured per creature and per genome node.
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"
#include "sim/body_plan.h"
#include "sim/swimmer.h"

namespace evo {

struct CreatureLook {
  glm::vec3 base_colour{0.95f, 0.45f, 0.25f};
  int torso_part = 0;      // drawn with eyes and a stripe; -1 marks none
  float yaw = 0.0f;        // rad about +Y, turning the body about the world origin...
  glm::vec3 offset{0.0f};  // ...then added to every position (to place it in the tank)
  bool selected = false;
};

// A look for creature `id`: its palette colour and the rest-pose torso of `plan`.
CreatureLook look_for(const BodyPlan& plan, uint64_t id);

// A turn by `yaw` rad about +Y; yaw = atan2(z, x) takes the direction (x, 0, z) onto +x.
glm::dmat3 yaw_rotation(double yaw);

// The part nearest the body's mass-weighted centre in the rest pose. The torso of stage 2
// (docs/stage2.md, Torso) is measured over a short swim (brain/); before any swim this is the
// best guess and, for the compact bodies evolution makes, usually the same part.
int rest_pose_torso(const BodyPlan& plan);

// Appends the creature's capsules and a SceneCreature; returns the creature's index.
int add_swimmer(RenderScene& scene, const Swimmer& swimmer, const CreatureLook& look);
int add_body_plan(RenderScene& scene, const BodyPlan& plan, const CreatureLook& look);

// Replaces the scene's path.
void set_path(RenderScene& scene, const std::vector<glm::dvec3>& points);

}  // namespace evo
