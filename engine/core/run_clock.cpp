#include "core/run_clock.h"

namespace evo {

namespace {
double between(RunClock::Time a, RunClock::Time b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

void RunClock::set_running(bool running, Time now) {
  if (running == running_) return;
  if (running_) banked_ += between(since_, now);
  running_ = running;
  since_ = now;
}

double RunClock::seconds(Time now) const { return banked_ + (running_ ? between(since_, now) : 0.0); }

}  // namespace evo
