#pragma once
// Simplified hydrodynamic drag on a capsule (Shim & Kim §5; docs/physics.md, Drag). Pure
// functions of the capsule's size and velocities, so every term is testable against its
// analytic value.
//
// Conventions: R radius, L cylinder length without caps, ρ water density. The capsule's axis
// is its local z. The formulas use the paper's coefficient ρ·A·|v|·v (no factor 1/2).
//
// Derivation of the torque terms (the printed paper has slips: docs/physics.md):
// - Cylinder body about a transverse axis (x or y): a slice at height z (z from -L/2 to L/2)
//   of projected area 2R dz moves at ω z and feels force ρ 2R (ωz)² dz at arm z:
//     T = 2 · 2ρR ω|ω| ∫_0^{L/2} z³ dz = ρ R L⁴ / 16 · ω|ω|.
//   The paper's ∫_0^L z³ dz is this with L read as the half-length.
// - Each hemispherical cap, transverse: its projected half-disc (area πR²/2) at its centroid,
//   d = L/2 + 4R/(3π) from the centre, moves at ω d: force ρ (πR²/2)(ωd)², torque × d, so
//     T_caps = 2 · ρ (πR²/2) d³ ω|ω| = ρ π R² d³ ω|ω|,
//   each end counted by its open share (CapsuleShape; both open in the paper's model).
//   (The printed ρπR²ω²(4R/3π + L/2)² is a force; the arm gives the cube.)
// - About the axis z: strips of the axial section (length L + 2R, caps included) at radius r
//   move at ω r:  T = 2 ρ (L + 2R) ω|ω| ∫_0^R r³ dr = ρ (L + 2R) R⁴ / 2 · ω|ω|.
#include <glm/vec3.hpp>

namespace evo {

struct CapsuleShape {
  double radius = 0.1;  // R, m
  double length = 0.2;  // L, cylinder without caps, m
  // Share of each hemispherical end's cross-section that meets the water, [0, 1]. An end
  // inside a neighbouring capsule (at a joint) is part of the body's interior, not its skin
  // (open_end_fractions in sim/body_plan.h). Only DragModel::OpenEnds and Water set them below 1.
  double start_open = 1.0;  // the z = 0 end
  double end_open = 1.0;    // the z = L end
};

// Axial drag of the open-ends model, in the paper's ρ·A·|v|·v convention (a drag
// coefficient C_D there is C_D/2 here):
// - pressure on the leading end, a hemisphere: C_D ≈ 0.4 on its frontal disc (Hoerner,
//   Fluid-Dynamic Drag, 1965, ch. 3: convex hemisphere 0.38-0.42, flat disc 1.17);
// - skin friction on the wetted surface: turbulent flat-plate C_f = 0.074 Re^-1/5 ≈ 0.005
//   at Re ≈ 10⁶ (a metre-long body at a metre a second; Schlichting, Boundary-Layer Theory).
inline constexpr double kNosePressure = 0.2;
inline constexpr double kSkinFriction = 0.0025;

// Projected area the flow sees: 2RL sinθ + πR², θ between the velocity and the axis.
double drag_area(const CapsuleShape& c, double sin_theta);

// Drag force for centre-of-mass velocity v, both in the same frame; `axis` is the capsule's
// unit axis in that frame.  F = -ρ (2RL sinθ + πR²) |v| v.
glm::dvec3 drag_force(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho);

// Cross-flow drag (the "independence principle" of slender-body hydrodynamics): the velocity
// is split into its part along the axis, v_t, and across it, v_n, each dragged by the area
// that faces it:  F = -ρ [ (2RL + πR²) |v_n| v_n + πR² |v_t| v_t ].
// It equals the paper's formula when the flow is along or across the axis, but in between the
// force is not parallel to v. The paper's force always is, so a body sliding obliquely gets
// no sideways push; that sideways push is what lets eels and fish turn a sideways tail beat
// into forward thrust (resistive-force theory, Taylor 1952). See SimConfig::drag_model.
glm::dvec3 drag_force_crossflow(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho);

// Cross-flow drag where only open ends are blunt (DragModel::OpenEnds). Along the axis the
// paper charges every capsule a flat disc, ρπR²v², so a chain of five capsules is as blunt as
// five separate ones, and no undulating body beats about 0.4 BL/s (docs/physics.md). Here
// an end inside a neighbour meets no water, and an open end is rounded; s and e are the open
// shares of the two ends (CapsuleShape):
//   F = -ρ [ A_n |v_n| v_n + A_t |v_t| v_t ]
//   A_n = 2RL + (πR²/2)(s + e)                        the paper's side-on area, open caps only
//   A_t = kNosePressure πR² open(leading end) + kSkinFriction (2πRL + 2πR²(s + e))
// For a lone capsule the normal part is the paper's and crossflow's.
glm::dvec3 drag_force_open_ends(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho);

// The default water (DragModel::Water): cross-flow with measured coefficients both ways, in
// the ρ·A·|v|·v convention (C_D/2). The paper's normal term, ρ(2RL)v², is C_D = 2: a circular
// cylinder side-on has C_D ≈ 1.2 at the Reynolds numbers of metre-long swimmers (10⁴-10⁶,
// subcritical; Hoerner, Fluid-Dynamic Drag, ch. 3), and open hemispherical ends side-on are a
// sphere's C_D ≈ 0.47. Along the axis only open ends meet the water, rounded (kNosePressure),
// plus skin friction (kSkinFriction), as in the open-ends model:
//   F = -ρ [ A_n |v_n| v_n + A_t |v_t| v_t ]
//   A_n = kSideOnCylinder 2RL + kSideOnSphere (πR²/2)(s + e)
//   A_t = kNosePressure πR² open(leading end) + kSkinFriction (2πRL + 2πR²(s + e))
inline constexpr double kSideOnCylinder = 0.6;
inline constexpr double kSideOnSphere = 0.235;
glm::dvec3 drag_force_water(const CapsuleShape& c, const glm::dvec3& axis, const glm::dvec3& v, double rho);

// Coefficients c with T_i = -c_i ω_i|ω_i| about the local axes (x, y transverse; z axial), in
// the paper's convention (every model but Water).
glm::dvec3 drag_torque_coefficients(const CapsuleShape& c, double rho);

// The Water model's torque coefficients: the transverse integrals above with the side-on
// coefficients (kSideOnCylinder on the body, kSideOnSphere on the caps); about the axis a
// smooth capsule feels only skin friction, ρ kSkinFriction (ωr)² on its wetted surface at arm r:
//   c_z = ρ kSkinFriction (2π R⁴ L + (s + e) (3π²/8) R⁵)
// (the paper's pressure term on the axial section would be right for a paddle, not a cylinder).
glm::dvec3 drag_torque_coefficients_water(const CapsuleShape& c, double rho);

// The water's inertia at a trailing end (DragModel::Reactive), from Lighthill's elongated-body
// theory (Lighthill 1971, Large-amplitude elongated-body theory of fish locomotion, Proc. R.
// Soc. B 179:125). A slender body carries with it the water beside it: per unit length,
// momentum m w, with m = ρπR² the added mass of a circular section and w the section's
// velocity across the axis. Where the body's motion leaves the water behind an end (the end
// trails), that momentum is shed into the wake, and the body feels the reaction
//   F = m [ (V·e) V_n - ½ |V_n|² e ]      when V·e < 0, else 0,
// V the end's velocity, e the axis pointing out of the body there, V_n = V - (V·e) e; m is
// scaled by the end's open share (an end inside a neighbour sheds nothing). For a wave passing
// down a tail swimming at U its mean is Lighthill's thrust ½ m (h_t² - U² h_x²) at the tail,
// which is where a fish's thrust comes from: resistive drag alone caps a chain of capsules near
// 0.7 BL/s (docs/physics.md, What the physics allows). Its power on the end is
//   F·V = ½ m |V_n|² (V·e) <= 0:
// it never adds energy (the energy goes into the wake). A leading end sheds nothing.
// The added-mass term of the same theory, -d/dt ∫ m w ds along the body, is left out: over a
// periodic stroke it averages to zero (it shapes the recoil, not the mean thrust), and explicit
// in time an added mass as large as the part's own (a neutrally buoyant cylinder's lateral added
// mass is its mass) is not stable at dt 0.01.
double wake_added_mass(const CapsuleShape& c, double open_share, double rho);  // m = ρπR² × open
// Share of an end's section (radius `radius` about `end`) outside another capsule of the body,
// the one of radius `other_radius` about the segment a-b: 1 when the section's centre is at
// least radius + other_radius from the segment, 0 when the whole section lies inside
// (distance <= other_radius - radius), linear between. A limb lying inside or against the torso
// carries no water of its own there and sheds none: the first reactive-water champion bred
// flippers folded against its torso and swam on the wake their buried ends shed.
double uncovered_share(const glm::dvec3& end, double radius, const glm::dvec3& a, const glm::dvec3& b,
                       double other_radius);
glm::dvec3 wake_force(double added_mass, const glm::dvec3& outward, const glm::dvec3& v_end);

// Energy guard (Physics::Muscle): drag may only slow a body, whatever the velocity it was
// computed from (the mid-step prediction can point the other way after a hard deceleration).
// The velocity change it causes alone, Δ = F dt / m, is scaled by s in [0, 1] so that
// v + sΔ is no longer than v: s = min(1, -v·Δ / |Δ|²) when Δ opposes v, else 0. Then the
// force never has a component along v and never more than stops the body along Δ within
// the step, so |v + sΔ| <= |v|: no kinetic energy from drag.
glm::dvec3 dissipative_force(const glm::dvec3& f, const glm::dvec3& v, double mass, double dt);
// The same for a change of velocity `dv` of a point moving at `v` (a force applied off the centre
// of mass moves its point by the sum of the linear and the turning parts): the factor s in [0, 1]
// that keeps |v + s dv| <= |v|, 0 when dv does not oppose v.
double dissipative_share(const glm::dvec3& dv, const glm::dvec3& v);
// The same about one principal axis: torque t on spin w with moment of inertia `inertia`.
double dissipative_torque(double t, double w, double inertia, double dt);

// Drag torque in the capsule's local frame for local angular velocity omega_local, from
// coefficients k (drag_torque_coefficients or drag_torque_coefficients_water).
glm::dvec3 drag_torque_local(const glm::dvec3& k, const glm::dvec3& omega_local);
// The paper's coefficients.
glm::dvec3 drag_torque_local(const CapsuleShape& c, const glm::dvec3& omega_local, double rho);

// Parts of the transverse coefficient, exposed for the tests.
double drag_torque_body_transverse(const CapsuleShape& c, double rho);  // ρ R L⁴/16
double drag_torque_caps_transverse(const CapsuleShape& c, double rho);  // ρ π R² d³ (s+e)/2
double drag_torque_axial(const CapsuleShape& c, double rho);            // ρ (L+2R) R⁴/2

}  // namespace evo
