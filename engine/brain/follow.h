#pragma once
// Stage 2 driving a stage-1 creature along a path (Shim & Kim 2005, §7; docs/stage2.md): the
// network, sampled once per controller cycle, modulates every motor's stage-1 controller by an
// amplitude scale s and a time warp p, and sets the cycle's duration D. Within a cycle, at
// phase τ = (t - t_0)/D:
//   ω_k(t) = m_k · r_k · (2π/D) · s_k · U_k(w(τ, p_k) + φ_k) · w'(τ, p_k)
// (m the DOF's mirror sign, Swimmer::motor_sign; r joint range; φ the stage-1 phase gene if
// the body uses it). With s = 1, p = 0 and D = D0 this is exactly the stage-1 drive (Swimmer::drive_controllers); the
// warp factor w' makes the joint's angle follow the warped stage-1 motion (brain/warp.h).
//
// Decisions where the paper is silent:
// - The network runs once at the start of each cycle, fed back the outputs that drove the
//   cycle just ended. (Running it every step and sampling at cycle starts would make the
//   feedback loop an oscillator whose state at the sample depends on the time step.)
// - v is the centre of mass velocity at the cycle start. Internal forces cancel in it, so it
//   changes only by drag and is smooth within a stroke; it is sampled at the same phase of
//   every cycle anyway.
// - Tracking and the fitness terms: brain/tracker.h. The run ends at the path's end: once the
//   closest point is the path's last point.
#include <memory>
#include <optional>
#include <vector>

#include "brain/follow_fitness.h"
#include "brain/network.h"
#include "brain/path.h"
#include "brain/target.h"
#include "brain/torso.h"
#include "brain/tracker.h"
#include "sim/swimmer.h"

namespace evo {

struct FollowParams {
  SimConfig sim;
  double lookahead_time = 1.0;    // s: the plane through the tip of v·1 s (paper)
  double min_lookahead_bl = 1.0;  // body lengths (brain/target.h)
  // Heading failure beyond this distance from the path. Two body lengths: a creature that
  // far off has lost the path (a turn of a 1-2 m swimmer is a few body lengths wide), and the
  // aim is to stay within half a body length.
  double heading_failure_bl = 2.0;
  // Beyond the paper, for training (brain/trainer.h): a run that falls more than
  // kPaceSlackBl body lengths behind a pace line moving along the path at min_pace times the
  // straight-line speed fails like one that strays. Without it a brain that stays at the
  // start is never a failure, and on a fast body, whose every early try at moving strays,
  // the GA breeds exactly that (docs/training.md, Fast bodies). 1/3 is the benchmark's own
  // pace: `course` gives a path 3x the stage-1 time. 0: off (the paper; `follow`, `course`).
  double min_pace = 0.0;
  FollowFitnessParams fitness;
};

inline constexpr double kPaceSlackBl = 1.5;

// A creature set up on a path, shared read-only by every run on it.
struct FollowCourse {
  Path path;
  BodyPlan plan;  // placed at the path's start, forward along the first segment
  int torso = 0;
  double body_length = 1.0;     // m
  double straight_speed = 0.0;  // m/s, the probe's (relative fitness, brain/follow_fitness.h)
  int dof = 0;
  // What placing the creature on another path needs (course_on_path).
  BodyPlan rest_plan;
  glm::dvec3 forward{0.0, 0.0, 1.0};
};

// Probes the rest plan (brain/torso.h) and places it at the path's start.
FollowCourse make_course(const BodyPlan& rest_plan, const Path& path, const SimConfig& sim = {});
FollowCourse make_course(const BodyPlan& rest_plan, const CreatureProbe& probe, const Path& path);
// The same creature placed at the start of `path` (no new probe).
FollowCourse course_on_path(const FollowCourse& course, const Path& path);

class PathFollower {
 public:
  // `brain` may be null: the stage-1 gait unmodulated. Both must outlive the follower.
  PathFollower(const FollowCourse& course, const Network* brain, const FollowParams& params = {});

  // One time step: a new cycle (network) if one is due, motor targets, physics, tracking.
  // Returns false once the swimmer has blown up.
  bool step();

  const Swimmer& swimmer() const { return swimmer_; }
  const FollowCourse& course() const { return course_; }
  double time() const { return swimmer_.time(); }
  const PathPoint& closest() const { return tracker_.closest(); }  // d_min = closest().distance
  const HeadingTarget& target() const { return tracker_.target(); }
  const CycleCommand& command() const { return command_; }
  const std::vector<double>& outputs() const { return outputs_; }  // last network outputs
  // Motor targets of the current step (tests: a bend output's push).
  const std::vector<double>& motor_targets() const { return targets_; }
  int cycles() const { return cycles_; }
  double progress() const { return tracker_.progress(); }
  bool reached_end() const { return tracker_.reached_end(); }
  // Terms of S(t) for the last step.
  double along_speed() const { return tracker_.along_speed(); }                  // v_t, m/s
  double target_acceleration() const { return tracker_.target_acceleration(); }  // a_T, m/s²
  // Steering to a point instead of the path's heading target (brain/target_follower.h): from
  // the next cycle on the network is fed `point` (world, m) as T; nullopt: the path's again.
  void steer_to(const std::optional<glm::dvec3>& point) { steer_point_ = point; }
  const PathTracker& tracker() const { return tracker_; }
  const std::vector<double>& inputs() const { return inputs_; }  // what the network saw last

 private:
  void start_cycle();
  void compute_motor_targets();

  const FollowCourse& course_;
  const Network* brain_;
  FollowParams params_;
  Swimmer swimmer_;
  double base_period_;
  double cycle_start_ = 0.0;
  int cycles_ = 0;
  CycleCommand command_;
  std::vector<double> outputs_;
  std::vector<double> targets_;
  std::vector<double> inputs_;
  std::vector<char> rudder_;  // per DOF: its bend sets the angle (layout rudder, brain/network.h)
  PathTracker tracker_;
  std::optional<glm::dvec3> steer_point_;
};

struct FollowRunOptions {
  double seconds = 15.0;      // T
  double check_time = 1e300;  // t_c: heading failures are checked while t <= t_c
  bool stop_at_end = true;
};

struct FollowResult {
  double fitness = 0.0;
  FollowGroup group = FollowGroup::Normal;
  double seconds = 0.0;  // simulated time t_a
  int steps = 0;
  double mean_distance = 0.0;  // m, time average of d_min
  double max_distance = 0.0;   // m
  double progress = 0.0;       // share of the path's length reached, 0-1
  bool reached_end = false;
  // Farther than the heading-failure distance at some time after t_c, where it was not
  // checked: the run stays Normal but did not keep to the path all along (brain/trainer.h).
  bool strayed = false;
  bool blew_up() const { return group == FollowGroup::BlowUp; }
  bool heading_failure() const { return group == FollowGroup::HeadingFailure; }
};

// One run. Blow-ups always stop the run; heading failures only while t <= check_time.
FollowResult run_follow(const FollowCourse& course, const Network* brain, const FollowParams& params,
                        const FollowRunOptions& options);

}  // namespace evo
