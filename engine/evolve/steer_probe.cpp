#include "evolve/steer_probe.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "core/rng.h"
#include "core/rotation.h"
#include "sim/swimmer.h"

namespace evo {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

double wrapped(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace

bool TurnTrack::counts() const { return speed_bl_per_s >= kMinTurnSpeedBl && std::fabs(climb_deg) <= kMaxTurnClimbDeg; }

TurnTrack turn_track(const std::vector<glm::dvec3>& com, double interval_s, double body_length) {
  TurnTrack t;
  if (com.size() < 3) return t;
  double path = 0.0, turn = 0.0;
  for (size_t i = 1; i < com.size(); ++i) {
    const glm::dvec3 d = com[i] - com[i - 1];
    path += glm::length(d);
    if (i >= 2) {
      const glm::dvec3 e = com[i - 1] - com[i - 2];
      turn += wrapped(std::atan2(d.x, d.z) - std::atan2(e.x, e.z));
    }
  }
  const double seconds = double(com.size() - 1) * interval_s;
  const glm::dvec3 net_move = com.back() - com.front();
  t.speed_bl_per_s = path / seconds / body_length;
  t.yaw_deg_per_s = turn / (seconds - interval_s) * kDeg;  // headings span one interval less
  t.climb_deg = std::atan2(net_move.y, std::hypot(net_move.x, net_move.z)) * kDeg;
  if (std::fabs(t.yaw_deg_per_s) > 1e-9) t.radius_bl = t.speed_bl_per_s / (std::fabs(t.yaw_deg_per_s) / kDeg);
  return t;
}

SteerCommand steer_command(int dof, uint64_t seed, int i) {
  SteerCommand c;
  c.amplitude.assign(size_t(dof), 0.0);
  c.bend.assign(size_t(dof), 0.0);
  Rng rng(stream_seed(seed, uint64_t(i)));
  for (size_t k = 0; k < size_t(dof); ++k) {
    const double bend = rng.uniform(-0.9, 0.9);  // drawn always, so a sample's stream is fixed
    if (rng.chance(0.5)) c.bend[k] = bend;
    const double amplitude = rng.uniform(-0.7, 0.3);
    if (i % 2) c.amplitude[k] = amplitude;
  }
  return c;
}

SteerCommand paired_steer_command(int dof, uint64_t seed, int i) {
  SteerCommand c = steer_command(dof, seed, i / 2);
  if (i % 2)
    for (double& b : c.bend) b = -b;
  return c;
}

TurnTrack turn_under(const BodyPlan& plan, const SimConfig& sim, const glm::dvec3& forward, const SteerCommand& c,
                     double seconds, double settle_seconds) {
  Swimmer swimmer(plan, sim);
  std::vector<double> scale(c.amplitude.size());
  for (size_t k = 0; k < scale.size(); ++k) scale[k] = 1.0 + c.amplitude[k];
  const glm::dmat3 to_course = rotation_between(forward, glm::dvec3(0.0, 0.0, 1.0));
  const int every = std::max(1, int(std::lround(kTurnSampleSeconds / sim.dt)));
  const int steps = int(std::lround(seconds / sim.dt));
  const int settle = int(std::lround(settle_seconds / sim.dt));
  std::vector<glm::dvec3> com;
  for (int s = 1; s <= steps; ++s) {
    swimmer.drive_controllers(scale.data(), c.bend.data());
    if (!swimmer.step()) return {};  // blew up: no turn
    if (s >= settle && (s - settle) % every == 0) com.push_back(to_course * swimmer.centre_of_mass());
  }
  return turn_track(com, every * sim.dt, body_length(plan));
}

SteerScore steer_probe(const BodyPlan& plan, const SimConfig& sim, const glm::dvec3& forward, const SteerTrial& t) {
  SteerScore r;
  if (!(glm::length(forward) > 1e-9)) return r;  // no straight swim to turn from
  const glm::dvec3 f = glm::normalize(forward);
  for (int i = 0; i < t.samples; ++i) {
    const TurnTrack turn =
        turn_under(plan, sim, f, paired_steer_command(plan.dof(), kSteerCommandSeed, i), t.seconds, t.settle_seconds);
    if (!turn.counts()) continue;
    const bool left = turn.yaw_deg_per_s > 0.0;
    double& tightest = left ? r.left_bl : r.right_bl;
    tightest = std::min(tightest, turn.radius_bl);
    double& best = left ? r.left : r.right;
    best = std::max(best, turn_score(turn, t));
  }
  return r;
}

double turn_score(const TurnTrack& t, const SteerTrial& aim) {
  return std::min(1.0, aim.radius_bl / t.radius_bl) * std::min(1.0, t.speed_bl_per_s / aim.speed_bl);
}

double steer_factor(const SteerScore& s, const SteerTrial& aim) {
  if (aim.radius_bl <= 0.0) return 1.0;
  const double score = std::max(std::min(s.left, s.right), aim.radius_bl / kSteerCapBl);
  // sqrt as its own call: the default's factors (and the recorded runs) stay bit for bit.
  return aim.power == 0.5 ? std::sqrt(score) : std::pow(score, aim.power);
}

}  // namespace evo
