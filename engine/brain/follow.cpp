#include "brain/follow.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "brain/placement.h"
#include "brain/warp.h"
#include "sim/controller.h"

namespace evo {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

FollowCourse make_course(const BodyPlan& rest_plan, const CreatureProbe& probe, const Path& path) {
  FollowCourse c;
  c.path = path;
  c.plan = place_at_path_start(rest_plan, probe.forward, path);
  c.torso = probe.torso;
  c.body_length = probe.body_length;
  c.straight_speed = probe.speed;
  c.dof = rest_plan.dof();
  c.rest_plan = rest_plan;
  c.forward = probe.forward;
  return c;
}

FollowCourse course_on_path(const FollowCourse& course, const Path& path) {
  FollowCourse c = course;
  c.path = path;
  c.plan = place_at_path_start(course.rest_plan, course.forward, path);
  return c;
}

FollowCourse make_course(const BodyPlan& rest_plan, const Path& path, const SimConfig& sim) {
  return make_course(rest_plan, probe_creature(rest_plan, sim), path);
}

PathFollower::PathFollower(const FollowCourse& course, const Network* brain, const FollowParams& params)
    : course_(course),
      brain_(brain),
      params_(params),
      swimmer_(course.plan, params.sim),
      base_period_(course.plan.period),
      tracker_(course.path, {course.body_length, params.lookahead_time, params.min_lookahead_bl},
               swimmer_.centre_of_mass(), swimmer_.centre_of_mass_velocity()) {
  outputs_.assign(size_t(brain_ ? brain_->shape().outputs() : 2 * course_.dof + 1), 0.0);
  targets_.assign(size_t(course_.dof), 0.0);
  rudder_.assign(size_t(course_.dof), 0);
  if (brain_ && brain_->shape().holds_rudders()) {
    size_t k = 0;
    for (size_t i = 1; i < course_.plan.parts.size(); ++i)
      for (int d = 0; d < dof_count(course_.plan.parts[i].joint); ++d, ++k)
        rudder_[k] = is_flat(course_.plan.parts[i].motor[size_t(d)].curve);
  }
  command_ = neutral_command(course_.dof, base_period_);
  start_cycle();
}

void PathFollower::start_cycle() {
  ++cycles_;
  if (!brain_) return;  // stays neutral: the stage-1 gait
  const PartState torso = swimmer_.part(course_.torso);
  const glm::dmat3 to_local = glm::transpose(torso.rotation);
  const double bl = course_.body_length;
  const glm::dvec3 v = to_local * tracker_.velocity() / bl;
  const glm::dvec3 target = steer_point_ ? *steer_point_ : tracker_.target().point.point;
  const glm::dvec3 t = to_local * (target - tracker_.com()) / bl;
  const double v3[3] = {v.x, v.y, v.z}, t3[3] = {t.x, t.y, t.z};
  double p3[3] = {t.x, t.y, t.z};  // steering to a point: the point is its own preview
  if (brain_->shape().previews() && !steer_point_) {
    const HeadingTarget& h = tracker_.target();
    const glm::dvec3 p =
        to_local * (point_at_arc(course_.path, h.point.arc + kPreviewArcBl * bl).point - tracker_.com()) / bl;
    p3[0] = p.x, p3[1] = p.y, p3[2] = p.z;
  }
  network_inputs(v3, t3, brain_->shape().previews() ? p3 : nullptr, outputs_, inputs_);
  std::vector<double> out(outputs_.size());
  brain_->evaluate(inputs_.data(), out.data());
  outputs_ = std::move(out);
  command_ = decode_outputs(outputs_, course_.dof, base_period_);
}

void PathFollower::compute_motor_targets() {
  const BodyPlan& plan = swimmer_.plan();
  const double tau = std::clamp((swimmer_.time() - cycle_start_) / command_.period, 0.0, 1.0);
  const double rate = 2.0 * kPi / command_.period;
  const bool any_rudder = std::find(rudder_.begin(), rudder_.end(), 1) != rudder_.end();
  const std::vector<double> angles = any_rudder ? swimmer_.joint_angles() : std::vector<double>{};
  size_t k = 0;
  for (size_t i = 1; i < plan.parts.size(); ++i) {
    const PartPlan& p = plan.parts[i];
    for (int d = 0; d < dof_count(p.joint); ++d, ++k) {
      if (rudder_[k]) {  // network.h, layout rudder: a servo to the angle b · r
        const double lag = command_.period / kRudderLagCycles;
        targets_[k] = (p.range[size_t(d)] * command_.bend[k] - angles[k]) / lag;
        continue;
      }
      const double phase = plan.phase_offsets ? p.motor[size_t(d)].phase : 0.0;
      const double warp = command_.warp[k];
      const double u = controller_value(p.motor[size_t(d)].curve, time_warp(tau, warp) + phase);
      targets_[k] =
          swimmer_.motor_sign(int(k)) * p.range[size_t(d)] * rate * command_.scale[k] * u * time_warp_rate(tau, warp);
      if (!command_.bend.empty()) targets_[k] += p.range[size_t(d)] * rate * command_.bend[k];  // network.h
    }
  }
}

bool PathFollower::step() {
  if (swimmer_.blown_up()) return false;
  if (swimmer_.time() >= cycle_start_ + command_.period) {
    cycle_start_ += command_.period;
    start_cycle();
  }
  compute_motor_targets();
  swimmer_.set_motor_targets(targets_.data());
  if (!swimmer_.step()) return false;
  tracker_.update(swimmer_.centre_of_mass(), swimmer_.centre_of_mass_velocity(), params_.sim.dt);
  return true;
}

FollowResult run_follow(const FollowCourse& course, const Network* brain, const FollowParams& params,
                        const FollowRunOptions& options) {
  PathFollower follower(course, brain, params);
  const FitnessScale scale = fitness_scale(course.body_length, course.straight_speed);
  FollowFitnessMeter meter(params.fitness, scale);
  FollowResult r;
  const int steps = std::max(0, int(std::lround(options.seconds / params.sim.dt)));
  const double failure_distance = params.heading_failure_bl * course.body_length;
  const double pace = params.min_pace * scale.speed;  // m/s
  const double slack = kPaceSlackBl * course.body_length, path_length = course.path.length();
  double distance_time = 0.0;
  for (int s = 0; s < steps; ++s) {
    // A blown-up step's state is garbage (possibly NaN): it is not measured.
    if (!follower.step()) {
      r.group = FollowGroup::BlowUp;
      break;
    }
    const double d = follower.closest().distance;
    meter.add(d, follower.along_speed(), follower.target_acceleration(), params.sim.dt);
    distance_time += d * params.sim.dt;
    r.max_distance = std::max(r.max_distance, d);
    const bool behind = pace > 0.0 && follower.progress() * path_length + slack < pace * follower.time();
    if (d > failure_distance || behind) {
      if (follower.time() <= options.check_time) {
        r.group = FollowGroup::HeadingFailure;
        break;
      }
      r.strayed = true;
    }
    if (options.stop_at_end && follower.reached_end()) break;
  }
  r.steps = follower.swimmer().steps();
  r.seconds = follower.time();
  r.mean_distance = meter.time() > 0.0 ? distance_time / meter.time() : 0.0;
  r.progress = follower.progress();
  r.reached_end = follower.reached_end();
  r.fitness = meter.score(r.group, steps * params.sim.dt);
  return r;
}

}  // namespace evo
