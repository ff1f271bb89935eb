// The hinge in ODE (sim/joint.h): one degree of freedom about the child's local x.
#include "sim/ode_joint.h"

namespace evo {

namespace {

dJointID create(dWorldID world, dBodyID parent, dBodyID child, const PartPlan& p) {
  const glm::dvec3 ax = p.rotation[0];
  dJointID j = dJointCreateHinge(world, nullptr);
  dJointAttach(j, parent, child);
  dJointSetHingeAnchor(j, p.start.x, p.start.y, p.start.z);
  dJointSetHingeAxis(j, ax.x, ax.y, ax.z);
  dJointSetHingeParam(j, dParamLoStop, -p.range[0]);
  dJointSetHingeParam(j, dParamHiStop, p.range[0]);
  dJointSetHingeParam(j, dParamFMax, p.max_torque);
  dJointSetHingeParam(j, dParamVel, 0.0);
  dJointSetHingeParam(j, dParamStopERP, kStopErp);
  dJointSetHingeParam(j, dParamFudgeFactor, kStopFudge);
  return j;
}

void set_motor_speed(dJointID j, const double* omega) { dJointSetHingeParam(j, dParamVel, omega[0]); }
void set_motor_torque(dJointID j, const double* torque) { dJointSetHingeParam(j, dParamFMax, torque[0]); }
void angles(dJointID j, double* out) { out[0] = dJointGetHingeAngle(j); }
void rates(dJointID j, double* out) { out[0] = dJointGetHingeAngleRate(j); }

}  // namespace

const OdeJoint kHingeOdeJoint = {create, set_motor_speed, set_motor_torque, angles, rates};

}  // namespace evo
