#pragma once
// Joint kinds: what a kind of joint is, in one table (kJointKinds). Plain data: the genome, the
// files and the brain read a kind's name and degrees of freedom here without ODE. How a kind
// becomes an ODE joint (creation, motors, angles) is its own file, sim/joint_<kind>.cpp, reached
// through the row's `ode` (sim/ode_joint.h); Box2D v3 keeps one file per joint kind the same way.
// A new kind: a JointType value, a row below, its sim/joint_<kind>.cpp (docs/decisions.md, Modules).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace evo {

// The values are stored (train files, score reuse keys): a new kind takes a new value.
enum class JointType : uint8_t { Hinge = 1, Universal = 2 };

// Most degrees of freedom a joint has: PartPlan and NodeGene keep a range and a motor program
// for each (a hinge's second is kept for a mutation to a universal joint).
inline constexpr int kMaxJointDof = 2;

// The child part's local axis a degree of freedom turns about.
enum class JointAxis : uint8_t { X, Y };

struct OdeJoint;  // sim/ode_joint.h: the kind's ODE functions, defined by sim/joint_<kind>.cpp
extern const OdeJoint kHingeOdeJoint;
extern const OdeJoint kUniversalOdeJoint;

struct JointKind {
  JointType type;
  const char* name;  // in creature files
  int dof;           // degrees of freedom, <= kMaxJointDof; a motor each
  std::array<JointAxis, kMaxJointDof> axis;
  const OdeJoint* ode;
};

// Two kinds cover what swimming needs (fins flap, tails sweep, a universal joint does both); a
// ball joint would add a third motor per joint whose twist about the limb's own axis moves
// almost no water (sim/drag.h: the axial coefficient is tiny).
inline constexpr JointKind kJointKinds[] = {
    // Turns about the child's local x.
    {JointType::Hinge, "hinge", 1, {JointAxis::X, JointAxis::X}, &kHingeOdeJoint},
    // Turns about the child's local x, then its local y.
    {JointType::Universal, "universal", 2, {JointAxis::X, JointAxis::Y}, &kUniversalOdeJoint},
};

// The row of `type`; nullptr for a value no row has (a corrupt genome).
constexpr const JointKind* find_joint_kind(JointType type) {
  for (const JointKind& k : kJointKinds)
    if (k.type == type) return &k;
  return nullptr;
}
constexpr bool is_joint_type(JointType type) { return find_joint_kind(type) != nullptr; }
// The row of a valid `type` (validate_plan and validate_genome reject the others).
constexpr const JointKind& joint_kind(JointType type) { return *find_joint_kind(type); }

inline int dof_count(JointType type) { return joint_kind(type).dof; }

inline constexpr size_t kJointKindCount = sizeof(kJointKinds) / sizeof(kJointKinds[0]);
// The row index of a valid `type`.
constexpr size_t joint_kind_index(JointType type) { return size_t(&joint_kind(type) - kJointKinds); }
inline const char* joint_type_name(JointType type) { return joint_kind(type).name; }
// The kind called `name`; false (and *type unchanged) for an unknown name.
bool parse_joint_type(const std::string& name, JointType* type);
// Every kind's name for an error message: "\"hinge\" or \"universal\"".
std::string joint_type_choices();

}  // namespace evo
