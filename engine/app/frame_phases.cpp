#include "app/frame_phases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "app/frame_stats.h"

namespace evo {

FramePhases::FramePhases(std::vector<std::string> names) : names_(std::move(names)) {}

void FramePhases::begin_frame() { rows_.emplace_back(names_.size(), 0.0); }

void FramePhases::add(int phase, double seconds) {
  if (rows_.empty() || phase < 0 || phase >= int(names_.size())) return;
  rows_.back()[size_t(phase)] += seconds;
}

double FramePhases::total(size_t frame) const {
  const std::vector<double>& r = rows_[frame];
  return std::accumulate(r.begin(), r.end(), 0.0);
}

FramePhases::Summary FramePhases::summarise(size_t from, double share) const {
  Summary s;
  const size_t n_phases = names_.size();
  s.median.assign(n_phases, 0.0);
  s.slow_mean.assign(n_phases, 0.0);
  from = std::min(from, rows_.size());
  s.frames = rows_.size() - from;
  if (s.frames == 0) return s;
  std::vector<double> column(s.frames), totals(s.frames);
  for (size_t p = 0; p < n_phases; ++p) {
    for (size_t i = 0; i < s.frames; ++i) column[i] = rows_[from + i][p];
    s.median[p] = quantile(column, 0.5);
  }
  for (size_t i = 0; i < s.frames; ++i) totals[i] = total(from + i);
  s.median_total = quantile(totals, 0.5);
  // The slowest frames by total; ties broken by frame order, so the choice is repeatable.
  std::vector<size_t> order(s.frames);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return totals[a] > totals[b]; });
  s.slow = std::clamp<size_t>(size_t(std::ceil(share * double(s.frames))), 1, s.frames);
  for (size_t k = 0; k < s.slow; ++k) {
    const std::vector<double>& r = rows_[from + order[k]];
    for (size_t p = 0; p < n_phases; ++p) s.slow_mean[p] += r[p] / double(s.slow);
    s.slow_mean_total += totals[order[k]] / double(s.slow);
  }
  return s;
}

std::string FramePhases::report(size_t from, double share) const {
  const Summary s = summarise(from, share);
  std::string out;
  char buf[96], head[96];
  auto line = [&](double whole, const std::vector<double>& parts) {
    std::snprintf(buf, sizeof buf, "%s %.2f ms:", head, 1e3 * whole);
    out += buf;
    for (size_t p = 0; p < names_.size(); ++p) {
      std::snprintf(buf, sizeof buf, "%s %s %.2f", p ? "," : "", names_[p].c_str(), 1e3 * parts[p]);
      out += buf;
    }
    out += "\n";
  };
  std::snprintf(head, sizeof head, "  phases of %zu frames, median of each, total", s.frames);
  line(s.median_total, s.median);
  std::snprintf(head, sizeof head, "  the slowest %zu frames, mean of each, total", s.slow);
  line(s.slow_mean_total, s.slow_mean);
  return out;
}

}  // namespace evo
