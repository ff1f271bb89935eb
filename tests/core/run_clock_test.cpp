#include "core/run_clock.h"

#include <gtest/gtest.h>

namespace evo {
namespace {

TEST(RunClock, CountsOnlyTheTimeSpentRunning) {
  const RunClock::Time t0{};
  auto at = [&](double s) {
    return t0 + std::chrono::duration_cast<RunClock::Time::duration>(std::chrono::duration<double>(s));
  };
  RunClock c;
  EXPECT_EQ(c.seconds(at(5.0)), 0.0);  // never started
  c.set_running(true, at(1.0));
  EXPECT_DOUBLE_EQ(c.seconds(at(3.5)), 2.5);
  c.set_running(true, at(3.0));  // already running: the stretch keeps its start
  c.set_running(false, at(4.0));
  EXPECT_DOUBLE_EQ(c.seconds(at(4.0)), 3.0);
  EXPECT_DOUBLE_EQ(c.seconds(at(100.0)), 3.0);  // a pause does not count
  c.set_running(false, at(50.0));
  c.set_running(true, at(60.0));
  EXPECT_DOUBLE_EQ(c.seconds(at(62.0)), 5.0);
}

}  // namespace
}  // namespace evo
