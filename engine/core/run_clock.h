#pragma once
// The time a background run has spent running, pauses excluded: what its estimate of the
// time left divides by. The caller says when it starts and stops and passes the time, so
// the clock holds no hidden state and tests can drive it with their own times.
#include <chrono>

namespace evo {

class RunClock {
 public:
  using Time = std::chrono::steady_clock::time_point;

  // Starts (running) or stops the clock at `now`; a call that changes nothing does nothing.
  void set_running(bool running, Time now);
  double seconds(Time now) const;

 private:
  double banked_ = 0.0;  // seconds of earlier running stretches
  bool running_ = false;
  Time since_{};  // start of the current stretch, while running
};

}  // namespace evo
