#pragma once
// How tightly a body turns under a few constant commands: stage 1's steering term (not the
// paper's; docs/stage1.md, Steering) and the measurement behind `evoquarium turns`
// (brain/turning.h). A stage-2 brain steers only as tightly as some command of its outputs
// turns the body, and the paper's stage 1 rewards straight swimming alone: measured on the
// kept populations of seven cost-budget runs, none of 420 bodies turned tighter than 18.8 body
// lengths on its worse side. The term makes stage 1 breed bodies a brain can steer.
//
// A command holds a brain's outputs still: per DOF an amplitude output a (scale 1 + a) and a
// bend b, the period and timing unchanged (Swimmer::drive_controllers(scale, bend)). A body
// swims from rest under it; from the settle time on, its centre of mass is read every
// kTurnSampleSeconds in the frame that turns its straight-swim direction onto +z (water has no
// preferred direction, so this is the body placed on a path's start, brain/placement.h), and
// the turn is the heading change about +y over time.
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "sim/body_plan.h"
#include "sim/sim_config.h"

namespace evo {

inline constexpr double kTurnSampleSeconds = 0.5;
inline constexpr double kMinTurnSpeedBl = 0.3;    // a turn counts only while moving ...
inline constexpr double kMaxTurnClimbDeg = 20.0;  // ... and level: a dive or a spin is no turn

// A steady turn read from centre-of-mass samples `interval_s` apart (headings about +y).
struct TurnTrack {
  double speed_bl_per_s = 0.0;                                 // path length / time
  double yaw_deg_per_s = 0.0;                                  // > 0 turns left (about +y), < 0 right
  double climb_deg = 0.0;                                      // net climb of the displacement
  double radius_bl = std::numeric_limits<double>::infinity();  // speed / |yaw rate|
  bool counts() const;                                         // moving and level (above)
};
TurnTrack turn_track(const std::vector<glm::dvec3>& com, double interval_s, double body_length);

// A constant command in a brain's output units (brain/network.h): amplitude outputs a
// (scale 1 + a) and bends, one per DOF.
struct SteerCommand {
  std::vector<double> amplitude, bend;
};
// Random command i of stream `seed`: bends in ±0.9 on about half the motors; odd i also
// scale every amplitude by 0.3-1.3. The same draws for every body of a DOF count.
SteerCommand steer_command(int dof, uint64_t seed, int i);

// Stage 1's commands come in pairs, command i/2 of the stream and (odd i) the same with every
// bend negated: a body that turns one way under a bend should have the chance to turn the other
// way under the opposite one. (Random draws alone gave swift, 0.80 / 0.86 BL each way from 120
// commands, 6.5 / 1682 BL from 6.)
SteerCommand paired_steer_command(int dof, uint64_t seed, int i);

// The commands every stage-1 steering probe uses: fixed, so that evolution selects bodies that
// some held output turns, the way a brain will drive them.
inline constexpr uint64_t kSteerCommandSeed = 0x5734'4552ULL;

inline constexpr int kMaxSteerSamples = 1000;

struct SteerTrial {
  double radius_bl = 0.0;       // the aim: a turn this tight, BL; <= 0 turns the term off ...
  double speed_bl = 1.0;        // ... swum this fast, BL/s
  int samples = 6;              // commands tried
  double seconds = 6.0;         // each from rest ...
  double settle_seconds = 2.0;  // ... measured from here on
  // The factor's exponent (steer_factor). 0.5 lets straight speed still count; 1 makes a turn
  // twice as fast worth a body twice as fast (docs/stage1.md, Steering: the sqrt form bred
  // bodies that turn at 14-16 deg/s, a fast-turning body 50-57).
  double power = 0.5;
};

inline constexpr double kMaxSteerPower = 4.0;

struct SteerScore {
  double left_bl = std::numeric_limits<double>::infinity();  // tightest counted turn each way
  double right_bl = std::numeric_limits<double>::infinity();
  double left = 0.0, right = 0.0;  // each side's best turn_score
  double worse_bl() const { return left_bl > right_bl ? left_bl : right_bl; }
};

// How close a turn comes to the aim, in (0, 1]: min(1, aim radius / radius) · min(1, speed /
// aim speed). Speed counts because a brain that must slow to a crawl to turn cannot follow a
// path at pace: with radius alone, a 150 × 60 run bred a body turning 1.7-2.7 BL each way at
// 0.33-0.36 BL/s, 0.75 BL/s straight.
double turn_score(const TurnTrack& t, const SteerTrial& aim);

// The turn under one command, read in the frame taking `forward` (world, unit) onto +z.
TurnTrack turn_under(const BodyPlan& plan, const SimConfig& sim, const glm::dvec3& forward, const SteerCommand& c,
                     double seconds, double settle_seconds);

// The trial's commands, tightest counted turn each way.
SteerScore steer_probe(const BodyPlan& plan, const SimConfig& sim, const glm::dvec3& forward, const SteerTrial& t);

// The radius no body is charged beyond, so one that does not turn still ranks by its speed.
inline constexpr double kSteerCapBl = 100.0;
inline constexpr double kMaxSteerSpeedBl = 100.0;

// The fitness factor (the worse side's best turn_score)^power, the score at least aim radius /
// kSteerCapBl (a side without a counted turn): 1 when each way some command turns at the aim.
// With the default power 0.5 straight speed still counts: half the score costs 29 %, not 50 %.
double steer_factor(const SteerScore& s, const SteerTrial& aim);

}  // namespace evo
