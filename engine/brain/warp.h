#pragma once
// Time warping inside one controller cycle (Shim & Kim 2005, §7, after Wu & Popović 2003): the
// network's phase-warp output p bends time within the cycle without moving its ends.
//
//   w(τ) = τ + (p/π) sin(πτ),   τ in [0, 1] the phase within the cycle,  |p| < 1
//   w(0) = 0, w(1) = 1, w'(τ) = 1 + p cos(πτ) > 0  (monotone for |p| < 1)
//
// p > 0 runs the first half of the cycle faster and the second slower; p < 0 the reverse.
// The motion is warped, not the motor signal alone: a joint's angle follows Θ(w(τ)), so its
// target angular velocity is U(w(τ))·w'(τ) (see brain/follow.h). Over a whole cycle the joint
// then turns by exactly as much as without the warp; only the timing of the stroke changes
// (a fast power stroke and a slow return push water unevenly, which is how a tail steers).
namespace evo {

// |p| is kept at or below this so w' >= 1 - kMaxWarp > 0 (strictly monotone).
inline constexpr double kMaxWarp = 0.9;

double clamp_warp(double p);
double time_warp(double tau, double p);       // w(τ), τ in [0, 1]
double time_warp_rate(double tau, double p);  // w'(τ)

}  // namespace evo
