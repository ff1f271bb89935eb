#include "core/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace evo {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(format_duration(0.2), "0s");
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(7620), "2h07m");
  EXPECT_EQ(format_duration(-1), "?");
  EXPECT_EQ(format_duration(NAN), "?");
}

TEST(Progress, EstimatesRemainingTimeFromTheRateOfThisRun) {
  // 10 of 100 units in 5 s: 90 left at 2 units/s.
  EXPECT_DOUBLE_EQ(estimate_remaining(5.0, 0.0, 10.0, 100.0), 45.0);
  // Resumed at 40: the 40 done before do not count towards the rate.
  EXPECT_DOUBLE_EQ(estimate_remaining(5.0, 40.0, 50.0, 100.0), 25.0);
  EXPECT_LT(estimate_remaining(5.0, 40.0, 40.0, 100.0), 0.0);  // unknown yet
  EXPECT_DOUBLE_EQ(estimate_remaining(5.0, 0.0, 100.0, 100.0), 0.0);
}

TEST(Progress, LineShowsBarCountPercentAndEta) {
  EXPECT_EQ(progress_line("evolve", 25, 100, 185, "best 3.2", 8), "evolve [##......] 25/100  25% ETA 3m05s  best 3.2");
  EXPECT_EQ(progress_line("", 3.5, 7, -1, "", 4), "[##..] 3/7  50% ETA ?");
  EXPECT_EQ(progress_line("x", 7, 7, 0, "", 4), "x [####] 7/7 100% ETA 0s");
}

TEST(Progress, PlainOutputPrintsOneLinePerCompletedUnit) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("gen", 3, 0, f, ProgressBar::Mode::Auto);  // a file is not a terminal
    EXPECT_FALSE(bar.terminal());
    bar.update(0.5, "a");
    bar.update(1.0, "b");
    bar.update(1.7, "c");
    bar.update(3.0, "d");
  }
  const std::string out = contents(f);
  std::fclose(f);
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
  EXPECT_NE(out.find("1/3"), std::string::npos);
  EXPECT_NE(out.find("3/3 100%"), std::string::npos);
  EXPECT_NE(out.find("  d\n"), std::string::npos);
}

TEST(Progress, TerminalOutputRedrawsInPlace) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("gen", 2, 0, f, ProgressBar::Mode::Terminal);
    bar.update(0.5, "first");
    bar.update(0.6, "throttled");  // within 0.1 s of the last redraw: skipped
    bar.update(2.0, "done");       // completion always redraws
  }
  const std::string out = contents(f);
  std::fclose(f);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\r'), 2);
  EXPECT_EQ(out.find("throttled"), std::string::npos);
  EXPECT_NE(out.find("\r\033[2Kgen [#"), std::string::npos);
  EXPECT_EQ(out.back(), '\n');  // the line is ended when the bar goes away
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
}

}  // namespace
}  // namespace evo
