// The frame-phase breakdown: medians per phase, and what the slowest frames spend.
#include <gtest/gtest.h>

#include "app/frame_phases.h"

namespace evo {
namespace {

TEST(FramePhases, MediansPerPhaseAndTheSlowestFramesMean) {
  FramePhases p({"draw", "swap"});
  p.add(0, 5.0);  // before any frame: dropped
  EXPECT_EQ(p.frames(), 0u);
  // 99 frames of draw 10 + swap 20 (in two pieces), and one of draw 10 + swap 200.
  for (int i = 0; i < 100; ++i) {
    p.begin_frame();
    p.add(0, 10.0);
    p.add(1, i == 42 ? 150.0 : 15.0);
    p.add(1, i == 42 ? 50.0 : 5.0);
    p.add(7, 1.0);  // no such phase: ignored
  }
  ASSERT_EQ(p.frames(), 100u);
  EXPECT_EQ(p.total(0), 30.0);
  EXPECT_EQ(p.total(42), 210.0);
  const FramePhases::Summary s = p.summarise(0);
  EXPECT_EQ(s.frames, 100u);
  EXPECT_EQ(s.slow, 1u);  // 1 % of 100
  EXPECT_EQ(s.median[0], 10.0);
  EXPECT_EQ(s.median[1], 20.0);
  EXPECT_EQ(s.median_total, 30.0);
  EXPECT_EQ(s.slow_mean[0], 10.0);  // the slow frame was slow in its swap
  EXPECT_EQ(s.slow_mean[1], 200.0);
  EXPECT_EQ(s.slow_mean_total, 210.0);

  // From frame 43 on, the spike is gone; with a share of 10 %, six frames are the slowest.
  const FramePhases::Summary late = p.summarise(43, 0.1);
  EXPECT_EQ(late.frames, 57u);
  EXPECT_EQ(late.slow, 6u);
  EXPECT_EQ(late.slow_mean[1], 20.0);
  EXPECT_EQ(p.summarise(500).frames, 0u);

  const std::string text = p.report(0);
  EXPECT_NE(text.find("phases of 100 frames, median of each, total 30000.00 ms: draw 10000.00, swap 20000.00"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("the slowest 1 frames, mean of each, total 210000.00 ms"), std::string::npos) << text;
}

}  // namespace
}  // namespace evo
