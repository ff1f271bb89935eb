#include "evolve/score_reuse.h"

#include <cmath>

namespace evo {

namespace {
template <class T>
void put(std::string& key, const T& value) {
  key.append(reinterpret_cast<const char*>(&value), sizeof value);
}
}  // namespace

std::string phenotype_key(const BodyPlan& plan) {
  std::string key;
  key.reserve(plan.parts.size() * 256);
  put(key, plan.period);
  put(key, plan.phase_offsets);
  put(key, plan.parts.size());
  for (const PartPlan& p : plan.parts) {
    // Field by field, not the struct: padding bytes are not part of the body.
    put(key, p.parent);
    put(key, p.length);
    put(key, p.radius);
    for (int a = 0; a < 3; ++a) put(key, p.start[a]);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) put(key, p.rotation[c][r]);
    if (p.parent < 0) continue;  // the root has no joint
    put(key, p.joint);
    put(key, p.mirror_sign);
    put(key, p.max_torque);
    for (int d = 0; d < dof_count(p.joint); ++d) {
      const MotorProgram& m = p.motor[size_t(d)];
      put(key, p.range[size_t(d)]);
      put(key, m.curve.count);
      for (int k = 0; k < m.curve.count; ++k) put(key, m.curve.points[size_t(k)]);
      if (plan.phase_offsets) put(key, m.phase);
    }
  }
  return key;
}

bool rescore(const SwimScore& earlier, const SwimTrial& trial, SwimScore* out) {
  if (std::isnan(earlier.check_fitness)) {
    // The run never passed the check: a blow-up at or before it ends every run of this body
    // there, whatever the threshold. Anything else (a score without the check recorded) is
    // unknown.
    if (!earlier.blew_up || earlier.steps > cutoff_step(trial)) return false;
    *out = earlier;
    return true;
  }
  if (trial.cutoff_threshold > 0.0 && earlier.check_fitness < trial.cutoff_threshold) {
    // swim_trial's cut-off, replayed: it stops at the check with the fitness so far.
    SwimScore cut;
    cut.fitness = earlier.check_fitness;
    cut.check_fitness = earlier.check_fitness;
    cut.cut_off = true;
    cut.steps = cutoff_step(trial);
    *out = cut;
    return true;
  }
  if (earlier.cut_off) return false;  // it would go on past where the earlier run stopped
  *out = earlier;
  return true;
}

}  // namespace evo
