#include "export/sample.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <stdexcept>

#include "brain/torso.h"

namespace evo::exporter {

namespace {

double rotation_angle(const glm::dquat& a, const glm::dquat& b) {
  const double d = std::min(1.0, std::abs(glm::dot(a, b)));
  return 2.0 * std::acos(d);
}

// The rotation that maps the orthonormal frame (x, y, z) onto the world axes.
glm::dquat frame_to_axes(const glm::dvec3& x, const glm::dvec3& y, const glm::dvec3& z) {
  return glm::normalize(glm::quat_cast(glm::transpose(glm::dmat3(x, y, z))));
}

}  // namespace

int choose_swim_cycles(const std::vector<double>& score) {
  int best = 1;
  for (int m = 2; m < int(score.size()); ++m)
    if (score[size_t(m)] < score[size_t(best)]) best = m;
  // The shortest loop that closes about as well as the best one: a gait that repeats every
  // period also repeats every two, and the shorter clip is the one wanted.
  for (int m = 1; m < best; ++m)
    if (score[size_t(m)] <= 2.0 * score[size_t(best)] + kSwimClosureSlack) return m;
  return best;
}

std::vector<PartPose> part_poses(const Swimmer& s) {
  std::vector<PartPose> out;
  out.reserve(size_t(s.part_count()));
  for (int i = 0; i < s.part_count(); ++i) {
    const PartState st = s.part(i);
    out.push_back(pose_from_centre(st.position, st.rotation, s.plan().parts[size_t(i)].length));
  }
  return out;
}

void swim_timing(double period, double fps, double max_dt, double* dt, int* stride, int* keys) {
  const int min_steps = int(std::ceil(period / max_dt - 1e-9));
  const int wanted_keys = std::max(4, int(std::lround(period * fps)));
  const int s = std::max(1, int(std::lround(double(min_steps) / wanted_keys)));
  const int k = (min_steps + s - 1) / s;  // ceil, so dt stays <= max_dt
  *stride = s;
  *keys = k;
  *dt = period / double(s * k);
}

SwimSample sample_swim(const BodyPlan& plan, const SwimSampling& options) {
  SwimSample out;
  int keys = 0;
  swim_timing(plan.period, options.fps, options.max_dt, &out.config.dt, &out.stride, &keys);
  const int steps_per_period = out.stride * keys;
  out.first_step = std::max(0, options.settle_periods) * steps_per_period;
  out.config.drag_model = options.drag;

  Swimmer sim(plan, out.config);
  auto advance = [&](int steps) {
    for (int i = 0; i < steps; ++i) {
      sim.drive_controllers();
      if (!sim.step())
        throw std::runtime_error("the creature's simulation blew up (" + sim.blowup_reason() +
                                 ") at t = " + std::to_string(sim.time()) + " s");
    }
  };
  advance(out.first_step);

  const size_t n = plan.parts.size();
  std::vector<std::vector<PartPose>> world;
  std::vector<glm::dvec3> com;
  for (int k = 0; k <= kMaxSwimCycles * keys; ++k) {
    if (k > 0) advance(out.stride);
    world.push_back(part_poses(sim));
    com.push_back(sim.centre_of_mass());
  }
  // The torso as stage 2 finds it (brain/torso.h, with its usual step), so the swim and the
  // follow clips and the brain all name the same part.
  out.torso = probe_creature(plan).torso;

  // The torso's centre-and-axes frame at a key. Its motion between the first and the last
  // key is the loop's net displacement G, written in the first frame so it turns about the body.
  auto torso_frame = [&](int k) {
    const PartPose& p = world[size_t(k)][size_t(out.torso)];
    const double half = 0.5 * plan.parts[size_t(out.torso)].length;
    return Rigid{p.rotation, p.translation + (p.rotation * glm::dvec3(0, 0, half))};
  };
  const Rigid b0 = torso_frame(0);
  // How far the body's shape at the end of m periods is from its shape at the start, once
  // the net displacement is undone: metres (largest pivot gap) and radians (largest turn).
  auto& gap_m = out.gap_m;
  auto& gap_rad = out.gap_rad;
  std::vector<double> score(kMaxSwimCycles + 1, 0.0);
  for (int m = 1; m <= kMaxSwimCycles; ++m) {
    const Rigid undo = b0 * torso_frame(m * keys).inverse();
    for (size_t i = 0; i < n; ++i) {
      const PartPose end = undo * world[size_t(m * keys)][i];
      gap_m[size_t(m)] = std::max(gap_m[size_t(m)], glm::length(end.translation - world[0][i].translation));
      gap_rad[size_t(m)] = std::max(gap_rad[size_t(m)], rotation_angle(end.rotation, world[0][i].rotation));
    }
    score[size_t(m)] = gap_m[size_t(m)] / body_length(plan) + gap_rad[size_t(m)];
  }
  out.cycles = options.cycles > 0 ? std::min(options.cycles, kMaxSwimCycles) : choose_swim_cycles(score);
  const int last = out.cycles * keys;
  out.loop_error_m = gap_m[size_t(out.cycles)];
  out.loop_error_rad = gap_rad[size_t(out.cycles)];
  world.resize(size_t(last) + 1);
  com.resize(size_t(last) + 1);

  const Rigid g_local = b0.inverse() * torso_frame(last);
  glm::dquat g_rot = g_local.rotation;
  if (g_rot.w < 0.0) g_rot = -g_rot;  // the short way round
  auto undo_motion = [&](int k) {      // G(s)^-1 in world coordinates, s = k / last
    const double s = double(k) / last;
    const Rigid gs{glm::slerp(glm::dquat(1, 0, 0, 0), g_rot, s), g_local.translation * s};
    return (b0 * gs * b0.inverse()).inverse();
  };

  // The creature's own axes: forward along the net displacement (or the torso's axis for a
  // creature that goes nowhere), up as close to the torso's y as forward allows.
  const glm::dvec3 travel = com.back() - com.front();
  const glm::dvec3 torso_z = b0.rotation * glm::dvec3(0, 0, 1);
  const glm::dvec3 forward = glm::length(travel) > 1e-6 ? glm::normalize(travel) : torso_z;
  glm::dvec3 up = b0.rotation * glm::dvec3(0, 1, 0);
  up -= forward * glm::dot(up, forward);
  if (glm::length(up) < 1e-3) {
    up = b0.rotation * glm::dvec3(1, 0, 0);
    up -= forward * glm::dot(up, forward);
  }
  up = glm::normalize(up);
  const glm::dvec3 right = glm::cross(up, forward);
  Rigid axes{frame_to_axes(right, up, forward), glm::dvec3(0.0)};

  glm::dvec3 mean_com(0.0);
  for (int k = 0; k < last; ++k) mean_com += axes.apply(undo_motion(k).apply(com[size_t(k)]));
  axes.translation = -mean_com / double(last);

  Clip& clip = out.clip;
  clip.name = "swim";
  for (int k = 0; k <= last; ++k) {
    const Rigid to_clip = axes * undo_motion(k);
    std::vector<PartPose> key;
    key.reserve(n);
    for (const PartPose& p : world[size_t(k)]) key.push_back(to_clip * p);
    clip.times.push_back(k == last ? out.cycles * plan.period : double(k * out.stride) * out.config.dt);
    clip.poses.push_back(std::move(key));
    clip.to_clip.push_back(to_clip);
  }
  clip.poses.back() = clip.poses.front();
  return out;
}

}  // namespace evo::exporter
