#pragma once
// Dynamic resolution: picks the fraction of the window the 3D scene is drawn at from the
// measured frame times, so frames stay near a budget when the renderer (or the machine) is
// slow. Frame times in, scale out; no GL. The renderer only reads the scale.
#include <cstddef>
#include <vector>

namespace evo {

struct GovernorSettings {
  double budget_s = 1.0 / 30.0;  // the frame time to stay under (30 frames/s)
  float floor = 0.33f;           // the lowest scale
  float ceiling = 1.0f;          // the highest: the renderer's default for this GL
  // Scales are multiples of this (besides floor and ceiling), so render targets change only
  // at a step; at 1280x720 a multiple of 0.05 is a whole number of pixels both ways.
  float quantum = 0.05f;
  int window = 30;  // frames whose median is judged (one slow frame is not load)
  // A band around the budget where nothing changes, so a steady signal never oscillates:
  // step down when the median is over budget * over; step up one quantum when it has been
  // under budget * under for `hold` frames in a row. 0.75 leaves room for the next quantum
  // (a step up from 0.4 costs (0.45/0.4)^2 = 1.27 times the pixels).
  double over = 1.10;  // also: a 30 Hz vsync's 33.3 ms frames are not over
  double under = 0.75;
  int hold = 90;  // about 3 s at 30 frames/s
  // A step up that is stepped down again within 2 windows failed: the next wait is 4 times
  // longer, up to this (a minute at 30 frames/s); one that holds resets it to `hold`.
  int max_hold = 1800;
};

class ResolutionGovernor {
 public:
  // Starts at the ceiling. A floor above the ceiling is taken as the ceiling (no range).
  explicit ResolutionGovernor(GovernorSettings settings = {});

  // Adds one frame's wall time (seconds); returns the scale for the next frame.
  float add_frame(double seconds);

  float scale() const { return scale_; }
  int changes() const { return changes_; }
  int frames_since_change() const { return frames_since_change_; }
  const GovernorSettings& settings() const { return s_; }

 private:
  float level_below(float target) const;  // the highest level at or under target, >= floor
  float level_above(float scale) const;   // the next level up, <= ceiling
  void change_to(float scale);

  GovernorSettings s_;
  float scale_;
  std::vector<double> recent_;  // frame times since the last change, the newest `window`
  size_t next_ = 0;             // where the next one goes once recent_ is full
  int fast_run_ = 0;            // frames in a row with the median under budget * under
  int hold_;
  int since_up_ = -1;  // frames since a step up still on probation (-1: none)
  int frames_since_change_ = 0;
  int changes_ = 0;
};

}  // namespace evo
