#pragma once
// How a joint kind (sim/joint.h) lives in ODE: the functions each sim/joint_<kind>.cpp defines,
// called by the Swimmer through JointKind::ode. Every per-degree-of-freedom array is in the
// kind's order (JointKind::axis) and holds JointKind::dof values. Inside sim/ only: it includes
// ODE.
#include <ode/ode.h>

#include "sim/body_plan.h"
#include "sim/joint.h"

namespace evo {

// Joint stops correct half their overshoot each step (ODE's default 0.2 lets a strong motor
// push a few hundredths of a radian past the stop).
inline constexpr double kStopErp = 0.5;
// ODE's documented "jumping" at a stop: when a motor drives a joint away from the stop it
// rests on, too much force is applied for one step. With the strength rule's large torques
// on light limbs that kick blew up 8% of random genomes (tests/genome property test); 0.1
// brings it to 0.1% and leaves the fish's swim unchanged.
inline constexpr double kStopFudge = 0.1;

struct OdeJoint {
  // The joint from `parent` to `child`, part p's, anchored at p.start in the rest pose, its axes
  // the child's (JointKind::axis), its stops at ±p.range, each motor's torque cap p.max_torque
  // and target velocity 0.
  dJointID (*create)(dWorldID world, dBodyID parent, dBodyID child, const PartPlan& p);
  // Each motor's target angular velocity, rad/s.
  void (*set_motor_speed)(dJointID j, const double* omega);
  // Each motor's torque cap, N·m (servo physics sets it once, muscle physics every step).
  void (*set_motor_torque)(dJointID j, const double* torque);
  void (*angles)(dJointID j, double* out);  // rad
  void (*rates)(dJointID j, double* out);   // rad/s
};

}  // namespace evo
