// The threads a rank evaluates on while its main thread talks to the other ranks.
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "dist/eval_threads.h"

namespace {

using namespace evo::dist;
using Clock = std::chrono::steady_clock;

TEST(EvalThreads, RunEverySubmittedTaskOnTheirOwnThreadsAndTheDestructorWaitsForThem) {
  std::atomic<int> ran{0};
  std::mutex m;
  std::set<std::thread::id> ids;
  {
    EvalThreads threads(3);
    EXPECT_EQ(threads.size(), 3);
    for (int i = 0; i < 50; ++i)
      threads.submit([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        {
          std::lock_guard<std::mutex> lock(m);
          ids.insert(std::this_thread::get_id());
        }
        ++ran;
      });
  }
  EXPECT_EQ(ran.load(), 50);
  EXPECT_LE(ids.size(), 3u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);
}

TEST(Doorbell, ARingMadeBeforeTheWaitEndsItAtOnceAndNoRingWaitsTheTimeOut) {
  Doorbell bell;
  bell.ring();
  auto t0 = Clock::now();
  bell.wait(5.0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 1.0);
  t0 = Clock::now();
  bell.wait(0.05);  // the ring was used up
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - t0).count(), 0.045);
  std::thread ringer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    bell.ring();
  });
  t0 = Clock::now();
  bell.wait(5.0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 2.0);
  ringer.join();
}

}  // namespace
