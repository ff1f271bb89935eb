// The water world: drag integrated by ODE against closed-form motion, joints and motors,
// blow-up reports, self-collision, determinism.
#include "sim/swimmer.h"

#include <gtest/gtest.h>
#include <ode/ode.h>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

#include "sim/drag.h"
#include "sim/ode_context.h"
#include "sim_fixtures.h"

namespace evo {
namespace {

constexpr double kPi = 3.14159265358979323846;

BodyPlan single_capsule(double radius, double length) {
  BodyPlan plan;
  PartPlan p;
  p.radius = radius;
  p.length = length;
  p.start = glm::dvec3(0, 0, -length / 2);
  plan.parts.push_back(p);
  return plan;
}

TEST(Swimmer, OdeIsDoublePrecision) { EXPECT_NE(std::strstr(ode_configuration(), "ODE_double_precision"), nullptr); }

// A constant push F reaches the speed where drag balances it: ρ A v² = F.
double terminal_speed(const glm::dvec3& push, DragModel model) {
  BodyPlan plan = single_capsule(0.1, 0.4);
  SimConfig cfg;
  cfg.drag_model = model;
  Swimmer s(plan, cfg);
  for (int i = 0; i < 2000; ++i) {
    s.add_part_force(0, push);
    s.step();
  }
  return glm::length(s.part(0).velocity);
}

TEST(Swimmer, TerminalVelocityAlongAndAcrossTheAxis) {
  const double F = 10.0, R = 0.1, L = 0.4;
  const double nose_and_skin = kNosePressure * kPi * R * R + kSkinFriction * (2 * kPi * R * L + 4 * kPi * R * R);
  for (DragModel m : {DragModel::Paper, DragModel::CrossFlow, DragModel::OpenEnds}) {
    const double along = terminal_speed({0, 0, F}, m);
    const double across = terminal_speed({F, 0, 0}, m);
    const double axial_area = m == DragModel::OpenEnds ? nose_and_skin : kPi * R * R;
    EXPECT_NEAR(along, std::sqrt(F / (kWaterDensity * axial_area)), 1e-6);
    EXPECT_NEAR(across, std::sqrt(F / (kWaterDensity * (2 * R * L + kPi * R * R))), 1e-6);
  }
}

TEST(Swimmer, StiffDragStopsButNeverReversesInOneStep) {
  // A small capsule at 40 m/s: its explicit drag impulse would be c|v|dt = 75 times its
  // momentum and fling it backwards; the cap stops it instead.
  const double R = 0.1, L = 0.2;
  for (Physics physics : {Physics::Servo, Physics::Muscle}) {
    SimConfig cfg;
    cfg.physics = physics;
    cfg.drag_model = physics == Physics::Servo ? DragModel::CrossFlow : DragModel::Water;
    Swimmer s(single_capsule(R, L), cfg);
    s.set_part_velocity(0, {40.0, 0, 0}, {0, 0, 0});
    s.step();
    EXPECT_NEAR(s.part(0).velocity.x, 0.0, 1e-9);
    // In resolved motion the cap is inactive: one step at 0.5 m/s loses exactly ρA v² dt / m,
    // A the side-on area of the model (a lone capsule's ends are both open).
    Swimmer slow(single_capsule(R, L), cfg);
    slow.set_part_velocity(0, {0.5, 0, 0}, {0, 0, 0});
    slow.step();
    const double area =
        physics == Physics::Servo ? 2 * R * L + kPi * R * R : kSideOnCylinder * 2 * R * L + kSideOnSphere * kPi * R * R;
    const double loss = kWaterDensity * area * 0.25 * 0.01 / capsule_mass(R, L);
    EXPECT_NEAR(slow.part(0).velocity.x, 0.5 - loss, 1e-12);
  }
}

// Spin about a principal axis decays as I ω' = -k ω², so ω(t) = ω0 / (1 + k ω0 t / I).
TEST(Swimmer, SpinDecaysAsTheQuadraticDragLawOnEachAxis) {
  const double R = 0.15, L = 0.6;
  dMass mass;
  dMassSetCapsule(&mass, kBodyDensity, 3, R, L);
  const glm::dvec3 inertia(mass.I[0], mass.I[5], mass.I[10]);
  const glm::dvec3 k = drag_torque_coefficients_water({R, L}, kWaterDensity);  // the default water
  for (int axis = 0; axis < 3; ++axis) {
    Swimmer s(single_capsule(R, L));
    glm::dvec3 w0(0.0);
    w0[axis] = 4.0;
    s.set_part_velocity(0, glm::dvec3(0.0), w0);
    // The torque is explicit at the mid-step spin predicted from the last two steps
    // (Swimmer::apply_drag): the same recurrence, step by step, must match to rounding, and
    // the closed form to the integrator's error.
    double discrete = 4.0, previous = 4.0;
    for (int i = 0; i < 200; ++i) {
      s.step();
      const double mid = discrete + 0.5 * (discrete - previous);
      previous = discrete;
      discrete -= s.config().dt * k[axis] * mid * std::abs(mid) / inertia[axis];
    }
    const double t = s.time();
    const double expected = 4.0 / (1 + k[axis] * 4.0 * t / inertia[axis]);
    const glm::dvec3 w = s.part(0).angular_velocity;
    EXPECT_NEAR(w[axis], discrete, 1e-9) << "axis " << axis;
    EXPECT_NEAR(w[axis], expected, 0.02 * expected) << "axis " << axis;
    EXPECT_LT(w[axis], 4.0 * 0.95);  // it really slowed down
  }
}

TEST(Swimmer, DragAlwaysTakesEnergyOut) {
  Swimmer s(single_capsule(0.12, 0.5));
  s.set_part_velocity(0, {0.8, -0.3, 1.1}, {1.0, 2.0, -3.0});
  double prev = 1e300;
  for (int i = 0; i < 300; ++i) {
    s.step();
    const PartState p = s.part(0);
    const double e = glm::dot(p.velocity, p.velocity) + glm::dot(p.angular_velocity, p.angular_velocity);
    EXPECT_LT(e, prev);
    prev = e;
  }
}

TEST(Swimmer, HandMadeFishSwimsAClearDistanceInTenSeconds) {
  const BodyPlan plan = test_fish();
  Swimmer s(plan);
  const glm::dvec3 start = s.centre_of_mass();
  while (s.time() < 10.0 - 1e-9) {
    s.drive_controllers();
    ASSERT_TRUE(s.step()) << s.blowup_reason();
  }
  const double distance = glm::length(s.centre_of_mass() - start);
  EXPECT_GT(distance, 1.0);  // more than half its body length (1.57 m) of net travel
}

// The decision behind DragModel::OpenEnds (drag.h): charging every link of a chain a blunt
// end, as the paper and the cross-flow model do, holds an undulating eel back; with only its
// open ends blunt the same eel swims more than twice as fast (0.92 vs 0.32 BL/s over 15 s).
TEST(Swimmer, AnEelSwimsMoreThanTwiceAsFastWhenOnlyOpenEndsAreBlunt) {
  auto distance = [](DragModel m) {
    SimConfig cfg;
    cfg.physics = Physics::Servo;  // the servo-era waters
    cfg.drag_model = m;
    Swimmer s(test_eel(), cfg);
    const glm::dvec3 start = s.centre_of_mass();
    while (s.time() < 10.0 - 1e-9) {
      s.drive_controllers();
      EXPECT_TRUE(s.step()) << s.blowup_reason();
    }
    return glm::length(s.centre_of_mass() - start);
  };
  const double crossflow = distance(DragModel::CrossFlow), open_ends = distance(DragModel::OpenEnds);
  EXPECT_GT(crossflow, 2.0);  // it swims either way
  EXPECT_GT(open_ends, 2.0 * crossflow) << crossflow << " m vs " << open_ends << " m";
}

TEST(Swimmer, IdenticalRunsGiveBitIdenticalPositions) {
  const BodyPlan plan = test_fish();
  auto run = [&] {
    Swimmer s(plan);
    for (int i = 0; i < 500; ++i) {
      s.drive_controllers();
      s.step();
    }
    std::vector<double> out;
    for (int p = 0; p < s.part_count(); ++p) {
      const PartState st = s.part(p);
      out.insert(out.end(), {st.position.x, st.position.y, st.position.z, st.rotation[0].x, st.rotation[2].y});
    }
    return out;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(Swimmer, HalvingTheTimeStepChangesTheSwimLittle) {
  const BodyPlan plan = test_fish();
  auto distance = [&](double dt) {
    SimConfig cfg;
    cfg.dt = dt;
    Swimmer s(plan, cfg);
    const glm::dvec3 start = s.centre_of_mass();
    while (s.time() < 6.0 - 1e-9) {
      s.drive_controllers();
      s.step();
    }
    return glm::length(s.centre_of_mass() - start);
  };
  const double coarse = distance(0.01), fine = distance(0.005);
  EXPECT_NEAR(coarse, fine, 0.1 * fine);
}

TEST(Swimmer, MotorsTurnTheirJointsNoFasterThanTheSpeedLimit) {
  const BodyPlan plan = test_fish();
  SimConfig servo;
  servo.physics = Physics::Servo;  // strong enough to reach the limit in a few steps
  servo.drag_model = DragModel::CrossFlow;
  Swimmer s(plan, servo);
  const double limit = s.config().max_joint_speed, dt = s.config().dt;
  const std::vector<double> fast(size_t(s.dof()), 10.0 * limit);
  std::vector<double> before = s.joint_angles();
  double fastest = 0.0;
  for (int i = 0; i < 5; ++i) {  // a few steps: far from the stops (ranges >= 0.3 rad)
    s.set_motor_targets(fast.data());
    ASSERT_TRUE(s.step());
    const std::vector<double> after = s.joint_angles();
    for (size_t k = 0; k < after.size(); ++k) {
      const double rate = std::abs(after[k] - before[k]) / dt;
      EXPECT_LE(rate, limit * (1.0 + 1e-6)) << "dof " << k << " step " << i;
      fastest = std::max(fastest, rate);
    }
    before = after;
  }
  EXPECT_GT(fastest, 0.9 * limit);  // the limit binds: the motors are strong enough for it
}

TEST(Swimmer, JointsStayWithinTheirStops) {
  const BodyPlan plan = test_fish();
  Swimmer s(plan);
  double worst = 0;
  for (int i = 0; i < 800; ++i) {
    s.drive_controllers();
    s.step();
    const auto a = s.joint_angles();
    for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k]) - plan.parts[k + 1].range[0]);
  }
  // A stop acts once the joint is past it, so one step of motion (|ω| dt, here at most
  // 0.8 · 2π/0.4 · 0.01 = 0.126 rad) can overshoot before it is pulled back.
  EXPECT_LT(worst, 0.13);
}

TEST(Swimmer, MirroredLimbsMoveAsMirrorImages) {
  const BodyPlan plan = test_rower();  // a body with a reflected pair of paddles
  ASSERT_EQ(plan.parts.size(), 3u);
  ASSERT_EQ(plan.parts[2].mirror_sign, -1.0);
  Swimmer s(plan);
  double swing = 0.0;
  for (int i = 0; i < 300; ++i) {
    s.drive_controllers();
    s.step();
    swing = std::max(swing, std::abs(s.joint_angles()[0]));
  }
  // The paddles lie along ±y; a mirror image across the body's xz-plane flips y only.
  const PartState a = s.part(1), b = s.part(2);
  EXPECT_NEAR(a.position.x, b.position.x, 1e-6);
  EXPECT_NEAR(a.position.y, -b.position.y, 1e-6);
  EXPECT_NEAR(a.position.z, b.position.z, 1e-6);
  const auto angles = s.joint_angles();
  EXPECT_GT(swing, 0.5);
  EXPECT_NEAR(angles[0], -angles[1], 1e-6);
  EXPECT_NEAR(s.centre_of_mass().y, 0.0, 1e-6);  // symmetric strokes: no sideways drift
}

TEST(Swimmer, ReportsABlowUpInsteadOfCrashing) {
  Swimmer s(test_fish());
  s.set_part_velocity(1, {1e6, 0, 0}, {0, 0, 0});
  EXPECT_FALSE(s.step());
  EXPECT_TRUE(s.blown_up());
  EXPECT_NE(s.blowup_reason().find("part"), std::string::npos);
  EXPECT_FALSE(s.step());  // stays stopped
  Swimmer n(test_fish());
  n.set_part_velocity(0, {std::nan(""), 0, 0}, {0, 0, 0});
  EXPECT_FALSE(n.step());
  EXPECT_NE(n.blowup_reason().find("non-finite"), std::string::npos);
}

TEST(Swimmer, SelfCollisionKeepsNonAdjacentPartsApart) {
  // Two capsules hanging off a root, pointing at each other's path: driven together, they
  // must not pass through each other when self-collision is on.
  BodyPlan plan = test_pincer();
  auto min_gap = [&](bool collide) {
    SimConfig cfg;
    cfg.physics = Physics::Servo;  // its fixed strength swings the arms together within 300 steps
    cfg.drag_model = DragModel::CrossFlow;
    cfg.self_collision = collide;
    Swimmer s(plan, cfg);
    double gap = 1e9;
    for (int i = 0; i < 300; ++i) {
      const double w[2] = {3.0, -3.0};  // both swing towards the middle
      s.set_motor_targets(w);
      s.step();
      const PartState a = s.part(1), b = s.part(2);
      const glm::dvec3 ha = a.rotation[2] * (plan.parts[1].length / 2), hb = b.rotation[2] * (plan.parts[2].length / 2);
      const double d =
          segment_distance(a.position - ha, a.position + ha, b.position - hb, b.position + hb, nullptr, nullptr);
      gap = std::min(gap, d - plan.parts[1].radius - plan.parts[2].radius);
    }
    return gap;
  };
  EXPECT_LT(min_gap(false), -0.1);  // without contacts they interpenetrate deeply
  EXPECT_GT(min_gap(true), -0.03);  // with contacts, at most a soft-contact sliver
}

TEST(Swimmer, SegmentDistanceMatchesHandCases) {
  glm::dvec3 a, b;
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 2, 0}, &a, &b), 1.0, 1e-12);
  EXPECT_NEAR(a.x, 0.5, 1e-12);
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, &a, &b), 1.0, 1e-12);       // collinear
  EXPECT_NEAR(segment_distance({0, 0, 0}, {0, 0, 1}, {-1, 0, 0.5}, {1, 0, 0.5}, &a, &b), 0.0, 1e-12);  // crossing
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, &a, &b), 1.0, 1e-12);       // parallel
}

}  // namespace
}  // namespace evo
