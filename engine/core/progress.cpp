#include "core/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>

namespace evo {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0.0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t < 60) std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  return buf;
}

double estimate_remaining(double elapsed, double start, double done, double total) {
  const double made = done - start;
  if (!(made > 0.0) || !(elapsed >= 0.0)) return -1.0;
  return std::max(0.0, total - done) * elapsed / made;
}

std::string progress_line(const std::string& label, double done, double total, double eta, const std::string& status,
                          int width) {
  const double frac = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
  const int filled = int(std::floor(frac * width + 1e-9));
  std::string line = label;
  if (!line.empty()) line += ' ';
  line += '[';
  line.append(size_t(filled), '#');
  line.append(size_t(width - filled), '.');
  line += ']';
  char buf[96];
  std::snprintf(buf, sizeof buf, " %ld/%ld %3d%% ETA %s", long(std::floor(done + 1e-9)), long(std::lround(total)),
                int(std::floor(frac * 100.0 + 1e-9)), format_duration(eta).c_str());
  line += buf;
  if (!status.empty()) line += "  " + status;
  return line;
}

ProgressBar::ProgressBar(std::string label, double total, double start, std::FILE* out, Mode mode)
    : label_(std::move(label)),
      total_(total),
      start_(start),
      out_(out),
      terminal_(mode == Mode::Terminal || (mode == Mode::Auto && ::isatty(::fileno(out)))),
      printed_units_(long(std::floor(start))),
      t0_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

double ProgressBar::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

double ProgressBar::eta_seconds(double done) const { return estimate_remaining(elapsed(), start_, done, total_); }

void ProgressBar::update(double done, const std::string& status) {
  const double now = elapsed();
  if (terminal_) {
    const bool complete = done >= total_;
    if (!complete && last_draw_ >= 0.0 && now - last_draw_ < 0.1) return;
    last_draw_ = now;
    int width = 30;
    winsize ws{};
    int columns = 100;
    if (::ioctl(::fileno(out_), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) columns = ws.ws_col;
    std::string line = progress_line(label_, done, total_, eta_seconds(done), status, width);
    if (int(line.size()) >= columns) line.resize(size_t(std::max(columns - 1, 0)));
    // \r back to the start, ESC[2K clears the old line (it may have been longer).
    std::fprintf(out_, "\r\033[2K%s", line.c_str());
    std::fflush(out_);
    line_open_ = true;
  } else {
    const long units = long(std::floor(done + 1e-9));
    if (units <= printed_units_) return;
    printed_units_ = units;
    std::fprintf(out_, "%s\n", progress_line(label_, done, total_, eta_seconds(done), status).c_str());
    std::fflush(out_);
  }
}

void ProgressBar::finish() {
  if (line_open_) {
    std::fputc('\n', out_);
    std::fflush(out_);
    line_open_ = false;
    last_draw_ = -1.0;
  }
}

}  // namespace evo
