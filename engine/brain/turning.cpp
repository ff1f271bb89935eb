#include "brain/turning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "brain/follow.h"
#include "brain/network.h"
#include "brain/path.h"
#include "core/thread_pool.h"

namespace evo {

namespace {

// A network whose outputs are `outputs` whatever its inputs: one hidden unit, every weight 0
// but the output biases, σ(b) = o.
Network constant_network(int dof, const std::vector<double>& outputs) {
  const NetworkShape shape{dof, 1, BrainLayout::Bend};
  std::vector<double> w(shape.weight_count(), 0.0);
  const size_t output_rows = size_t(shape.inputs());  // W1 is 1 × I
  for (size_t k = 0; k < outputs.size(); ++k) w[output_rows + k * 2 + 1] = 2.0 * std::atanh(outputs[k]);
  return Network(shape, std::move(w));
}

// The course every sample of a body swims: placed once, forward along a long straight (the
// path only orients the body; nothing fails on it).
FollowCourse turning_course(const BodyPlan& plan, const SimConfig& sim) {
  const CreatureProbe probe = probe_creature(plan, sim);
  const double length = std::min(100.0 * probe.body_length, 900.0);
  return make_course(plan, probe, make_path({glm::dvec3(0.0), glm::dvec3(0.0, 0.0, length)}, "straight"));
}

TurnSample turn_on_course(const FollowCourse& course, const SimConfig& sim, const std::vector<double>& outputs) {
  TurnSample t;
  t.outputs = outputs;
  const Network net = constant_network(course.dof, outputs);
  FollowParams params;
  params.sim = sim;
  PathFollower follower(course, &net, params);
  const int every = std::max(1, int(std::lround(kTurnSampleSeconds / sim.dt)));
  const int steps = int(std::lround(kTurnSeconds / sim.dt));
  const int settle = int(std::lround(kTurnSettleSeconds / sim.dt));
  std::vector<glm::dvec3> com;
  for (int s = 1; s <= steps; ++s) {
    if (!follower.step()) return t;  // blew up: counts for nothing (speed 0)
    if (s >= settle && (s - settle) % every == 0) com.push_back(follower.swimmer().centre_of_mass());
  }
  static_cast<TurnTrack&>(t) = turn_track(com, every * sim.dt, course.body_length);
  return t;
}

}  // namespace

TurnSample measure_turn(const BodyPlan& plan, const SimConfig& sim, const std::vector<double>& outputs) {
  return turn_on_course(turning_course(plan, sim), sim, outputs);
}

TurningReport measure_turning(const BodyPlan& plan, const SimConfig& sim, int samples, uint64_t seed,
                              ThreadPool* pool) {
  const int n = plan.dof();
  const size_t outputs = size_t(3 * n + 1);
  std::vector<std::vector<double>> commands(size_t(samples) + 1, std::vector<double>(outputs, 0.0));
  for (int i = 0; i < samples; ++i) {
    const SteerCommand c = steer_command(n, seed, i);
    std::vector<double>& o = commands[size_t(i) + 1];
    for (size_t k = 0; k < size_t(n); ++k) {
      o[k] = c.amplitude[k];
      o[size_t(2 * n + 1) + k] = c.bend[k];
    }
  }
  const FollowCourse course = turning_course(plan, sim);  // one probe for every sample
  std::vector<TurnSample> results(commands.size());
  auto run = [&](size_t i) { results[i] = turn_on_course(course, sim, commands[i]); };
  if (pool) pool->parallel_for(results.size(), run);
  else
    for (size_t i = 0; i < results.size(); ++i) run(i);
  TurningReport r;
  r.body_length_m = body_length(plan);
  r.samples = samples;
  r.straight = results[0];
  r.left.radius_bl = r.right.radius_bl = std::numeric_limits<double>::infinity();
  r.quickest_left.radius_bl = r.quickest_right.radius_bl = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < results.size(); ++i) {
    const TurnSample& t = results[i];
    if (!t.counts()) continue;
    const bool left = t.yaw_deg_per_s > 0.0;
    TurnSample& tightest = left ? r.left : r.right;
    if (t.radius_bl < tightest.radius_bl) tightest = t;
    TurnSample& quickest = left ? r.quickest_left : r.quickest_right;
    if (std::isinf(quickest.radius_bl) || std::fabs(t.yaw_deg_per_s) > std::fabs(quickest.yaw_deg_per_s)) quickest = t;
  }
  return r;
}

}  // namespace evo
