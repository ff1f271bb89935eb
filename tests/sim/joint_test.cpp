// The table of joint kinds (sim/joint.h) against what ODE does with each kind
// (sim/joint_<kind>.cpp): a motor turns its joint about the axis the row names, and the angle
// read back is that turn.
#include "sim/joint.h"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "sim/swimmer.h"

namespace evo {
namespace {

TEST(JointTable, EveryKindHasADistinctNameThatReadsBack) {
  std::set<std::string> names;
  for (const JointKind& k : kJointKinds) {
    EXPECT_GE(k.dof, 1);
    EXPECT_LE(k.dof, kMaxJointDof);
    EXPECT_EQ(dof_count(k.type), k.dof);
    EXPECT_NE(k.ode, nullptr);
    JointType back = k.type == JointType::Hinge ? JointType::Universal : JointType::Hinge;
    ASSERT_TRUE(parse_joint_type(k.name, &back)) << k.name;
    EXPECT_EQ(back, k.type);
    names.insert(k.name);
  }
  EXPECT_EQ(names.size(), std::size(kJointKinds));
  EXPECT_EQ(dof_count(JointType::Hinge), 1);
  EXPECT_EQ(dof_count(JointType::Universal), 2);
  EXPECT_EQ(joint_type_choices(), "\"hinge\" or \"universal\"");
  EXPECT_FALSE(is_joint_type(JointType(7)));
  JointType unchanged = JointType::Universal;
  EXPECT_FALSE(parse_joint_type("ball", &unchanged));
  EXPECT_EQ(unchanged, JointType::Universal);
}

// Two capsules in a row along z; the child's frame is the parent's.
BodyPlan two_links(JointType kind) {
  BodyPlan plan;
  PartPlan root;
  root.length = 0.4;
  root.radius = 0.1;
  root.start = {0, 0, -0.4};
  plan.parts.push_back(root);
  PartPlan child = root;
  child.parent = 0;
  child.depth = 1;
  child.start = {0, 0, 0.1};
  child.joint = kind;
  child.range = {0.6, 0.6};
  plan.parts.push_back(child);
  assign_motor_strength(plan);
  return plan;
}

TEST(JointTable, EachMotorTurnsItsJointAboutTheAxisItsRowNames) {
  for (const JointKind& kind : kJointKinds)
    for (int d = 0; d < kind.dof; ++d) {
      SimConfig cfg;
      cfg.physics = Physics::Servo;  // velocity servos: the joint turns at the commanded rate
      cfg.drag_model = DragModel::Paper;
      cfg.self_collision = false;
      Swimmer s(two_links(kind.type), cfg);
      ASSERT_EQ(s.dof(), kind.dof);
      std::vector<double> omega(size_t(kind.dof), 0.0);
      omega[size_t(d)] = 2.0;
      for (int i = 0; i < 15; ++i) {
        s.set_motor_targets(omega.data());
        ASSERT_TRUE(s.step());
      }
      const std::vector<double> angle = s.joint_angles();
      ASSERT_EQ(angle.size(), size_t(kind.dof));
      // The child's frame in the parent's: a turn about local axis a leaves that column fixed.
      const glm::dmat3 rel = glm::transpose(s.part(0).rotation) * s.part(1).rotation;
      const int a = kind.axis[size_t(d)] == JointAxis::X ? 0 : 1;
      const std::string at = std::string(kind.name) + " dof " + std::to_string(d);
      EXPECT_NEAR(glm::length(rel[a] - glm::dmat3(1.0)[a]), 0.0, 1e-6) << at;
      // About x by θ the y column is (0, cos θ, sin θ); about y the z column is (sin θ, 0, cos θ).
      const double turned = a == 0 ? std::atan2(rel[1][2], rel[1][1]) : std::atan2(rel[2][0], rel[2][2]);
      EXPECT_GT(std::abs(angle[size_t(d)]), 0.2) << at;  // 15 steps at 2 rad/s: 0.3 rad
      EXPECT_NEAR(std::abs(angle[size_t(d)]), std::abs(turned), 1e-6) << at;
      for (int o = 0; o < kind.dof; ++o)
        if (o != d) {
          EXPECT_NEAR(angle[size_t(o)], 0.0, 1e-6) << at << " other " << o;
        }
    }
}

}  // namespace
}  // namespace evo
