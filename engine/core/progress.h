#pragma once
// A terminal progress bar with an estimated time to completion. On a terminal it redraws one
// line in place; when the output is a file or a pipe (CI logs) it prints a plain line each
// time a whole unit (e.g. a generation) completes, so logs stay readable.
#include <chrono>
#include <cstdio>
#include <string>

namespace evo {

class ProgressBar {
 public:
  enum class Mode { Auto, Terminal, Plain };  // Auto: Terminal if isatty(out)

  // `total` units (e.g. generations); `start` units already done before this run (a resumed
  // run), which the ETA does not count as work done at this run's speed.
  ProgressBar(std::string label, double total, double start = 0.0, std::FILE* out = stderr, Mode mode = Mode::Auto);
  ~ProgressBar();  // ends the line in place on a terminal

  // `done` units are complete (fractions allowed: 3.5 = half way through the fourth unit);
  // `status` is shown after the bar (e.g. "best 12.3"). On a terminal at most ~10 redraws a
  // second (always when done reaches total); plain mode prints when floor(done) grows.
  void update(double done, const std::string& status = {});
  // Ends the in-place line (plain mode: nothing to do). Further updates start a new line.
  void finish();

  bool terminal() const { return terminal_; }
  double eta_seconds(double done) const;

 private:
  double elapsed() const;

  std::string label_;
  double total_, start_;
  std::FILE* out_;
  bool terminal_;
  bool line_open_ = false;
  long printed_units_ = -1;
  double last_draw_ = -1.0;
  std::chrono::steady_clock::time_point t0_;
};

// "42s", "3m05s", "2h07m": short durations for a progress line. Negative or non-finite: "?".
std::string format_duration(double seconds);

// Remaining time from progress made at a steady rate: (total - done) · elapsed / (done -
// start); negative ("unknown") until some progress has been made.
double estimate_remaining(double elapsed, double start, double done, double total);

// One progress line: "label [#####.....]  12/100  12%  ETA 3m05s  status", the bar `width`
// characters wide.
std::string progress_line(const std::string& label, double done, double total, double eta, const std::string& status,
                          int width = 30);

}  // namespace evo
