// The universal joint in ODE (sim/joint.h): two degrees of freedom, about the child's local x
// (ODE's axis 1) and its local y (axis 2).
#include "sim/ode_joint.h"

namespace evo {

namespace {

dJointID create(dWorldID world, dBodyID parent, dBodyID child, const PartPlan& p) {
  const glm::dvec3 ax = p.rotation[0], ay = p.rotation[1];
  dJointID j = dJointCreateUniversal(world, nullptr);
  dJointAttach(j, parent, child);
  dJointSetUniversalAnchor(j, p.start.x, p.start.y, p.start.z);
  dJointSetUniversalAxis1(j, ax.x, ax.y, ax.z);
  dJointSetUniversalAxis2(j, ay.x, ay.y, ay.z);
  dJointSetUniversalParam(j, dParamLoStop, -p.range[0]);
  dJointSetUniversalParam(j, dParamHiStop, p.range[0]);
  dJointSetUniversalParam(j, dParamLoStop2, -p.range[1]);
  dJointSetUniversalParam(j, dParamHiStop2, p.range[1]);
  dJointSetUniversalParam(j, dParamFMax, p.max_torque);
  dJointSetUniversalParam(j, dParamFMax2, p.max_torque);
  dJointSetUniversalParam(j, dParamVel, 0.0);
  dJointSetUniversalParam(j, dParamVel2, 0.0);
  dJointSetUniversalParam(j, dParamStopERP, kStopErp);
  dJointSetUniversalParam(j, dParamStopERP2, kStopErp);
  dJointSetUniversalParam(j, dParamFudgeFactor, kStopFudge);
  dJointSetUniversalParam(j, dParamFudgeFactor2, kStopFudge);
  return j;
}

void set_motor_speed(dJointID j, const double* omega) {
  dJointSetUniversalParam(j, dParamVel, omega[0]);
  dJointSetUniversalParam(j, dParamVel2, omega[1]);
}

void set_motor_torque(dJointID j, const double* torque) {
  dJointSetUniversalParam(j, dParamFMax, torque[0]);
  dJointSetUniversalParam(j, dParamFMax2, torque[1]);
}

void angles(dJointID j, double* out) {
  out[0] = dJointGetUniversalAngle1(j);
  out[1] = dJointGetUniversalAngle2(j);
}

void rates(dJointID j, double* out) {
  out[0] = dJointGetUniversalAngle1Rate(j);
  out[1] = dJointGetUniversalAngle2Rate(j);
}

}  // namespace

const OdeJoint kUniversalOdeJoint = {create, set_motor_speed, set_motor_torque, angles, rates};

}  // namespace evo
