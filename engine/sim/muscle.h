#pragma once
// A joint's muscle (Physics::Muscle): how much torque it can give. Pure functions of the
// muscle's constants and the joint's motion, so every limit is testable (docs/physics.md,
// Muscles).
//
// The controller still commands a joint angular velocity ω* (Shim & Kim §4: U(t) is a target
// velocity) and a velocity motor drives the joint towards it; what a muscle changes is the
// torque the motor may use. A servo has a fixed cap; a muscle's force falls as it shortens
// faster (Hill 1938) and its power is bounded by the tissue, so each step the cap's target is
//   τ_avail = min(τ0 f(|ω*|/ω_max), P_max / max(|ω*|, |ω|)),   P_max = kMusclePower × mass,
// f Hill's hyperbola, ω* the command and ω the joint's own speed (Swimmer::apply_muscles says
// why each is read where it is), reached through the activation lag below. force_velocity also
// gives the eccentric branch, which ODE's one-bound motor limit cannot use.
//
// Tried and dropped, by measurement (docs/physics.md, Muscles):
// - an explicit torque g (ω* - ω) (no bounded rows, so ODE's one-factorisation path): stable
//   only for g below about 2 I/dt; with g from the capsules' inertia the hand-made eel's
//   muscles used 7 % of their strength and it swam 0.12 BL/s against 0.92 under servos;
// - an implicit damper (unbounded motor row, constraint force mixing 1/g, g = τ_avail/|ω*-ω|):
//   the gain set from the step's start error let torques reach 74-2000 τ0 when the error
//   grew during the step, and the eel swam 0.29 BL/s at dt 0.01 against 0.40 at dt/8.
namespace evo {

// Peak mechanical power per kilogram moved, W/kg. Fast (white) myotomal muscle of fish gives a
// mean 143 W per kg of muscle in work loops at its swimming strains (Wakeling & Johnston 1998,
// J. Exp. Biol. 201:1505, Scorpaena notata at 20 °C); myotomal muscle is about half a fish's
// mass, so about 70 W per kg of body. The mass is the lighter side of the joint (Swimmer).
inline constexpr double kMusclePower = 70.0;
// Hill's curvature a/F0 (0.25 for most vertebrate muscle) and the eccentric plateau (1.5 F0).
inline constexpr double kHillCurvature = 0.25;
inline constexpr double kEccentricPlateau = 1.5;
// Hill's unloaded shortening speed ω_max over the fastest command (SimConfig::max_joint_speed).
// Muscles give their most power near a third of ω_max, and swimming fish work their muscles
// there (Rome et al. 1988, Nature 335:824); at the fastest command a muscle keeps 17 % of τ0.
inline constexpr double kUnloadedSpeedRatio = 2.0;

// Activation time constant, s: a muscle's force cannot follow its drive instantly; fast fish
// muscle activates and relaxes in tens of milliseconds (Altringham & Ellerby 1999, J. Exp.
// Biol. 202:3397). The torque limit rises towards its target through this first-order lag,
// solved exactly over each step, so a finer step simulates the same muscle. (Letting it fall at
// once kept the power strictly within P_max but brought back the step dependence: the eel
// swam 0.06 BL/s at dt 0.01 against 0.43 at dt/8. With the lag both ways the power may exceed
// P_max by up to 1.8x for a few hundredths of a second after a stroke's peak.)
inline constexpr double kActivationTime = 0.03;

struct MuscleSpec {
  double max_torque = 0.0;  // τ0, isometric, N·m (strength rule, sim/body_plan.h)
  double max_power = 0.0;   // P_max, W
  double max_speed = 15.0;  // ω_max, rad/s: unloaded shortening speed
};

// Share of τ0 available at joint speed `omega_along` (rad/s, positive when the joint turns the
// way the torque pushes: the muscle shortens). 1 at rest, 0 at and beyond ω_max, up to
// kEccentricPlateau when lengthening. Continuous, with the same slope on both sides of 0.
double force_velocity(double omega_along, double max_speed);

// τ_avail, N·m, for a command of `command_speed` = |ω*| with the joint turning at `joint_speed`
// = |ω|: min(τ0 f(|ω*|), P_max / max(|ω*|, |ω|)).
double available_torque(const MuscleSpec& m, double command_speed, double joint_speed);

}  // namespace evo
