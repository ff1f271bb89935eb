// Drag terms against their analytic values (Shim & Kim 2005, §5; derivations in
// docs/physics.md, Drag).
#include "sim/drag.h"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>

#include "core/rng.h"

namespace evo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1000.0;

// Midpoint-rule integral, to check closed forms against the integrals they come from.
double integrate(const std::function<double(double)>& f, double a, double b, int n = 200000) {
  double h = (b - a) / n, s = 0.0;
  for (int i = 0; i < n; ++i) s += f(a + (i + 0.5) * h);
  return s * h;
}

TEST(Drag, AreaAlongAndAcrossAxis) {
  const CapsuleShape c{0.2, 0.6};
  EXPECT_DOUBLE_EQ(drag_area(c, 0.0), kPi * 0.04);                  // end-on: a disc
  EXPECT_DOUBLE_EQ(drag_area(c, 1.0), 2 * 0.2 * 0.6 + kPi * 0.04);  // side-on: rectangle + disc
}

TEST(Drag, PaperForceOpposesVelocityWithProjectedArea) {
  const CapsuleShape c{0.15, 0.5};
  const glm::dvec3 axis(0, 0, 1);
  for (double th : {0.0, 0.3, 0.9, kPi / 2, 2.5}) {
    const glm::dvec3 v = 1.7 * glm::dvec3(std::sin(th), 0.0, std::cos(th));
    const glm::dvec3 f = drag_force(c, axis, v, kRho);
    const double expected = kRho * (2 * 0.15 * 0.5 * std::abs(std::sin(th)) + kPi * 0.15 * 0.15) * 1.7 * 1.7;
    EXPECT_NEAR(glm::length(f), expected, 1e-9 * expected) << th;
    EXPECT_NEAR(glm::dot(f, v) / (glm::length(f) * glm::length(v)), -1.0, 1e-12);  // opposite v
  }
  EXPECT_EQ(glm::length(drag_force(c, axis, glm::dvec3(0.0), kRho)), 0.0);
}

TEST(Drag, CrossFlowMatchesPaperAlongAndAcrossAndPushesSideways) {
  const CapsuleShape c{0.1, 0.8};
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, -0.5));
  const glm::dvec3 across = glm::normalize(glm::cross(axis, glm::dvec3(0, 0, 1)));
  for (const glm::dvec3& v : {2.0 * axis, -0.7 * across}) {
    const glm::dvec3 a = drag_force(c, axis, v, kRho), b = drag_force_crossflow(c, axis, v, kRho);
    EXPECT_NEAR(glm::length(a - b), 0.0, 1e-9 * glm::length(a));
  }
  // Oblique flow: the force still opposes the motion, but leans towards the axis normal.
  const glm::dvec3 v = 1.0 * axis + 1.0 * across;
  const glm::dvec3 f = drag_force_crossflow(c, axis, v, kRho);
  EXPECT_LT(glm::dot(f, v), 0.0);
  EXPECT_GT(std::abs(glm::dot(f, across)), 5.0 * std::abs(glm::dot(f, axis)));
}

TEST(Drag, OpenEndsAlongTheAxisIsRoundedNosePlusSkinFriction) {
  const double R = 0.15, L = 0.6, u = 1.3;
  const CapsuleShape c{R, L};
  const glm::dvec3 axis(0, 0, 1);
  // A lone capsule: its leading hemisphere's pressure and friction on all its skin (side and
  // two hemispheres, 2πRL + 4πR²), in the paper's ρ A |v| v convention.
  const double lone =
      kRho * (kNosePressure * kPi * R * R + kSkinFriction * (2 * kPi * R * L + 4 * kPi * R * R)) * u * u;
  for (double dir : {1.0, -1.0}) {
    const glm::dvec3 f = drag_force_open_ends(c, axis, dir * u * axis, kRho);
    EXPECT_NEAR(f.z, -dir * lone, 1e-12 * lone);
    EXPECT_EQ(f.x, 0.0);
  }
  // Far blunter end-on in the paper's and the cross-flow model, which charge a flat disc.
  EXPECT_GT(glm::length(drag_force_crossflow(c, axis, u * axis, kRho)), 3.0 * lone);
  // Across the axis a lone capsule feels what the other models give.
  const glm::dvec3 side_on(0, -u, 0);
  EXPECT_NEAR(glm::length(drag_force_open_ends(c, axis, side_on, kRho) - drag_force(c, axis, side_on, kRho)), 0.0,
              1e-9);
  // A middle link of a chain, both ends inside its neighbours: friction on its side only,
  // either way, and across the axis just the rectangle 2RL.
  const CapsuleShape inner{R, L, 0.0, 0.0};
  const double side = kRho * kSkinFriction * 2 * kPi * R * L * u * u;
  EXPECT_NEAR(drag_force_open_ends(inner, axis, u * axis, kRho).z, -side, 1e-12 * side);
  EXPECT_NEAR(drag_force_open_ends(inner, axis, -u * axis, kRho).z, side, 1e-12 * side);
  EXPECT_NEAR(drag_force_open_ends(inner, axis, glm::dvec3(u, 0, 0), kRho).x, -kRho * 2 * R * L * u * u, 1e-9);
  // A head (end at z = L open, start inside the next link) feels the nose only when the open
  // end leads.
  const CapsuleShape head{R, L, 0.0, 1.0};
  const double skin = kSkinFriction * (2 * kPi * R * L + 2 * kPi * R * R);
  EXPECT_NEAR(drag_force_open_ends(head, axis, u * axis, kRho).z, -kRho * (kNosePressure * kPi * R * R + skin) * u * u,
              1e-9);
  EXPECT_NEAR(drag_force_open_ends(head, axis, -u * axis, kRho).z, kRho * skin * u * u, 1e-9);
}

TEST(Drag, TransverseTorqueIsTheSliceIntegral) {
  const CapsuleShape c{0.12, 0.7};
  const double w = 1.0;
  // Slices of area 2R dz at height z move at w z: dT = z · ρ 2R (w z)² dz over -L/2..L/2.
  const double body = integrate([&](double z) { return std::abs(z) * kRho * 2 * c.radius * (w * z) * (w * z); },
                                -c.length / 2, c.length / 2);
  EXPECT_NEAR(drag_torque_body_transverse(c, kRho), body, 1e-6 * body);
  // Paper form: 4ρR ∫_0^{L/2} z³ dz.
  EXPECT_NEAR(drag_torque_body_transverse(c, kRho),
              4 * kRho * c.radius * integrate([](double z) { return z * z * z; }, 0, c.length / 2), 1e-6 * body);
}

TEST(Drag, CapTorqueIsHalfDiscAtItsCentroid) {
  const CapsuleShape c{0.3, 0.4};
  // The centroid of a half-disc of radius R lies 4R/(3π) from its diameter.
  const double centroid =
      integrate([&](double y) { return y * 2 * std::sqrt(c.radius * c.radius - y * y); }, 0, c.radius) /
      (kPi * c.radius * c.radius / 2);
  EXPECT_NEAR(centroid, 4 * c.radius / (3 * kPi), 1e-6);
  const double d = c.length / 2 + centroid;
  const double one_cap = d * kRho * (kPi * c.radius * c.radius / 2) * d * d;  // arm × force
  EXPECT_NEAR(drag_torque_caps_transverse(c, kRho), 2 * one_cap, 1e-5 * one_cap);
  // A cap inside a neighbour moves no water: each end counts by its open share.
  const CapsuleShape half{c.radius, c.length, 0.0, 0.5};
  EXPECT_NEAR(drag_torque_caps_transverse(half, kRho), 0.5 * one_cap, 1e-5 * one_cap);
}

TEST(Drag, AxialTorqueIsTheStripIntegral) {
  const CapsuleShape c{0.2, 0.5};
  const double strips =
      2 * kRho * (c.length + 2 * c.radius) * integrate([](double r) { return r * r * r; }, 0, c.radius);
  EXPECT_NEAR(drag_torque_axial(c, kRho), strips, 1e-6 * strips);
}

TEST(Drag, TorqueOpposesSpinOnEveryAxisAndIsQuadratic) {
  const CapsuleShape c{0.15, 0.6};
  const glm::dvec3 k = drag_torque_coefficients(c, kRho);
  for (int axis = 0; axis < 3; ++axis)
    for (double w : {-3.0, -0.5, 0.5, 2.0}) {
      glm::dvec3 om(0.0);
      om[axis] = w;
      const glm::dvec3 t = drag_torque_local(c, om, kRho);
      EXPECT_LT(t[axis] * w, 0.0);
      EXPECT_NEAR(t[axis], -k[axis] * w * std::abs(w), 1e-12);
      for (int other = 0; other < 3; ++other) {
        if (other != axis) {
          EXPECT_EQ(t[other], 0.0);
        }
      }
    }
  EXPECT_GT(k.x, k.z);  // a long capsule resists tumbling more than spinning about its axis
}

}  // namespace
}  // namespace evo

namespace evo {
namespace {

TEST(WaterDrag, SideOnAndAlongTheAxisWithMeasuredCoefficients) {
  const double R = 0.1, L = 0.6, rho = 1000.0;
  constexpr double pi = 3.14159265358979323846;
  CapsuleShape c{R, L};
  c.start_open = 1.0;
  c.end_open = 0.25;  // three quarters of the far end inside a neighbour
  const glm::dvec3 axis(0, 0, 1);
  // Across: C_D 1.2 on the cylinder, 0.47 on the open half-caps (ρ A v² convention: halves).
  const glm::dvec3 across = drag_force_water(c, axis, {2, 0, 0}, rho);
  EXPECT_NEAR(across.x, -rho * (0.6 * 2 * R * L + 0.235 * 0.5 * pi * R * R * 1.25) * 4.0, 1e-9);
  // Along +z the end (z = L) leads: its open quarter is the nose; skin friction on the wetted skin.
  const glm::dvec3 along = drag_force_water(c, axis, {0, 0, 3}, rho);
  const double wetted = 2 * pi * R * L + 2 * pi * R * R * 1.25;
  EXPECT_NEAR(along.z, -rho * (0.2 * pi * R * R * 0.25 + 0.0025 * wetted) * 9.0, 1e-9);
  const glm::dvec3 back = drag_force_water(c, axis, {0, 0, -3}, rho);  // the open start leads
  EXPECT_NEAR(back.z, rho * (0.2 * pi * R * R + 0.0025 * wetted) * 9.0, 1e-9);
  // Torques: the paper's transverse integrals with the side-on coefficients; the spin only
  // skin friction, ρ C_f (2π R⁴ L + (s + e)(3π²/8) R⁵).
  const glm::dvec3 k = drag_torque_coefficients_water(c, rho);
  EXPECT_NEAR(k.x, 0.6 * drag_torque_body_transverse(c, rho) + 0.235 * drag_torque_caps_transverse(c, rho), 1e-12);
  EXPECT_EQ(k.x, k.y);
  EXPECT_NEAR(k.z, rho * 0.0025 * (2 * pi * std::pow(R, 4) * L + 1.25 * 3 * pi * pi / 8 * std::pow(R, 5)), 1e-15);
  EXPECT_LT(k.z, 0.05 * drag_torque_axial(c, rho));  // far below the paper's paddle-like term
}

TEST(WaterDrag, TheEnergyGuardOnlyEverSlowsABody) {
  const double m = 20.0, dt = 0.01;
  const glm::dvec3 v(3, -1, 0.5);
  // Resolved drag opposite v passes unchanged.
  EXPECT_EQ(dissipative_force(-5.0 * v, v, m, dt), -5.0 * v);
  // Along v (a prediction that points the other way): none at all.
  EXPECT_EQ(dissipative_force(4.0 * v, v, m, dt), glm::dvec3(0.0));
  // So strong it would reverse v: scaled to stop the body along the force, no further.
  const glm::dvec3 f = dissipative_force(-1e6 * v, v, m, dt);
  EXPECT_NEAR(glm::length(v + f * dt / m), 0.0, 1e-12);
  // Sideways to v: a pure push that would speed the body up is refused.
  EXPECT_EQ(dissipative_force(glm::dvec3(1, 3, 0), v, m, dt), glm::dvec3(0.0));
  // Oblique, any size: never longer than v afterwards.
  for (double s : {0.1, 1.0, 10.0, 1e3, 1e6}) {
    const glm::dvec3 g = dissipative_force(s * glm::dvec3(-2, 1, 3), v, m, dt);
    EXPECT_LE(glm::length(v + g * dt / m), glm::length(v) * (1 + 1e-15)) << s;
  }
  EXPECT_EQ(dissipative_torque(-3.0, 2.0, 1.5, dt), -3.0);
  EXPECT_EQ(dissipative_torque(3.0, 2.0, 1.5, dt), 0.0);
  EXPECT_NEAR(dissipative_torque(-1e6, 2.0, 1.5, dt) * dt / 1.5, -2.0, 1e-12);
}

TEST(WakeDrag, ALeadingEndShedsNothingAndATrailingEndTheLighthillReaction) {
  const CapsuleShape c{0.1, 0.4};
  const double m = wake_added_mass(c, 1.0, kRho);
  EXPECT_NEAR(m, kRho * kPi * 0.01, 1e-12);
  EXPECT_NEAR(wake_added_mass(c, 0.25, kRho), 0.25 * m, 1e-12);  // a quarter of the end open
  const glm::dvec3 e(0, 0, 1);                                   // the end's outward axis
  // Moving out through the end (it leads): nothing is shed, whatever the sideways motion.
  EXPECT_EQ(wake_force(m, e, {0.7, -0.3, 0.5}), glm::dvec3(0.0));
  EXPECT_EQ(wake_force(m, e, {0.7, -0.3, 0.0}), glm::dvec3(0.0));  // purely sideways: no passing flow
  // Trailing at u = 2 m/s with w = 0.5 m/s across: F = m [(V·e) V_n - ½ w² e].
  const glm::dvec3 f = wake_force(m, e, {0.5, 0, -2});
  EXPECT_NEAR(f.x, m * -2.0 * 0.5, 1e-12);  // against the sideways motion, as the shed momentum's reaction
  EXPECT_NEAR(f.y, 0.0, 1e-12);
  EXPECT_NEAR(f.z, -0.5 * m * 0.25, 1e-12);  // into the body: the pressure part of the thrust
}

TEST(WakeDrag, ItsMeanIsLighthillsThrustOfAWavingTail) {
  // A tail tip swimming along -z at U (its end, +z, trails) and waving in x as h(t) = a sin(ωt)
  // with slope h_x(t) = b sin(ωt + φ): the tip's velocity across the water is w = h_t - U h_x
  // and Lighthill's mean thrust is ½ m <h_t² - U² h_x²> (small amplitude, Lighthill 1971).
  const double m = 31.4, U = 1.2, a = 0.15, b = 0.4, om = 2 * kPi / 0.5, phi = -1.1;
  const int n = 20000;
  double thrust = 0.0, lighthill = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n * 0.5;
    const double ht = a * om * std::cos(om * t), hx = b * std::sin(om * t + phi);
    // Tangent towards the head t̂ = (-h_x, 0, -1)/|.|, so the outward axis is e = -t̂.
    const glm::dvec3 e = glm::normalize(glm::dvec3(hx, 0, 1));
    const glm::dvec3 v(ht, 0, -U);
    thrust += -wake_force(m, e, v).z;  // along the swimming direction, -z
    lighthill += 0.5 * m * (ht * ht - U * U * hx * hx);
  }
  thrust /= n;
  lighthill /= n;
  EXPECT_GT(lighthill, 1.0);                         // this wave pushes the tail forward
  EXPECT_NEAR(thrust, lighthill, 0.03 * lighthill);  // equal to first order in the slope (b = 0.4)
}

TEST(WakeDrag, ItsPowerIsTheEnergyShedIntoTheWakeAndNeverPositive) {
  Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    const glm::dvec3 e = glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) + 1e-3);
    const glm::dvec3 v = glm::dvec3(rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-9, 9));
    const double m = rng.uniform(0.0, 300.0);
    const glm::dvec3 f = wake_force(m, e, v);
    const double along = glm::dot(v, e);
    const glm::dvec3 vn = v - along * e;
    const double shed = along < 0.0 ? 0.5 * m * glm::dot(vn, vn) * along : 0.0;  // ½ m w² (V·e)
    EXPECT_NEAR(glm::dot(f, v), shed, 1e-9 * (1.0 + std::abs(shed)));
    EXPECT_LE(glm::dot(f, v), 1e-12);
  }
}

TEST(WakeDrag, AnEndInsideAnotherPartShedsNothing) {
  const glm::dvec3 a(0, 0, -1), b(0, 0, 1);                                 // another capsule's axis, radius 0.4
  EXPECT_EQ(uncovered_share({0, 0, 0.5}, 0.1, a, b, 0.4), 0.0);             // on its axis
  EXPECT_EQ(uncovered_share({0.3, 0, 0.5}, 0.1, a, b, 0.4), 0.0);           // just inside: 0.3 + 0.1 <= 0.4
  EXPECT_NEAR(uncovered_share({0.4, 0, 0.5}, 0.1, a, b, 0.4), 0.5, 1e-12);  // centred on its skin
  EXPECT_NEAR(uncovered_share({0.5, 0, 0.5}, 0.1, a, b, 0.4), 1.0, 1e-12);  // clear of it
  EXPECT_NEAR(uncovered_share({0, 0, 1.6}, 0.1, a, b, 0.4), 1.0, 1e-12);    // beyond its end cap
  EXPECT_NEAR(uncovered_share({0, 0, 1.4}, 0.1, a, b, 0.4), 0.5, 1e-12);    // on the cap's skin
}

TEST(WakeDrag, ThePointGuardNeverLetsAPointSpeedUp) {
  const glm::dvec3 v(1, 2, -1);
  EXPECT_EQ(dissipative_share(-0.1 * v, v), 1.0);                 // a small slowing change passes whole
  EXPECT_EQ(dissipative_share(0.1 * v, v), 0.0);                  // a speeding one not at all
  EXPECT_NEAR(dissipative_share(-3.0 * v, v), 1.0 / 3.0, 1e-15);  // a reversing one only stops it
  const glm::dvec3 side(2, -1, 0);                                // across v: refused
  EXPECT_EQ(dissipative_share(side, v), 0.0);
}

}  // namespace
}  // namespace evo
