#pragma once
// Wall time to whole simulation steps, for creatures simulated live (the creature on stage,
// the tank's generation, the pointer mode, the race): time is added each pass and handed out
// in steps of dt, at most a budget of steps a pass.
#include <algorithm>

namespace evo {

class StepClock {
 public:
  // Starts a pass with `seconds` more to simulate (negative counts as none).
  void add(double seconds) {
    pending_ += std::max(seconds, 0.0);
    steps_ = 0;
  }
  // Takes the next step of dt if one is due and the pass has budget left.
  bool take(double dt, int max_steps) {
    // The tolerance keeps 0.5 s from being 49.9999 steps of 0.01 s in floating point.
    if (pending_ < dt * (1.0 - 1e-9) || steps_ >= max_steps) return false;
    pending_ -= dt;
    ++steps_;
    return true;
  }
  // Ends a pass and returns its steps. Time beyond the step budget is dropped: after a stall
  // the creature goes on smoothly instead of racing to catch up.
  int finish(double dt, int max_steps) {
    if (steps_ >= max_steps) pending_ = std::min(pending_, dt);
    return steps_;
  }
  int steps() const { return steps_; }  // taken in this pass
  void reset() { pending_ = 0.0; }      // nothing pending (a restart)

 private:
  double pending_ = 0.0;
  int steps_ = 0;
};

}  // namespace evo
