#include "sim/swimmer.h"

#include <ode/ode.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "sim/drag.h"
#include "sim/ode_context.h"
#include "sim/ode_joint.h"
#include "sim/water.h"

namespace evo {

namespace {
constexpr double kPi = 3.14159265358979323846;

glm::dvec3 to_glm(const dReal* v) { return {v[0], v[1], v[2]}; }

glm::dmat3 to_glm_rotation(const dReal* r) {
  // ODE's dMatrix3 is row-major 3x4; glm is column-major.
  glm::dmat3 m;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) m[col][row] = r[row * 4 + col];
  return m;
}

void to_ode_rotation(const glm::dmat3& m, dMatrix3 r) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) r[row * 4 + col] = m[col][row];
    r[row * 4 + 3] = 0.0;
  }
}

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

struct Swimmer::Ode {
  dWorldID world = nullptr;
  dJointGroupID contacts = nullptr;
  // Without its own threading implementation a world uses ODE's one global self-threaded
  // implementation, whose job lists have no locks: worlds stepped at once on several
  // threads corrupt it (crashes in dWorldStep/dWorldDestroy). One per world avoids that.
  dThreadingImplementationID threading = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<dJointID> joints;          // joints[i] connects part i to its parent; joints[0] unused
  std::vector<const JointKind*> kinds;   // kinds[i]: joints[i]'s row (sim/joint.h), read every step
  std::vector<dJointFeedback> feedback;  // muscle physics: the forces each joint applied
  ~Ode() {
    if (contacts) dJointGroupDestroy(contacts);
    if (world) dWorldDestroy(world);  // destroys bodies and joints too
    if (threading) dThreadingFreeImplementation(threading);
  }
};

Swimmer::Swimmer(const BodyPlan& plan, const SimConfig& config)
    : plan_(plan), config_(config), water_(&water_model(config.drag_model)), ode_(std::make_unique<Ode>()) {
  ensure_ode_thread();
  Ode& o = *ode_;
  o.world = dWorldCreate();
  o.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(o.world, dThreadingImplementationGetFunctions(o.threading), o.threading);
  dWorldSetGravity(o.world, 0, 0, 0);  // neutral buoyancy: weight and buoyancy cancel
  dWorldSetQuickStepNumIterations(o.world, config_.quick_iterations);
  // ODE's auto-disable would freeze a creature that pauses between strokes.
  dWorldSetAutoDisableFlag(o.world, 0);
  o.contacts = dJointGroupCreate(0);

  const auto& parts = plan_.parts;
  o.bodies.resize(parts.size());
  o.joints.assign(parts.size(), nullptr);
  o.kinds.assign(parts.size(), nullptr);
  masses_.resize(parts.size());
  inertia_.resize(parts.size());
  last_velocity_.assign(parts.size(), glm::dvec3(0.0));
  last_spin_.assign(parts.size(), glm::dvec3(0.0));
  shapes_.resize(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) shapes_[i] = CapsuleShape{parts[i].radius, parts[i].length};
  if (water_->covered_ends) {
    const auto open = open_end_fractions(plan_);
    for (size_t i = 0; i < parts.size(); ++i) {
      shapes_[i].start_open = open[i][0];
      shapes_[i].end_open = open[i][1];
    }
  }
  torque_coefficients_.resize(parts.size());
  for (size_t i = 0; i < parts.size(); ++i)
    torque_coefficients_[i] = water_->torque_coefficients(shapes_[i], config_.water_density);
  const bool muscles = config_.physics == Physics::Muscle;
  for (size_t i = 0; i < parts.size(); ++i) {
    const PartPlan& p = parts[i];
    dBodyID b = dBodyCreate(o.world);
    dMass m;
    dMassSetCapsule(&m, kBodyDensity, 3, p.radius, p.length);  // axis z, caps included
    dBodySetMass(b, &m);
    const glm::dvec3 c = p.centre();
    dBodySetPosition(b, c.x, c.y, c.z);
    dMatrix3 r;
    to_ode_rotation(p.rotation, r);
    dBodySetRotation(b, r);
    o.bodies[i] = b;
    masses_[i] = m.mass;
    inertia_[i] = glm::dvec3(m.I[0], m.I[5], m.I[10]);
    total_mass_ += m.mass;
  }
  for (size_t i = 1; i < parts.size(); ++i) {
    const PartPlan& p = parts[i];
    const JointKind& kind = joint_kind(p.joint);
    o.kinds[i] = &kind;
    o.joints[i] = kind.ode->create(o.world, o.bodies[size_t(p.parent)], o.bodies[i], p);
    dof_ += kind.dof;
  }
  targets_.resize(size_t(dof_));
  command_.assign(size_t(dof_), 0.0);
  activation_.assign(size_t(dof_), 0.0);
  // A reflection reverses turns about x and keeps those about y (motor_sign in swimmer.h).
  for (size_t i = 1; i < parts.size(); ++i) {
    const JointKind& kind = joint_kind(parts[i].joint);
    for (int d = 0; d < kind.dof; ++d)
      motor_sign_.push_back(kind.axis[size_t(d)] == JointAxis::X || !muscles ? parts[i].mirror_sign : 1.0);
  }
  if (muscles) {
    make_muscles();
    o.feedback.resize(parts.size());
    joint_power_.assign(parts.size(), 0.0);
    for (size_t i = 1; i < parts.size(); ++i) dJointSetFeedback(o.joints[i], &o.feedback[i]);
  }
  if (config_.self_collision) make_contact_pairs();
}

void Swimmer::make_muscles() {
  // Power: kMusclePower per kilogram of the lighter side of the joint (the child's subtree or
  // the rest of the body), which is what the muscle swings; a thin tail on a heavy torso gets a
  // tail's power, whichever part is the root.
  const auto& parts = plan_.parts;
  std::vector<double> subtree(masses_);
  for (size_t i = parts.size(); i-- > 1;) subtree[size_t(parts[i].parent)] += subtree[i];
  for (size_t i = 1; i < parts.size(); ++i) {
    const PartPlan& p = parts[i];
    const double lighter = std::min(subtree[i], total_mass_ - subtree[i]);
    for (int d = 0; d < dof_count(p.joint); ++d) {
      MuscleSpec m;
      m.max_torque = p.max_torque;
      m.max_power = kMusclePower * lighter;
      m.max_speed = kUnloadedSpeedRatio * config_.max_joint_speed;
      muscles_.push_back(m);
    }
  }
}

void Swimmer::make_contact_pairs() {
  // Parent and child overlap at their joint by construction: never a pair. Under servo
  // physics pairs that touch in the rest pose (siblings on one attach point, every reflected
  // pair) were left out too, so reflected limbs passed through each other. Under muscle
  // physics such a pair collides with the stretch of each axis that lies beyond the rest
  // contact by the two radii (beyond their shared joint), no closer than those stretches were
  // at rest, so the first step kicks nothing apart.
  const auto& parts = plan_.parts;
  const bool muscles = config_.physics == Physics::Muscle;
  for (size_t i = 0; i < parts.size(); ++i)
    for (size_t j = i + 1; j < parts.size(); ++j) {
      if (parts[j].parent == int(i) || parts[i].parent == int(j)) continue;
      const PartPlan& pa = parts[i];
      const PartPlan& pb = parts[j];
      glm::dvec3 ca, cb;
      const double d = segment_distance(pa.start, pa.end(), pb.start, pb.end(), &ca, &cb);
      ContactPair pair;
      pair.a = int(i);
      pair.b = int(j);
      pair.reach = pa.radius + pb.radius;
      if (d >= pair.reach) {
        contact_pairs_.push_back(pair);
        continue;
      }
      if (!muscles) continue;
      // Keep the stretch of each axis farther than the two radii from the rest contact, on the
      // side of the longer remainder; a contact mid-axis (a crossing) leaves nothing to keep.
      auto beyond = [&](const PartPlan& p, const glm::dvec3& c, double* lo, double* hi) {
        const double at = glm::dot(c - p.start, p.axis()), gap = pair.reach;
        if (at + gap < p.length && at <= 0.5 * p.length) {
          *lo = (at + gap) / p.length;
          *hi = 1.0;
          return true;
        }
        if (at - gap > 0.0 && at > 0.5 * p.length) {
          *lo = 0.0;
          *hi = (at - gap) / p.length;
          return true;
        }
        return false;
      };
      if (!beyond(pa, ca, &pair.a_lo, &pair.a_hi) || !beyond(pb, cb, &pair.b_lo, &pair.b_hi)) continue;
      const auto at = [](const PartPlan& p, double s) { return p.start + p.axis() * (s * p.length); };
      const double rest = segment_distance(at(pa, pair.a_lo), at(pa, pair.a_hi), at(pb, pair.b_lo), at(pb, pair.b_hi),
                                           nullptr, nullptr);
      pair.reach = std::min(pair.reach, rest);
      if (pair.reach > 1e-6) contact_pairs_.push_back(pair);
    }
}

Swimmer::~Swimmer() = default;

void Swimmer::set_motor_targets(const double* omega) {
  const double limit = config_.max_joint_speed;
  auto clip = [limit](double w) { return std::clamp(w, -limit, limit); };
  if (config_.physics == Physics::Muscle) {
    for (int k = 0; k < dof_; ++k) command_[size_t(k)] = clip(omega[k]);
    return;
  }
  int k = 0;
  for (size_t i = 1; i < plan_.parts.size(); ++i) {
    const JointKind& kind = *ode_->kinds[i];
    double speed[kMaxJointDof];
    for (int d = 0; d < kind.dof; ++d) speed[d] = clip(omega[k++]);
    kind.ode->set_motor_speed(ode_->joints[i], speed);
  }
}

void Swimmer::drive_controllers() { drive_controllers(nullptr, nullptr); }

void Swimmer::drive_controllers(const double* scale, const double* bend) {
  double* out = targets_.data();
  const double s = time_ / plan_.period;
  const double rate = 2.0 * kPi / plan_.period;
  int k = 0;
  for (size_t i = 1; i < plan_.parts.size(); ++i) {
    const PartPlan& p = plan_.parts[i];
    const int n = ode_->kinds[i]->dof;
    for (int d = 0; d < n; ++d, ++k) {
      const double phase = plan_.phase_offsets ? p.motor[d].phase : 0.0;
      out[k] = motor_sign_[size_t(k)] * p.range[d] * rate * controller_value(p.motor[d].curve, s + phase);
      if (scale) out[k] *= scale[k];
      if (bend) out[k] += p.range[d] * rate * bend[k];
    }
  }
  set_motor_targets(out);
}

void Swimmer::apply_muscles() {
  // Each DOF's velocity motor drives towards the command with at most the muscle's available
  // torque, which ODE's solver keeps |τ| within (sim/muscle.h), reached through the
  // activation lag. Hill's curve is read at the commanded speed |ω*|: at the joint's own speed
  // it would be an explicit, very stiff damping (dτ/dω ~ 5 τ0/ω_max) swinging between full and
  // no torque from step to step. The power limit is read at the faster of |ω*| and the joint's
  // speed: at |ω*| alone it grows without bound where ω* crosses zero, and a lagging joint got
  // a braking impulse there that the step size decided. docs/physics.md, Muscles.
  const double keep = std::exp(-config_.dt / kActivationTime);
  size_t k = 0;
  auto limit = [&](size_t dof, double rate) {
    const double target = available_torque(muscles_[dof], std::abs(command_[dof]), std::abs(rate));
    activation_[dof] = steps_ == 0 ? target : target + (activation_[dof] - target) * keep;
    return activation_[dof];
  };
  for (size_t i = 1; i < plan_.parts.size(); ++i) {
    const dJointID j = ode_->joints[i];
    const JointKind& kind = *ode_->kinds[i];
    double rate[kMaxJointDof], torque[kMaxJointDof];
    kind.ode->rates(j, rate);
    for (int d = 0; d < kind.dof; ++d) torque[d] = limit(k + size_t(d), rate[d]);
    kind.ode->set_motor_speed(j, &command_[k]);
    kind.ode->set_motor_torque(j, torque);
    k += size_t(kind.dof);
  }
}

void Swimmer::add_muscle_work() {
  // A joint's constraint forces do no work on the pair it joins (they only keep the anchor
  // together and the twist locked), so the power of everything the joint applied to its two
  // bodies, F·v + T·ω over both, is its muscles' power; positive parts add up, per joint.
  double work = 0.0;
  for (size_t i = 1; i < plan_.parts.size(); ++i) {
    const dJointFeedback& f = ode_->feedback[i];
    const dBodyID a = ode_->bodies[size_t(plan_.parts[i].parent)], b = ode_->bodies[i];
    const dReal *va = dBodyGetLinearVel(a), *wa = dBodyGetAngularVel(a), *vb = dBodyGetLinearVel(b),
                *wb = dBodyGetAngularVel(b);
    double power = 0.0;
    for (int c = 0; c < 3; ++c) power += f.f1[c] * va[c] + f.t1[c] * wa[c] + f.f2[c] * vb[c] + f.t2[c] * wb[c];
    joint_power_[i] = power;
    work += std::max(0.0, power);
  }
  positive_work_ += work * config_.dt;
}

// Drag is explicit, but evaluated at the middle of the step rather than at its start.
// ODE's stepper is semi-implicit Euler: the bodies move at v_{n+1} throughout the step, so a
// force from v_n lags the motion by a whole step. For a limb beating at a 0.3 s period that
// lag (12 degrees of phase at dt = 0.01) shifted where the large stroke forces point, and the
// small net thrust left over from them depended on dt: the old bundled darter swam 0.78 m/s at
// dt = 0.01, 0.51 at 0.0025 and 0.38 at 0.000625, and evolution selected for that error. The
// velocity at mid-step is predicted from the last two steps (second order, as Adams-Bashforth):
//   v_{n+1/2} = v_n + (v_n - v_{n-1}) / 2,
// which made the same darter swim 0.400 / 0.383 / 0.386 / 0.386 m/s at dt = 0.01 / 0.005 /
// 0.0025 / 0.00125 (tests/evolve TimeStep). The prediction restarts (v_{n-1} = v_n) on the
// first step and after velocities are set from outside.
// A cap keeps the explicit force from flinging a body backwards: drag may at most stop a
// body within one step (|F| dt <= m|v_n|, |T_i| dt <= I_i|ω_i|). It is inactive in resolved
// motion. (A smooth "stable" scaling, F / (1 + c|v|dt), was tried before and dropped:
// evolution turned its weakening of fast strokes into thrust that vanished as dt -> 0.)
void Swimmer::apply_drag(bool restart) {
  const double rho = config_.water_density;
  const double dt = config_.dt;
  const bool guard = config_.physics == Physics::Muscle;
  if (water_->wake) {
    axes_.resize(plan_.parts.size());
    for (size_t j = 0; j < plan_.parts.size(); ++j) {
      const glm::dvec3 centre = to_glm(dBodyGetPosition(ode_->bodies[j]));
      const glm::dvec3 half = to_glm_rotation(dBodyGetRotation(ode_->bodies[j]))[2] * (0.5 * shapes_[j].length);
      axes_[j] = {centre - half, centre + half};
    }
  }
  for (size_t i = 0; i < plan_.parts.size(); ++i) {
    dBodyID b = ode_->bodies[i];
    const CapsuleShape& shape = shapes_[i];
    const glm::dmat3 rot = to_glm_rotation(dBodyGetRotation(b));
    // Flow velocity on a capsule is minus its centre-of-mass velocity (Shim & Kim §5).
    const glm::dvec3 v = to_glm(dBodyGetLinearVel(b));
    const glm::dvec3 w = to_glm(dBodyGetAngularVel(b));
    if (restart) {
      last_velocity_[i] = v;
      last_spin_[i] = w;
    }
    const glm::dvec3 v_mid = v + 0.5 * (v - last_velocity_[i]);
    const glm::dvec3 w_mid = w + 0.5 * (w - last_spin_[i]);
    last_velocity_[i] = v;
    last_spin_[i] = w;
    glm::dvec3 f = water_->drag_force(shape, rot[2], v_mid, rho);
    const glm::dvec3 w_local = glm::transpose(rot) * w;
    const glm::dvec3 w_mid_local = glm::transpose(rot) * w_mid;
    glm::dvec3 t = drag_torque_local(torque_coefficients_[i], w_mid_local);
    if (guard) {
      f = dissipative_force(f, v, masses_[i], dt);
      for (int a = 0; a < 3; ++a) t[a] = dissipative_torque(t[a], w_local[a], inertia_[i][a], dt);
    } else {  // servo physics: a cap on the size only (it could push along v: docs/physics.md)
      const double fmag = glm::length(f), stop = masses_[i] * glm::length(v) / dt;
      if (fmag > stop) f *= stop / fmag;
      for (int a = 0; a < 3; ++a) {
        const double stop_t = inertia_[i][a] * std::abs(w_local[a]) / dt;
        if (std::abs(t[a]) > stop_t) t[a] = std::copysign(stop_t, t[a]);
      }
    }
    dBodyAddForce(b, f.x, f.y, f.z);
    dBodyAddRelTorque(b, t.x, t.y, t.z);
    if (water_->wake) apply_wake(i, rot, v_mid, w_mid, v, w);
  }
}

// The wake's reaction at each open end that trails (wake_force, sim/drag.h), applied at the end
// of the capsule's cylinder, where its full section ends and the water leaves it. Like the drag
// it is computed from the predicted mid-step velocities and guarded so that it can only slow
// the end's point at its current velocity (dissipative_share on the point's velocity change,
// linear and turning parts together), so it never adds energy whatever the step.
void Swimmer::apply_wake(size_t i, const glm::dmat3& rot, const glm::dvec3& v_mid, const glm::dvec3& w_mid,
                         const glm::dvec3& v, const glm::dvec3& w) {
  dBodyID b = ode_->bodies[i];
  const CapsuleShape& shape = shapes_[i];
  const double open[2] = {shape.start_open, shape.end_open};
  for (int e = 0; e < 2; ++e) {
    const glm::dvec3 outward = e == 0 ? -rot[2] : rot[2];
    const glm::dvec3 arm = outward * (0.5 * shape.length);
    const glm::dvec3 v_end = v_mid + glm::cross(w_mid, arm);
    if (!(glm::dot(v_end, outward) < 0.0)) continue;  // a leading end sheds nothing (wake_force)
    // The end sheds only the share of its section that meets the water now: the rest-pose
    // share at its joint, and no more than what every other part leaves uncovered.
    const glm::dvec3 at = axes_[i][size_t(e)];
    double share = open[e];
    for (size_t j = 0; j < plan_.parts.size() && share > 0.0; ++j)
      if (j != i)
        share = std::min(share, uncovered_share(at, shape.radius, axes_[j][0], axes_[j][1], shapes_[j].radius));
    const double m = wake_added_mass(shape, share, config_.water_density);
    glm::dvec3 f = wake_force(m, outward, v_end);
    if (f == glm::dvec3(0.0)) continue;
    // The point's velocity change from f alone over the step: f/m plus (I⁻¹ (arm × f)) × arm,
    // with I diagonal in the capsule's frame.
    const glm::dvec3 torque_local = glm::transpose(rot) * glm::cross(arm, f);
    const glm::dvec3 spin_local = torque_local / inertia_[i];
    const glm::dvec3 dv = (f / masses_[i] + glm::cross(rot * spin_local, arm)) * config_.dt;
    f *= dissipative_share(dv, v + glm::cross(w, arm));
    dBodyAddForceAtPos(b, f.x, f.y, f.z, at.x, at.y, at.z);
  }
}

void Swimmer::collide() {
  dJointGroupEmpty(ode_->contacts);
  for (const ContactPair& pair : contact_pairs_) {
    const int i = pair.a, j = pair.b;
    const PartState a = part(i), b = part(j);
    const PartPlan& pa = plan_.parts[size_t(i)];
    const PartPlan& pb = plan_.parts[size_t(j)];
    const glm::dvec3 ha = a.rotation[2] * (0.5 * pa.length), hb = b.rotation[2] * (0.5 * pb.length);
    glm::dvec3 ca, cb;
    // Share s of an axis sits at position + (2s - 1) × half-axis (exactly ∓ half-axis at 0, 1).
    const double d = segment_distance(
        a.position + (2.0 * pair.a_lo - 1.0) * ha, a.position + (2.0 * pair.a_hi - 1.0) * ha,
        b.position + (2.0 * pair.b_lo - 1.0) * hb, b.position + (2.0 * pair.b_hi - 1.0) * hb, &ca, &cb);
    const double depth = pair.reach - d;
    if (depth <= 0.0 || d < 1e-9) continue;
    const glm::dvec3 n = (ca - cb) / d;  // from b towards a, as ODE wants for body1 = a
    dContact c{};
    c.surface.mode = dContactSoftERP | dContactSoftCFM;
    c.surface.mu = 0.0;  // wet skin: no friction, contacts only keep parts apart
    if (config_.physics == Physics::Muscle) {
      // Inelastic and without push-out: the contact only stops the two capsules approaching.
      // Contacts are found at each step's start, so a fast limb is already inside its twin when
      // one is made, and any push-out (ODE's ERP) turns that depth, which no force paid for,
      // into speed: evolution bred reflected limbs that clapped against it and swam 0.443 BL/s
      // at dt 0.01 and 0.011 at dt/8, with a fixed ERP 0.2 and also with a spring-damper ERP
      // and CFM chosen for the step. Overlap left over is harmless: limbs part by their own
      // strokes, and the pair's contact ends once they do.
      c.surface.soft_erp = 0.0;
      c.surface.soft_cfm = 1e-6;
    } else {
      c.surface.soft_erp = 0.2;
      c.surface.soft_cfm = 1e-4;
    }
    const glm::dvec3 pos = 0.5 * (ca + cb);
    c.geom.pos[0] = pos.x;
    c.geom.pos[1] = pos.y;
    c.geom.pos[2] = pos.z;
    c.geom.normal[0] = n.x;
    c.geom.normal[1] = n.y;
    c.geom.normal[2] = n.z;
    c.geom.depth = depth;
    dJointID cj = dJointCreateContact(ode_->world, ode_->contacts, &c);
    dJointAttach(cj, ode_->bodies[size_t(i)], ode_->bodies[size_t(j)]);
  }
}

void Swimmer::check_blowup() {
  for (size_t i = 0; i < plan_.parts.size(); ++i) {
    const PartState s = part(int(i));
    if (!finite3(s.position) || !finite3(s.velocity) || !finite3(s.angular_velocity) || !finite3(s.rotation[0]) ||
        !finite3(s.rotation[2])) {
      blowup_reason_ = "non-finite state of part " + std::to_string(i);
    } else if (glm::length(s.velocity) > config_.max_speed) {
      blowup_reason_ = "part " + std::to_string(i) + " faster than " + std::to_string(config_.max_speed) + " m/s";
    } else if (glm::length(s.angular_velocity) > config_.max_spin) {
      blowup_reason_ =
          "part " + std::to_string(i) + " spins faster than " + std::to_string(config_.max_spin) + " rad/s";
    } else if (glm::length(s.position) > config_.max_distance) {
      blowup_reason_ = "part " + std::to_string(i) + " is beyond " + std::to_string(config_.max_distance) + " m";
    } else if (i > 0) {
      // The joint anchor seen from both bodies must coincide.
      const PartPlan& p = plan_.parts[i];
      const PartState parent = part(p.parent);
      const PartPlan& pp = plan_.parts[size_t(p.parent)];
      // Anchor in the child's frame is its start; in the parent's frame it is the rest offset.
      const glm::dvec3 child_anchor = s.position - s.rotation[2] * (0.5 * p.length);
      const glm::dvec3 rest_offset = glm::transpose(pp.rotation) * (p.start - pp.centre());
      const glm::dvec3 parent_anchor = parent.position + parent.rotation * rest_offset;
      if (glm::length(child_anchor - parent_anchor) > config_.max_joint_separation)
        blowup_reason_ = "joint " + std::to_string(i) + " came apart";
    }
    if (!blowup_reason_.empty()) {
      blown_up_ = true;
      return;
    }
  }
}

bool Swimmer::step() {
  if (blown_up_) return false;
  // State set from outside (tests, the GUI) is checked before ODE sees it: ODE asserts on
  // a non-finite quaternion instead of returning.
  const bool restart = steps_ == 0 || external_change_;
  if (restart) {
    check_blowup();
    external_change_ = false;
    if (blown_up_) return false;
  }
  apply_drag(restart);
  if (config_.physics == Physics::Muscle) apply_muscles();
  if (!contact_pairs_.empty()) collide();
  try {
    if (config_.stepper == Stepper::Step) dWorldStep(ode_->world, config_.dt);
    else dWorldQuickStep(ode_->world, config_.dt);
  } catch (const OdeFailure& f) {
    blown_up_ = true;
    blowup_reason_ = f.message;
    return false;
  }
  time_ += config_.dt;
  ++steps_;
  if (config_.physics == Physics::Muscle) add_muscle_work();
  check_blowup();
  return !blown_up_;
}

PartState Swimmer::part(int i) const {
  dBodyID b = ode_->bodies[size_t(i)];
  PartState s;
  s.position = to_glm(dBodyGetPosition(b));
  s.rotation = to_glm_rotation(dBodyGetRotation(b));
  s.velocity = to_glm(dBodyGetLinearVel(b));
  s.angular_velocity = to_glm(dBodyGetAngularVel(b));
  return s;
}

glm::dvec3 Swimmer::centre_of_mass() const {
  glm::dvec3 c(0.0);
  for (size_t i = 0; i < ode_->bodies.size(); ++i) c += masses_[i] * to_glm(dBodyGetPosition(ode_->bodies[i]));
  return c / total_mass_;
}

glm::dvec3 Swimmer::centre_of_mass_velocity() const {
  glm::dvec3 v(0.0);
  for (size_t i = 0; i < ode_->bodies.size(); ++i) v += masses_[i] * to_glm(dBodyGetLinearVel(ode_->bodies[i]));
  return v / total_mass_;
}

std::vector<double> Swimmer::joint_angles() const {
  std::vector<double> a;
  a.reserve(size_t(dof_));
  for (size_t i = 1; i < plan_.parts.size(); ++i) {
    const JointKind& kind = *ode_->kinds[i];
    double angle[kMaxJointDof];
    kind.ode->angles(ode_->joints[i], angle);
    a.insert(a.end(), angle, angle + kind.dof);
  }
  return a;
}

void Swimmer::set_part_velocity(int i, const glm::dvec3& v, const glm::dvec3& w) {
  dBodyID b = ode_->bodies[size_t(i)];
  dBodySetLinearVel(b, v.x, v.y, v.z);
  dBodySetAngularVel(b, w.x, w.y, w.z);
  external_change_ = true;
}

void Swimmer::add_part_force(int i, const glm::dvec3& f) { dBodyAddForce(ode_->bodies[size_t(i)], f.x, f.y, f.z); }

}  // namespace evo
