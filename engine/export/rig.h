#pragma once
// What the glTF exporter takes: a rig (the body's capsules, hierarchy, rest pose and colours)
// and clips (world poses of every part over time). Plain data, so the exporter is testable
// without ODE; export/sample.h fills clips from the simulation.
//
// Frames. The simulation has no gravity and so no "up"; it is free to use glTF's axes, and
// does: metres, right-handed, the exported coordinates are the simulation's unchanged
// (identity conversion). Paths (brain/path.h) are +Y up in the same axes, so a "follow" clip lies
// on its path as written. The "swim" clip is in the creature's own frame (sample.h): its
// centre of mass near the origin, its mean swimming direction along +Z (glTF's "forward" for
// assets) and its torso's y axis as close to +Y as that allows.
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "sim/body_plan.h"

namespace evo::exporter {

// A rigid transform x -> rotation * x + translation.
struct Rigid {
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z
  glm::dvec3 translation{0.0};

  glm::dvec3 apply(const glm::dvec3& x) const { return rotation * x + translation; }
  Rigid inverse() const {
    const glm::dquat r = glm::conjugate(rotation);
    return {r, -(r * translation)};
  }
};
inline Rigid operator*(const Rigid& a, const Rigid& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// A part's pose: its joint pivot (the start of its axis, where the joint to its parent is
// anchored) and its orientation (columns of the matrix: the part's x, y, z axes; the capsule
// runs along +z from the pivot).
using PartPose = Rigid;

struct RigPart {
  std::string name;  // unique in the rig, e.g. "part_3"
  int parent = -1;   // index into Rig::parts, -1 for the root (parts[0])
  int genome_node = 0;
  double length = 0.5;     // cylinder length without caps, m
  double radius = 0.15;    // m
  glm::dvec3 colour{0.5};  // linear RGB base colour
  PartPose rest;           // rest (bind) pose, in the rig's frame
};

struct Rig {
  std::string name = "creature";
  std::vector<RigPart> parts;  // parents before children
  int torso = 0;               // the part shown as the torso (own colour and name)
};

struct Clip {
  std::string name;           // "swim", "follow"
  std::vector<double> times;  // key times, s, from 0, strictly increasing
  // poses[k][i]: part i at times[k], in the clip's frame (see the top of this file).
  std::vector<std::vector<PartPose>> poses;
  // to_clip[k] maps simulation-world coordinates at times[k] to the clip's frame (identity
  // for "follow"); kept so callers and tests can relate keys to the simulation.
  std::vector<Rigid> to_clip;

  double duration() const { return times.empty() ? 0.0 : times.back() - times.front(); }
};

// A rig from a body plan: part i of the plan is part i of the rig, rest pose as planned.
// Colours are per genome node (reflected copies share their original's colour); the torso
// gets a colour of its own and the name "torso".
Rig make_rig(const BodyPlan& plan, int torso, const std::string& name = "creature");

// Base colour (linear RGB) of a genome node, and of the torso. Deterministic, so the same
// genome always looks the same; hues spread by the golden angle so neighbours differ.
glm::dvec3 node_colour(int genome_node);
glm::dvec3 torso_colour();

// A part's pose from the simulation's capsule centre and rotation (swimmer.h's PartState).
PartPose pose_from_centre(const glm::dvec3& centre, const glm::dmat3& rotation, double length);

// Checks a rig and clips are consistent (sizes, finite values, increasing times, parents
// before children); returns "" or the first problem.
std::string validate(const Rig& rig, const std::vector<Clip>& clips);

}  // namespace evo::exporter
