#pragma once
// How tightly a body can turn: the control authority a stage-2 brain has to work with, measured
// before training so a user (and the project) can choose a body that steers (docs/training.md,
// Fast bodies). A brain can only turn a body as tightly as some command makes it turn, so the
// body is driven by constant network outputs (output biases only: the same amplitude scales,
// warps, period and bends every cycle) drawn at random, and the tightest steady turn each way
// is kept:
// - each sample swims kTurnSeconds from rest; the turn is measured from kTurnSettleSeconds on,
//   from the centre of mass every kTurnSampleSeconds: heading change (about the world's up,
//   the axis the path placement keeps up) over time, path length over time;
// - a sample counts only if it keeps moving (>= kMinTurnSpeedBl BL/s) and level (its net
//   climb within kMaxTurnClimbDeg), so a dive or a spin in place is not called a turn;
// - radius = speed / yaw rate, in body lengths.
// Deterministic: sample i's outputs come from stream_seed(seed, i); a pool changes nothing.
#include <cstdint>
#include <vector>

#include "sim/body_plan.h"
#include "sim/sim_config.h"

namespace evo {

class ThreadPool;

inline constexpr double kTurnSeconds = 10.0;
inline constexpr double kTurnSettleSeconds = 2.0;
inline constexpr double kTurnSampleSeconds = 0.5;
inline constexpr double kMinTurnSpeedBl = 0.3;
inline constexpr double kMaxTurnClimbDeg = 20.0;

struct TurnSample {
  std::vector<double> outputs;  // the constant network outputs (brain/network.h, layout bend)
  double speed_bl_per_s = 0.0;  // path length / time
  double yaw_deg_per_s = 0.0;   // > 0 turns left (about +y), < 0 right
  double climb_deg = 0.0;       // net climb of the displacement
  double radius_bl = 0.0;       // speed / |yaw rate|; infinity when it does not turn
  bool counts() const;          // moving and level (above)
};

struct TurningReport {
  double body_length_m = 0.0;
  TurnSample straight;     // all outputs 0: the stage-1 gait
  TurnSample left, right;  // the tightest counted turn each way (radius infinity if none)
  int samples = 0;
};

// The constant-output sample: outputs.size() must be 3 * dof + 1.
TurnSample measure_turn(const BodyPlan& plan, const SimConfig& sim, const std::vector<double>& outputs);

// `samples` random commands (bends in ±0.9 on about half the motors; every other sample also
// scales the amplitudes by 0.3-1.3) and the stage-1 gait.
TurningReport measure_turning(const BodyPlan& plan, const SimConfig& sim, int samples, uint64_t seed,
                              ThreadPool* pool = nullptr);

}  // namespace evo
