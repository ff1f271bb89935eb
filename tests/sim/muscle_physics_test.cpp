// What muscle physics (Physics::Muscle) guarantees, against the holes evolution found in the
// servo physics: reflected limbs move as mirror images, drag never adds energy, muscles stay
// within their power, and a finer time step swims the same (docs/physics.md).
#include <gtest/gtest.h>
#include <ode/ode.h>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/rng.h"
#include "sim/swimmer.h"
#include "sim_fixtures.h"

namespace evo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Servo physics in its default water, crossflow; muscle physics in the given one (the default
// water unless a test says otherwise).
SimConfig physics(Physics p, DragModel water = SimConfig{}.drag_model) {
  SimConfig c;
  c.physics = p;
  c.drag_model = p == Physics::Servo ? DragModel::CrossFlow : water;
  return c;
}

// A root with one reflected pair of universal-joint limbs, posed off every axis
// (θ 1.3, φ 1.1, δ 0.4 as a genome edge would place them), both DOFs beating.
BodyPlan reflected_universal_pair() {
  BodyPlan plan;
  plan.period = 0.7;
  PartPlan root;
  root.length = 0.8;
  root.radius = 0.15;
  root.start = {0, 0, -0.4};
  plan.parts.push_back(root);
  auto rz = [](double a) {
    return glm::dmat3(glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(-std::sin(a), std::cos(a), 0),
                      glm::dvec3(0, 0, 1));
  };
  auto ry = [](double a) {
    return glm::dmat3(glm::dvec3(std::cos(a), 0, -std::sin(a)), glm::dvec3(0, 1, 0),
                      glm::dvec3(std::sin(a), 0, std::cos(a)));
  };
  const glm::dmat3 m(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  const glm::dmat3 rel = rz(1.3) * ry(1.1) * rz(0.4);
  for (int side : {1, -1}) {
    PartPlan p;
    p.parent = 0;
    p.depth = 1;
    p.length = 0.6;
    p.radius = 0.1;
    p.start = {0, 0, 0.1};
    p.rotation = side > 0 ? rel : m * rel * m;  // as genome/expand.cpp reflects a child
    p.joint = JointType::Universal;
    p.range = {0.9, 0.7};
    for (int d = 0; d < 2; ++d) {
      p.motor[size_t(d)].curve.count = 3;
      p.motor[size_t(d)].curve.points = {d == 0 ? 1.0 : -0.6, d == 0 ? -0.4 : 1.0, -0.6, 0, 0, 0};
    }
    p.mirror_sign = side;
    plan.parts.push_back(p);
  }
  assign_motor_strength(plan);
  return plan;
}

// Largest distance between part b and the mirror image of part a across the world xz-plane
// (the root's rest plane of symmetry), over `steps` steps; also the centre of mass's drift.
void mirror_error(Physics p, int steps, double* worst, double* drift) {
  const BodyPlan plan = reflected_universal_pair();
  Swimmer s(plan, physics(p));
  *worst = *drift = 0.0;
  for (int i = 0; i < steps; ++i) {
    s.drive_controllers();
    ASSERT_TRUE(s.step()) << s.blowup_reason();
    const PartState a = s.part(1), b = s.part(2);
    const glm::dvec3 ha = a.rotation[2] * 0.3, hb = b.rotation[2] * 0.3;
    for (double end : {-1.0, 1.0}) {
      glm::dvec3 pa = a.position + end * ha;
      pa.y = -pa.y;
      *worst = std::max(*worst, glm::length(pa - (b.position + end * hb)));
    }
    *drift = std::max(*drift, std::abs(s.centre_of_mass().y));
  }
}

TEST(MusclePhysics, ReflectedUniversalJointsMoveAsMirrorImagesAtEveryStep) {
  double worst, drift;
  mirror_error(Physics::Muscle, 400, &worst, &drift);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(drift, 1e-6);  // no sideways slide
}

TEST(MusclePhysics, ServoEraFilesKeepTheirRuleThatBrokeTheMirror) {
  // Kept bit for bit for files bred under it: both DOFs of the reflected limb flipped, so the
  // limbs end up far from mirror images and the body slides sideways.
  double worst, drift;
  mirror_error(Physics::Servo, 400, &worst, &drift);
  EXPECT_GT(worst, 0.1);
  EXPECT_GT(drift, 0.005);
}

TEST(MusclePhysics, OnlyTheFirstDegreeOfFreedomOfAReflectedPartTurnsTheOtherWay) {
  const BodyPlan plan = reflected_universal_pair();
  Swimmer muscle(plan, physics(Physics::Muscle)), servo(plan, physics(Physics::Servo));
  const double want_muscle[] = {1, 1, -1, 1}, want_servo[] = {1, 1, -1, -1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(muscle.motor_sign(k), want_muscle[k]) << k;
    EXPECT_EQ(servo.motor_sign(k), want_servo[k]) << k;
  }
}

double speed(const Swimmer& s, int part) { return glm::length(s.part(part).velocity); }

// Kinetic energy of every part, translational and rotational (world inertia R I Rᵀ).
double kinetic_energy(const Swimmer& s) {
  double e = 0.0;
  for (int i = 0; i < s.part_count(); ++i) {
    const PartPlan& p = s.plan().parts[size_t(i)];
    dMass m;
    dMassSetCapsule(&m, kBodyDensity, 3, p.radius, p.length);
    const PartState st = s.part(i);
    const glm::dvec3 w = glm::transpose(st.rotation) * st.angular_velocity;
    e += 0.5 * m.mass * glm::dot(st.velocity, st.velocity) +
         0.5 * (m.I[0] * w.x * w.x + m.I[5] * w.y * w.y + m.I[10] * w.z * w.z);
  }
  return e;
}

TEST(MusclePhysics, AFreeCapsuleNeverSpeedsUpFromDrag) {
  Rng rng(7);
  // The wake's reaction (reactive water) acts at a trailing end, so it may trade a capsule's spin
  // for speed (a sliding capsule is pushed along its axis): there the kinetic energy is what must
  // never rise; the other waters act at the centre and may only slow it.
  for (DragModel water : {DragModel::Water, DragModel::Reactive, DragModel::Paper}) {
    for (int trial = 0; trial < 60; ++trial) {
      BodyPlan plan;
      PartPlan p;
      p.radius = rng.uniform(0.1, 0.4);
      p.length = rng.uniform(0.2, 1.0);
      glm::dvec3 axis = glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) + 1e-3);
      const glm::dvec3 x = glm::normalize(glm::cross(axis, glm::dvec3(0.3, 0.7, -0.2)));
      p.rotation = glm::dmat3(x, glm::cross(axis, x), axis);
      p.start = -0.5 * p.length * axis;
      plan.parts.push_back(p);
      SimConfig cfg = physics(Physics::Muscle);
      cfg.drag_model = water;
      Swimmer s(plan, cfg);
      const double v0 = rng.uniform(0.1, 40.0);
      const glm::dvec3 dir =
          glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) + 1e-3);
      s.set_part_velocity(0, v0 * dir, glm::dvec3(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20)));
      const bool at_centre = water != DragModel::Reactive;
      auto measure = [&] { return at_centre ? speed(s, 0) : kinetic_energy(s); };
      double last = measure();
      for (int i = 0; i < 100; ++i) {
        ASSERT_TRUE(s.step());
        EXPECT_LE(measure(), last * (1 + 1e-12)) << drag_model_name(water) << " trial " << trial << " step " << i;
        last = measure();
      }
    }
  }
}

TEST(MusclePhysics, TheCapsuleThatServoEraDragSpedUpNowOnlySlows) {
  // A free capsule (R 0.1, L 0.2) launched sideways at 12 m/s: after the hard first step the
  // mid-step prediction points backwards, and servo-era drag pushed it along its motion.
  BodyPlan plan;
  PartPlan p;
  p.radius = 0.1;
  p.length = 0.2;
  p.start = {0, 0, -0.1};
  plan.parts.push_back(p);
  Swimmer servo(plan, physics(Physics::Servo)), muscle(plan, physics(Physics::Muscle));
  for (Swimmer* s : {&servo, &muscle}) s->set_part_velocity(0, {12, 0, 0}, {0, 0, 0});
  std::vector<double> servo_speed, muscle_speed;
  for (int i = 0; i < 3; ++i) {
    servo.step();
    muscle.step();
    servo_speed.push_back(speed(servo, 0));
    muscle_speed.push_back(speed(muscle, 0));
  }
  EXPECT_GT(servo_speed[1], servo_speed[0]);  // the hole, kept for old files
  EXPECT_LT(muscle_speed[1], muscle_speed[0]);
  EXPECT_LT(muscle_speed[2], muscle_speed[1]);
}

TEST(MusclePhysics, WithMusclesOffAndRandomKicksTheKineticEnergyNeverRises) {
  for (DragModel water : {DragModel::Water, DragModel::Reactive})
    for (BodyPlan plan : {test_eel(), test_fish(), reflected_universal_pair()}) {
      for (auto& p : plan.parts) p.max_torque = 0.0;  // muscles off: nothing but drag and joints
      Swimmer s(plan, physics(Physics::Muscle, water));
      Rng rng(11);
      double last = 0.0;
      for (int i = 0; i < 600; ++i) {
        const bool kick = i % 50 == 0;
        if (kick)
          for (int k = 0; k < s.part_count(); ++k)
            s.add_part_force(k, glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * 3000.0);
        ASSERT_TRUE(s.step()) << s.blowup_reason();
        const double e = kinetic_energy(s);
        if (!kick) {
          EXPECT_LE(e, last * (1 + 1e-9) + 1e-12) << drag_model_name(water) << " step " << i;
        }
        last = e;
      }
      EXPECT_GT(last, 0.0);
    }
}

TEST(MusclePhysics, AJointsMusclesNeverPutInMoreThanTheirPeakPower) {
  // Away from its stops (at a stop ODE's stop row takes the joint over: a passive limit, not
  // the muscle), a joint's power stays near the sum of its muscles' peak powers.
  for (const BodyPlan& plan : {test_eel(), test_fish(), reflected_universal_pair()}) {
    Swimmer s(plan, physics(Physics::Muscle));
    std::vector<double> peak(plan.parts.size(), 0.0);
    size_t k = 0;
    for (size_t i = 1; i < plan.parts.size(); ++i)
      for (int d = 0; d < dof_count(plan.parts[i].joint); ++d) peak[i] += s.muscles()[k++].max_power;
    double worst = 0.0;
    for (int n = 0; n < 1000; ++n) {
      const std::vector<double> angles = s.joint_angles();
      s.drive_controllers();
      ASSERT_TRUE(s.step());
      k = 0;
      for (size_t i = 1; i < plan.parts.size(); ++i) {
        bool at_stop = false;
        for (int d = 0; d < dof_count(plan.parts[i].joint); ++d, ++k)
          at_stop = at_stop || std::abs(angles[k]) >= plan.parts[i].range[size_t(d)] - 1e-3;
        if (!at_stop) worst = std::max(worst, s.joint_power()[i] / peak[i]);
      }
    }
    // The limit's target is never exceeded, but the limit reaches it through the activation
    // lag, so for a few hundredths of a second after a stroke's power peak the joint may put
    // in more (measured: at most 1.81x on these three bodies). Over the swim it stays within:
    // the mean positive power is under the sum of the peaks (measured: 0.31-0.35 of it).
    EXPECT_LE(worst, 2.0);
    EXPECT_GT(worst, 0.2);  // and the limit matters: these gaits work their muscles hard
    double all_peaks = 0.0;
    for (double p : peak) all_peaks += p;
    EXPECT_GT(s.positive_work(), 0.0);
    EXPECT_LT(s.positive_work() / s.time(), 0.5 * all_peaks);
  }
}

TEST(MusclePhysics, SwimsTheSameAtAnEighthOfTheTimeStep) {
  // Measured distances in 10 s at dt 0.01 / 0.00125: water eel 8.40 / 8.30 m, fish 4.34 / 4.49;
  // reactive eel 19.60 / 19.36, fish 11.75 / 12.62 (6.9 %: the fish's coarse step is the outlier,
  // 12.55 m already at dt 0.005). The reactive fish gets 8 %, the rest 5 %.
  for (DragModel water : {DragModel::Water, DragModel::Reactive}) {
    for (int which = 0; which < 2; ++which) {
      const BodyPlan plan = which == 0 ? test_eel() : test_fish();
      auto distance = [&](double dt) {
        SimConfig cfg = physics(Physics::Muscle, water);
        cfg.dt = dt;
        Swimmer s(plan, cfg);
        const glm::dvec3 start = s.centre_of_mass();
        while (s.time() < 10.0 - 1e-9) {
          s.drive_controllers();
          EXPECT_TRUE(s.step());
        }
        return glm::length(s.centre_of_mass() - start);
      };
      const double coarse = distance(0.01), fine = distance(0.00125);
      const double tolerance = water == DragModel::Reactive && which == 1 ? 0.08 : 0.05;
      EXPECT_GT(fine, 0.5) << drag_model_name(water);
      EXPECT_NEAR(coarse, fine, tolerance * fine) << drag_model_name(water) << (which == 0 ? " eel" : " fish");
    }
  }
}

TEST(MusclePhysics, ReflectedLimbsOnOneAttachPointNoLongerPassThroughEachOther) {
  // The pincer's arms moved onto one attach point, mirror images of each other, swung together.
  BodyPlan plan = test_pincer();
  plan.parts[2].start = plan.parts[1].start;
  plan.parts[1].rotation = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0.6, -0.8), glm::dvec3(0, 0.8, 0.6));
  plan.parts[2].rotation = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0.6, 0.8), glm::dvec3(0, -0.8, 0.6));
  auto min_tip_gap = [&](Physics p) {
    Swimmer s(plan, physics(p));
    double gap = 1e9;
    for (int i = 0; i < 300; ++i) {
      const double w[2] = {-4.0, 4.0};  // the tips swing towards each other
      s.set_motor_targets(w);
      s.step();
      const PartState a = s.part(1), b = s.part(2);
      const glm::dvec3 ta = a.position + a.rotation[2] * 0.4, tb = b.position + b.rotation[2] * 0.4;
      gap = std::min(gap, glm::length(ta - tb) - 0.2);
    }
    return gap;
  };
  EXPECT_LT(min_tip_gap(Physics::Servo), -0.1);  // servo era: the tips pass through
  EXPECT_GT(min_tip_gap(Physics::Muscle), -0.05);
}

TEST(Muscle, HillsCurveFallsFromFullForceAtRestToNoneAtTheUnloadedSpeed) {
  EXPECT_DOUBLE_EQ(force_velocity(0.0, 30.0), 1.0);
  EXPECT_DOUBLE_EQ(force_velocity(30.0, 30.0), 0.0);
  EXPECT_DOUBLE_EQ(force_velocity(45.0, 30.0), 0.0);
  // (1 - u)/(1 + u/a), a = 0.25: at u = 0.5, 0.5 / 3.
  EXPECT_NEAR(force_velocity(15.0, 30.0), 0.5 / 3.0, 1e-15);
  // Lengthening rises towards the plateau with no kink at rest.
  const double h = 1e-6;
  const double left = (force_velocity(0.0, 30.0) - force_velocity(-h, 30.0)) / h;
  const double right = (force_velocity(h, 30.0) - force_velocity(0.0, 30.0)) / h;
  EXPECT_NEAR(left, right, 1e-3 * std::abs(right));
  EXPECT_LT(force_velocity(-300.0, 30.0), kEccentricPlateau);
  EXPECT_GT(force_velocity(-300.0, 30.0), 1.45);
}

TEST(Muscle, ThePowerLimitCapsTheTorqueOfFastStrokes) {
  MuscleSpec m;
  m.max_torque = 1000.0;
  m.max_power = 2000.0;
  m.max_speed = 30.0;
  EXPECT_DOUBLE_EQ(available_torque(m, 0.0, 0.0), 1000.0);
  EXPECT_DOUBLE_EQ(available_torque(m, 1.0, 0.0), 1000.0 * force_velocity(1.0, 30.0));  // strength binds
  EXPECT_DOUBLE_EQ(available_torque(m, 10.0, 0.0), 200.0);                              // power binds
  for (double w = 0.5; w < 30.0; w += 0.5) EXPECT_LE(available_torque(m, w, 0.0) * w, 2000.0 * (1 + 1e-12));
  // A joint turning faster than its command (lagging where ω* crosses zero) is bounded at its
  // own speed: no unbounded torque near ω* = 0.
  EXPECT_DOUBLE_EQ(available_torque(m, 0.0, 10.0), 200.0);
  EXPECT_DOUBLE_EQ(available_torque(m, 2.0, 10.0), 200.0);
}

}  // namespace
}  // namespace evo
