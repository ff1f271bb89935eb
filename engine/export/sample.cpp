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
  out.config.physics = options.physics;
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
  // Candidate loops start at any key of the first search_periods periods after settling (or
  // at the first key only) and last 1..kMaxSwimCycles periods.
  const int starts = options.search_periods > 0 ? options.search_periods * keys : 1;
  std::vector<std::vector<PartPose>> world;
  std::vector<glm::dvec3> com;
  for (int k = 0; k < starts + kMaxSwimCycles * keys; ++k) {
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
  // How far the body's shape m periods after key `from` is from its shape at `from`, once
  // the net displacement is undone: metres (largest pivot gap) and radians (largest turn).
  auto gap = [&](int from, int m, double* metres, double* radians) {
    const Rigid undo = torso_frame(from) * torso_frame(from + m * keys).inverse();
    *metres = *radians = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const PartPose end = undo * world[size_t(from + m * keys)][i];
      *metres = std::max(*metres, glm::length(end.translation - world[size_t(from)][i].translation));
      *radians = std::max(*radians, rotation_angle(end.rotation, world[size_t(from)][i].rotation));
    }
  };
  const double length = body_length(plan);
  // Each start's best loop (choose_swim_cycles), then the first start that closes within 10 %
  // of the best of all: a gait that repeats closes from any start and keeps the first; an
  // irregular one (motors saturated against the water) gets the start where it jumps least.
  struct Candidate {
    int cycles = 1;
    double score = 0.0;
    std::array<double, kMaxSwimCycles + 1> gap_m{}, gap_rad{};
  };
  std::vector<Candidate> candidates(static_cast<size_t>(starts));
  double best = std::numeric_limits<double>::infinity();
  for (int from = 0; from < starts; ++from) {
    Candidate& c = candidates[size_t(from)];
    std::vector<double> score(kMaxSwimCycles + 1, 0.0);
    for (int m = 1; m <= kMaxSwimCycles; ++m) {
      gap(from, m, &c.gap_m[size_t(m)], &c.gap_rad[size_t(m)]);
      score[size_t(m)] = c.gap_m[size_t(m)] / length + c.gap_rad[size_t(m)];
    }
    c.cycles = options.cycles > 0 ? std::min(options.cycles, kMaxSwimCycles) : choose_swim_cycles(score);
    c.score = score[size_t(c.cycles)];
    best = std::min(best, c.score);
  }
  int start = 0;
  while (candidates[size_t(start)].score > 1.1 * best + kSwimClosureSlack) ++start;
  out.cycles = candidates[size_t(start)].cycles;
  out.gap_m = candidates[size_t(start)].gap_m;
  out.gap_rad = candidates[size_t(start)].gap_rad;
  out.first_step += start * out.stride;
  world.erase(world.begin(), world.begin() + start);
  com.erase(com.begin(), com.begin() + start);
  const Rigid b0 = torso_frame(0);
  const int last = out.cycles * keys;
  out.loop_error_m = out.gap_m[size_t(out.cycles)];
  out.loop_error_rad = out.gap_rad[size_t(out.cycles)];
  world.resize(size_t(last) + 1);
  com.resize(size_t(last) + 1);

  const Rigid g_local = b0.inverse() * torso_frame(last);
  glm::dquat g_rot = g_local.rotation;
  if (g_rot.w < 0.0) g_rot = -g_rot;  // the short way round
  auto undo_motion = [&](int k) {     // G(s)^-1 in world coordinates, s = k / last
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
  if (out.loop_error_m > kSpreadLoopGapAbove) spread_loop_gap(plan, &clip);
  clip.poses.back() = clip.poses.front();
  return out;
}

void spread_loop_gap(const BodyPlan& plan, Clip* clip) {
  const size_t last = clip->poses.size() - 1, n = plan.parts.size();
  if (last < 1) return;
  // Joint-space poses: each part relative to its parent (the root in the clip's frame).
  auto local = [&](const std::vector<PartPose>& key, size_t i) {
    const int p = plan.parts[i].parent;
    return p < 0 ? key[i] : key[size_t(p)].inverse() * key[i];
  };
  // What turns each part's last local pose into its first, about the part's own pivot; a
  // child's pivot sits on its parent's axis in both, so the translation is only the joint's
  // tiny give and connections stay closed at every key.
  std::vector<Rigid> gap(n);
  for (size_t i = 0; i < n; ++i) {
    gap[i] = local(clip->poses[last], i).inverse() * local(clip->poses[0], i);
    if (gap[i].rotation.w < 0.0) gap[i].rotation = -gap[i].rotation;  // the short way round
  }
  const double span = clip->times[last] - clip->times[0];
  for (size_t k = 1; k <= last; ++k) {
    const double s = (clip->times[k] - clip->times[0]) / span;
    std::vector<PartPose>& key = clip->poses[k];
    std::vector<PartPose> locals(n);
    for (size_t i = 0; i < n; ++i) locals[i] = local(key, i);
    for (size_t i = 0; i < n; ++i) {
      const Rigid part_of_gap{glm::slerp(glm::dquat(1, 0, 0, 0), gap[i].rotation, s), gap[i].translation * s};
      const Rigid moved = locals[i] * part_of_gap;
      const int p = plan.parts[i].parent;
      key[i] = p < 0 ? moved : key[size_t(p)] * moved;  // parents come first: already moved
    }
  }
}

}  // namespace evo::exporter
