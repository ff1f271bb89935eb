#pragma once
// Frame-time statistics for the sandbox's overlay and its automation runs.
#include <cstddef>
#include <vector>

namespace evo {

// The q-quantile (0-1) of `samples` by the nearest-rank rule: the smallest sample with at
// least q of all samples at or below it. 0 for no samples.
double quantile(std::vector<double> samples, double q);

class FrameTimes {
 public:
  explicit FrameTimes(size_t keep = 100000) : keep_(keep) {}
  void add(double seconds);
  size_t count() const { return samples_.size(); }
  double median() const { return quantile(samples_, 0.5); }
  double p99() const { return quantile(samples_, 0.99); }
  // Mean of the last n samples (the overlay's "fps").
  double recent_mean(size_t n) const;
  const std::vector<double>& samples() const { return samples_; }

 private:
  size_t keep_;
  std::vector<double> samples_;
};

}  // namespace evo
