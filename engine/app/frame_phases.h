#pragma once
// Where a frame's time goes: the wall time of each phase of every frame (the UI, the tank's
// hand-off, each render pass, the swap ...), so a breakdown can say what a typical frame and
// what the slow ones spend it on. Times in, text out; no clock, no GL.
#include <cstddef>
#include <string>
#include <vector>

namespace evo {

class FramePhases {
 public:
  explicit FramePhases(std::vector<std::string> names);

  // Starts a frame's row of zeros; add() before the first begin_frame() is dropped.
  void begin_frame();
  // Adds to phase `phase` of the current frame (a phase may be timed in several pieces).
  void add(int phase, double seconds);

  size_t frames() const { return rows_.size(); }
  const std::string& name(int phase) const { return names_[size_t(phase)]; }
  // One frame's total over its phases, s.
  double total(size_t frame) const;
  double at(size_t frame, int phase) const { return rows_[frame][size_t(phase)]; }

  struct Summary {
    size_t frames = 0;
    size_t slow = 0;                // frames in the slowest share
    std::vector<double> median;     // per phase, s
    std::vector<double> slow_mean;  // per phase, the mean over the slowest frames, s
    double median_total = 0.0;
    double slow_mean_total = 0.0;
  };
  // Frames [from, frames()): per phase its median, and its mean over the slowest `share` of
  // those frames by total (at least one frame), which says what the slow frames do more of.
  Summary summarise(size_t from, double share = 0.01) const;
  // Summary as two lines: "median ... ms: name x, ..." and "slowest 1 % ...".
  std::string report(size_t from, double share = 0.01) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace evo
