#include "app/frame_stats.h"

#include <algorithm>
#include <cmath>

namespace evo {

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  const size_t n = samples.size();
  size_t rank = size_t(std::ceil(q * double(n)));  // 1-based nearest rank
  rank = std::clamp<size_t>(rank, 1, n);
  std::nth_element(samples.begin(), samples.begin() + long(rank - 1), samples.end());
  return samples[rank - 1];
}

void FrameTimes::add(double seconds) {
  if (samples_.size() >= keep_) samples_.erase(samples_.begin());
  samples_.push_back(seconds);
}

double FrameTimes::recent_mean(size_t n) const {
  n = std::min(n, samples_.size());
  if (n == 0) return 0.0;
  double s = 0.0;
  for (size_t i = samples_.size() - n; i < samples_.size(); ++i) s += samples_[i];
  return s / double(n);
}

}  // namespace evo
