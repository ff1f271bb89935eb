#pragma once
// Clips from the simulation: the "swim" loop of one controller period (or a few, see
// kMaxSwimCycles) in the creature's own frame. ("follow" along a path: export/sample_follow.h.)
#include <array>
#include <vector>

#include "export/rig.h"
#include "sim/body_plan.h"
#include "sim/swimmer.h"

namespace evo::exporter {

struct SwimSampling {
  double fps = 30.0;       // wanted key rate; the actual rate is a whole number of steps
  int settle_periods = 4;  // simulated before sampling, so the gait has settled
  double max_dt = 0.01;    // the simulation's usual step (SimConfig::dt)
  int cycles = 0;          // periods in the loop; 0 = the shortest that closes (see below)
  // The loop may start at any key of this many periods after settling (0: at the first): an
  // irregular gait (motors saturated against the water) closes far better from some starts.
  int search_periods = 12;
  Physics physics = SimConfig{}.physics;    // the creature's physics (Creature::physics)
  DragModel drag = SimConfig{}.drag_model;  // the creature's water (Creature::drag)
};

// Most controller periods one swim loop may span. A settled gait usually repeats every
// period D, but a driven nonlinear body can lock into a cycle of 2D (strokes alternate; seen
// here while joint stops were soft), and one period of that cannot loop without a jump.
inline constexpr int kMaxSwimCycles = 4;
// Closure differences below this (body lengths + radians) count as equal.
inline constexpr double kSwimClosureSlack = 1e-4;

struct SwimSample {
  Clip clip;       // "swim": keys 0..N over exactly `cycles` periods, key N == key 0
  int cycles = 1;  // periods in the loop (1 unless the gait repeats only every 2D+)
  int torso = 0;   // brain/torso.h: closest on average to the centre of mass
  // How the simulation ran, so a caller can replay it: keys are the states after
  // first_step + k * stride steps of a Swimmer(plan, config) driven by drive_controllers().
  SimConfig config;
  int first_step = 0;
  int stride = 1;
  // The gait's own mismatch between the sampled shapes at t = cycles·D and t = 0 after
  // removing the net motion; above kSpreadLoopGapAbove it is spread over the loop, below
  // the last key is simply set to the first.
  double loop_error_m = 0.0;    // largest pivot distance
  double loop_error_rad = 0.0;  // largest rotation angle
  // The same mismatch for a loop of m periods, m = 1..kMaxSwimCycles ([0] unused).
  std::array<double, kMaxSwimCycles + 1> gap_m{}, gap_rad{};
};

// Step size and key stride so one period D is a whole number of steps and of keys:
// steps = stride * keys, dt = D / steps <= max_dt, keys close to D * fps (at least 4).
// Exact alignment means every key is a real simulated state and the clip lasts exactly D.
void swim_timing(double period, double fps, double max_dt, double* dt, int* stride, int* keys);

// Simulates the creature straight ahead (its own controllers, no brain), lets the gait
// settle, then samples kMaxSwimCycles periods and keeps the shortest whole number of periods
// after which the body's shape repeats (choose_swim_cycles). The cycle's net rigid motion G (the torso's pose at D
// relative to its pose at 0) is removed gradually over the period, G(s) for s = t/D,
// interpolated about the torso, so the loop neither drifts nor jumps; the result is then
// turned so the mean swimming direction is +Z and translated so the mean centre of mass is
// the origin. Throws std::runtime_error if the simulation blows up.
SwimSample sample_swim(const BodyPlan& plan, const SwimSampling& options = {});

// A loop that misses its start by more than this (largest pivot gap, m) has the miss spread
// over the loop (spread_loop_gap) instead of hidden in a jump at the last key. Below it the
// keys stay exactly the simulation's states.
inline constexpr double kSpreadLoopGapAbove = 1e-3;

// Turns each part, relative to its parent, by a growing share of what separates its pose at
// the last key from the first (none at key 0, all of it at the last), so the loop closes
// without a jump and every joint stays connected. The clip's to_clip is left as sampled.
void spread_loop_gap(const BodyPlan& plan, Clip* clip);

// score[m] (m = 1..size-1; score[0] unused): how badly the shape after m periods misses the
// start. Returns the smallest m within twice the best score (plus kSwimClosureSlack).
int choose_swim_cycles(const std::vector<double>& score);

// World poses of every part of a swimmer now.
std::vector<PartPose> part_poses(const Swimmer& s);

}  // namespace evo::exporter
