#pragma once
// The phenotype: a tree of capsules in their rest pose, with joints and motor programs.
// Plain data, made by genome expansion (genome/expand.h) or by hand, and read-only once
// built: every simulation of a creature (any thread) shares one BodyPlan.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "sim/controller.h"
#include "sim/joint.h"

namespace evo {

inline constexpr double kWaterDensity = 1000.0;  // ρ, kg/m³ (Shim & Kim §5)
inline constexpr double kBodyDensity = 1000.0;   // equal to water: neutral buoyancy

// Motor strength rule (the paper gives none). Sims 1994 made strength proportional to the
// larger cross-section of the two parts a joint connects. A torque also needs a lever arm,
// and the muscles that cross a joint must fit through its neck, so here
//   τ_max = kMuscleStress · π R² · R,   R = min(R_parent, R_child):
// a muscle filling the thinner part's cross-section acting at an arm of its radius.
// kMuscleStress is vertebrate skeletal muscle's peak isometric stress (about 0.2 MPa).
// Why the thinner part: with the thicker one fat torsos whipped thin limbs at 27 rad/s,
// strokes no 100 Hz step resolves, and evolution harvested the integration error (the
// measurements: docs/physics.md, Strength rule).
inline constexpr double kMuscleStress = 2.0e5;  // Pa

struct MotorProgram {
  ControllerCurve curve;  // U(t), values in [-1, 1]
  double phase = 0.0;     // offset in periods, [0, 1); used only when the plan enables it
};

struct PartPlan {
  int parent = -1;           // index of the parent part, -1 for the root (parts[0])
  int genome_node = 0;       // the genome node this part was copied from
  int depth = 0;             // distance from the root in the tree
  double length = 0.5;       // L, cylinder length without caps, m
  double radius = 0.15;      // R, m
  glm::dvec3 start{0.0};     // rest pose (world): the start of the axis (z = 0 end)
  glm::dmat3 rotation{1.0};  // rest pose (world): columns are the part's x, y, z axes
  // The joint to the parent, anchored at `start` (unused for the root): its kind (sim/joint.h).
  JointType joint = JointType::Hinge;
  std::array<double, kMaxJointDof> range{0.5, 0.5};  // ± stop per degree of freedom, rad
  std::array<MotorProgram, kMaxJointDof> motor{};    // per degree of freedom
  double mirror_sign = 1.0;                          // -1 on a reflected copy: its motors run mirrored
  double max_torque = 0.0;                           // per motor, N·m (kMuscleStress rule)

  glm::dvec3 axis() const { return rotation[2]; }
  glm::dvec3 end() const { return start + rotation[2] * length; }
  glm::dvec3 centre() const { return start + rotation[2] * (0.5 * length); }
};

struct BodyPlan {
  std::vector<PartPlan> parts;  // parts[0] is the root; a parent comes before its children
  double period = 0.8;          // controller period D, s (0.3-1.2)
  bool phase_offsets = false;   // use MotorProgram::phase (paper §9) or not (paper-faithful)

  int dof() const {
    int n = 0;
    for (size_t i = 1; i < parts.size(); ++i) n += dof_count(parts[i].joint);
    return n;
  }
};

// Mass of a capsule of density kBodyDensity, kg.
double capsule_mass(double radius, double length);

// Fills max_torque from the strength rule for every non-root part.
void assign_motor_strength(BodyPlan& plan);

// For every part, the share of its start (z = 0) and end (z = L) hemispheres' cross-section
// that meets the water, [0, 1] (DragModel::OpenEnds: CapsuleShape::start_open, end_open).
// A part's start lies on its parent's axis, so the parent's capsule covers it out to the
// smaller radius r; a child starting within R of a part's end (or start) covers that end with
// the slice of the child's start sphere in the end's plane. Open share = 1 - (r/R)².
// Joints do not move far from the rest pose relative to these sizes, so it is computed once.
std::vector<std::array<double, 2>> open_end_fractions(const BodyPlan& plan);

// Longest extent of the rest pose, caps included, m: the body length used for BL/s.
double body_length(const BodyPlan& plan);

// The torso (Shim & Kim §7): the part that stays, on average, closest to the centre of mass.
// Index of the part whose mean distance to the centre of mass is smallest (the lowest index
// on a tie); `mean_distance[i]` per part.
int torso_from_distances(const std::vector<double>& mean_distance);

// Checks the plan is a well-formed tree with finite, positive sizes; returns "" or a reason.
std::string validate_plan(const BodyPlan& plan);

}  // namespace evo
