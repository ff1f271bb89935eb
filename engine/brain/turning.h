#pragma once
// How tightly a body can turn: the control authority a stage-2 brain has to work with, measured
// before training so a user (and the project) can choose a body that steers (docs/training.md,
// Fast bodies). A brain can only turn a body as tightly as some command makes it turn, so the
// body is driven by constant network outputs (output biases only: the same amplitude scales,
// warps, period and bends every cycle) drawn at random, and the tightest steady turn each way
// is kept:
// - each sample swims kTurnSeconds from rest; the turn is measured from kTurnSettleSeconds on,
//   as stage 1's steering probe measures it (evolve/steer_probe.h: heading change about the
//   world's up, the axis the path placement keeps up; moving and level to count; radius =
//   speed / yaw rate, in body lengths), but driven through the brain's own PathFollower;
// Deterministic: sample i's outputs are steer_command(dof, seed, i); a pool changes nothing.
#include <cstdint>
#include <vector>

#include "evolve/steer_probe.h"
#include "sim/body_plan.h"
#include "sim/sim_config.h"

namespace evo {

class ThreadPool;

inline constexpr double kTurnSeconds = 10.0;
inline constexpr double kTurnSettleSeconds = 2.0;

// One command's turn (evolve/steer_probe.h: the speed, yaw rate, climb and radius, and
// whether it counts) and the network outputs that held it.
struct TurnSample : TurnTrack {
  std::vector<double> outputs;  // the constant network outputs (brain/network.h, layout bend)
};

struct TurningReport {
  double body_length_m = 0.0;
  TurnSample straight;     // all outputs 0: the stage-1 gait
  TurnSample left, right;  // the tightest counted turn each way (radius infinity if none)
  // The quickest counted turn each way (largest |yaw rate|): what a corner needs. The tightest
  // can be a crawl (sculler: 2.0 BL at 0.33 BL/s, 9 deg/s) where another command turns
  // faster on a wider arc; a 90-degree corner at 10 deg/s takes 9 s.
  TurnSample quickest_left, quickest_right;
  int samples = 0;
};

// The constant-output sample: outputs.size() must be 3 * dof + 1.
TurnSample measure_turn(const BodyPlan& plan, const SimConfig& sim, const std::vector<double>& outputs);

// `samples` random commands (bends in ±0.9 on about half the motors; every other sample also
// scales the amplitudes by 0.3-1.3) and the stage-1 gait.
TurningReport measure_turning(const BodyPlan& plan, const SimConfig& sim, int samples, uint64_t seed,
                              ThreadPool* pool = nullptr);

}  // namespace evo
