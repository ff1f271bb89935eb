#include "app/resolution_governor.h"

#include <algorithm>
#include <cmath>

#include "app/frame_stats.h"

namespace evo {

namespace {
constexpr float kEps = 1e-4f;  // float slack when comparing scales with levels
}

ResolutionGovernor::ResolutionGovernor(GovernorSettings settings) : s_(settings) {
  s_.ceiling = std::max(s_.ceiling, 0.01f);
  s_.floor = std::clamp(s_.floor, 0.01f, s_.ceiling);
  s_.quantum = std::max(s_.quantum, 0.01f);
  s_.window = std::max(s_.window, 1);
  s_.hold = std::max(s_.hold, 1);
  s_.max_hold = std::max(s_.max_hold, s_.hold);
  scale_ = s_.ceiling;
  hold_ = s_.hold;
  recent_.reserve(size_t(s_.window));
}

float ResolutionGovernor::level_below(float target) const {
  if (target >= s_.ceiling - kEps) return s_.ceiling;
  const float level = std::floor(target / s_.quantum + kEps) * s_.quantum;
  return std::max(level, s_.floor);
}

float ResolutionGovernor::level_above(float scale) const {
  const float level = (std::floor(scale / s_.quantum + kEps) + 1.0f) * s_.quantum;
  return std::min(level, s_.ceiling);
}

void ResolutionGovernor::change_to(float scale) {
  scale_ = scale;
  ++changes_;
  // Frames drawn at the old scale say nothing about the new one.
  recent_.clear();
  next_ = 0;
  fast_run_ = 0;
  frames_since_change_ = 0;
}

float ResolutionGovernor::add_frame(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return scale_;
  ++frames_since_change_;
  if (since_up_ >= 0 && ++since_up_ > 2 * s_.window) {
    since_up_ = -1;  // the step up held
    hold_ = s_.hold;
  }
  if (recent_.size() < size_t(s_.window)) {
    recent_.push_back(seconds);
  } else {
    recent_[next_] = seconds;
    next_ = (next_ + 1) % recent_.size();
  }
  if (recent_.size() < size_t(s_.window)) return scale_;

  const double median = quantile(recent_, 0.5);
  if (median > s_.budget_s * s_.over) {
    fast_run_ = 0;
    if (scale_ <= s_.floor + kEps) return scale_;
    // Pixels cost about scale^2: aim where this median would meet the budget. Fixed costs
    // (the UI, the present pass) make that guess high, so it takes more steps, never fewer.
    const float target = scale_ * float(std::sqrt(s_.budget_s / median));
    const float lower = std::min(level_below(target), level_below(scale_ - s_.quantum + kEps));
    if (since_up_ >= 0) hold_ = std::min(4 * hold_, s_.max_hold);  // the step up failed
    since_up_ = -1;
    change_to(lower);
  } else if (median < s_.budget_s * s_.under && scale_ < s_.ceiling - kEps) {
    if (++fast_run_ >= hold_) {
      change_to(level_above(scale_));
      since_up_ = 0;
    }
  } else {
    fast_run_ = 0;
  }
  return scale_;
}

}  // namespace evo
