// Frame-time statistics for the status line.
#include "app/frame_stats.h"

#include <gtest/gtest.h>

namespace evo {
namespace {

TEST(FrameStats, NearestRankQuantiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(quantile(v, 0.5), 50.0);
  EXPECT_EQ(quantile(v, 0.99), 99.0);
  EXPECT_EQ(quantile(v, 1.0), 100.0);
  EXPECT_EQ(quantile(v, 0.0), 1.0);
  EXPECT_EQ(quantile({}, 0.5), 0.0);
  FrameTimes t(3);
  for (double s : {1.0, 2.0, 3.0, 4.0}) t.add(s);
  EXPECT_EQ(t.count(), 3u);  // keeps the last 3
  EXPECT_EQ(t.median(), 3.0);
  EXPECT_EQ(t.recent_mean(2), 3.5);
}

}  // namespace
}  // namespace evo
