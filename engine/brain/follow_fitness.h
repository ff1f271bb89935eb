#pragma once
// Stage-2 fitness (Shim & Kim 2005, §7.2; docs/stage2.md), lower is better:
//   f = ∫ ( k_1 d_min(t) - k_2 v_t(t) - k_3 a_T(t) ) dt,   k_1 = 0.1, k_2 = 2.0, k_3 = 1.0
// d_min the distance to the path, v_t the velocity along the path at the closest point, a_T
// the acceleration towards the current target. S(t) is the integrand.
//
// Three groups: normal; heading failure (too far from the path); blow-up (worst). A failure
// stops the run at t_a and scores  P + (1/t_a)∫S dt  (heading) or  Q + ... (blow-up).
// Decisions:
// - P = 1e4, Q = 1e5. A normal run's |f| stays far below P: |S| is a few units per second
//   (speeds of ~1 m/s, distances of metres) over runs of 10-20 s. The mean S of a failed run
//   is clamped to ±kFailureMeanClamp so that the last, exploding step of a blow-up (a_T of
//   thousands of m/s²) cannot move a failure into another group.
// - A heading failure also pays for failing early: P + mean S + K (1 - t_a/T), K = 100.
//   The paper's P + mean S does not say which failure lasted longer, and when a whole
//   generation fails (t_c grown past a turn the gait cannot take yet) selection is then blind
//   to the one thing that would help (measured: docs/stage2.md, Failure groups). K = 100
//   makes lasting 1 % of T longer worth one unit of mean S (|S| is a few units) and keeps
//   the groups apart:
//   normal << P - 1e3 <= heading failure <= P + 1e3 + K < Q - 1e3.
// - A normal run that reaches the path's end before the run time T stops there and scores
//   its integral scaled by T/t_a: as if it kept its average, so finishing early (being fast)
//   is never worse than swimming on.
// - Beyond the paper, off by default (k4 = 0): speed along the path counts only as much as
//   the creature is close to the path,
//     S += k4 · max(v_t, 0) · min(d_min / BL, 1)       (BL the body length)
//   so with k4 = k2 forward speed is worth k2 at the path and nothing from 1 BL off. The
//   paper's k1 d_min trades distance against time, not against progress: measured on the
//   darter with generated paths (docs/training.md), k1 = 0.1 leaves it 0.57 BL off the path
//   at 0.20 BL/s, and k1 = 1.0 makes it crawl (0.17 BL off at 0.06 BL/s): slowing down is
//   the cheapest way to stay close. Weighting progress by closeness rewards neither.
// - Beyond the paper, off by default (`train --fitness relative`): every term in the creature's own units,
//     d_min / BL,   v_t / V,   a_T · BL / V²      (V its straight-line speed, m/s)
//   so k1..k4 mean the same trade on a slow and a fast body. In metres the speed terms grow
//   with V and the distance term with BL: on a 3 m/s body k2 v_t outweighs k1 d_min 60 to 1
//   and the brain is paid to swim off the path at full speed (docs/training.md, Fast
//   bodies). V is floored at kMinReferenceSpeedBl BL/s: a body that barely moves would make
//   any drift look like full speed.
#include <string>

namespace evo {

struct FollowFitnessParams {
  double k1 = 0.1;                      // distance weight (paper, Table 1)
  double k2 = 2.0;                      // speed-along-the-path weight
  double k3 = 1.0;                      // acceleration-towards-the-target weight
  double k4 = 0.0;                      // speed along the path discounted by distance (above; not the paper's)
  double heading_penalty = 1.0e4;       // P
  double early_failure_weight = 100.0;  // K: a heading failure adds K (1 - t_a/T)
  double blowup_penalty = 1.0e5;        // Q
  bool relative = false;                // the terms in BL and shares of the straight speed (above)
};

inline constexpr double kMinReferenceSpeedBl = 0.05;  // BL/s

// What `relative` divides by: a body length and a speed.
struct FitnessScale {
  double body_length = 1.0;  // m
  double speed = 1.0;        // m/s, the straight-line speed (floored, above)
};
FitnessScale fitness_scale(double body_length, double straight_speed);

inline constexpr double kFailureMeanClamp = 1.0e3;

enum class FollowGroup { Normal = 0, HeadingFailure = 1, BlowUp = 2 };
const char* group_name(FollowGroup g);

// S(t); `scale` matters only with k4 (its body length) or `relative`.
double instantaneous_fitness(const FollowFitnessParams& k, double d_min, double v_t, double a_t,
                             const FitnessScale& scale = {});

// Integrates S over a run.
class FollowFitnessMeter {
 public:
  explicit FollowFitnessMeter(FollowFitnessParams params = {}, FitnessScale scale = {}) : k_(params), scale_(scale) {}
  void add(double d_min, double v_t, double a_t, double dt);
  double integral() const { return integral_; }
  double time() const { return time_; }
  double mean() const { return time_ > 0.0 ? integral_ / time_ : 0.0; }
  // The run's fitness in its group; `run_time` is T (a normal run that stopped early at
  // the path's end is scaled to it).
  double score(FollowGroup group, double run_time) const;

 private:
  FollowFitnessParams k_;
  FitnessScale scale_;
  double integral_ = 0.0;
  double time_ = 0.0;
};

// The growing check time (paper §7.2): failures are checked only while t <= t_c;
//   t_c(g+1) = T ((1 - α) N_g / P_size + α),  N_g the normal survivors of generation g.
double next_check_time(double run_time, double alpha, int normal_count, int population);

}  // namespace evo
