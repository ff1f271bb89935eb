#include "core/thread_pool.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>
#include <sched.h>

namespace evo {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (size_t n : {size_t(0), size_t(1), size_t(7), size_t(1000)}) {
      std::vector<std::atomic<int>> hits(n);
      pool.parallel_for(n, [&](size_t i) { hits[i].fetch_add(1); });
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "n " << n << " i " << i;
    }
  }
}

TEST(ThreadPool, UsesSeveralThreadsAndRunsTheStartHookInEach) {
  std::atomic<int> started{0};
  ThreadPool pool(3, [&] { started.fetch_add(1); });
  std::mutex m;
  std::set<std::thread::id> ids;
  std::atomic<int> inside{0}, most{0};
  pool.parallel_for(60, [&](size_t) {
    const int now = inside.fetch_add(1) + 1;
    int seen = most.load();
    while (now > seen && !most.compare_exchange_weak(seen, now)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    inside.fetch_sub(1);
    std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(started.load(), 3);
  EXPECT_GE(ids.size(), 2u);
  EXPECT_LE(ids.size(), 3u);
  EXPECT_GE(most.load(), 2);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);  // the caller only waits
}

TEST(ThreadPool, RethrowsTheFirstErrorAndStaysUsable) {
  ThreadPool pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.parallel_for(100,
                                 [&](size_t i) {
                                   ran.fetch_add(1);
                                   if (i == 3) throw std::runtime_error("item 3");
                                   std::this_thread::sleep_for(std::chrono::microseconds(500));
                                 }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 100);  // the rest were skipped
  std::atomic<int> after{0};
  pool.parallel_for(10, [&](size_t) { after.fetch_add(1); });
  EXPECT_EQ(after.load(), 10);
}

TEST(ThreadPool, SerialisesConcurrentCallers) {
  ThreadPool pool(2);
  std::atomic<int> total{0};
  std::thread a([&] {
    for (int k = 0; k < 20; ++k) pool.parallel_for(10, [&](size_t) { total.fetch_add(1); });
  });
  std::thread b([&] {
    for (int k = 0; k < 20; ++k) pool.parallel_for(5, [&](size_t) { total.fetch_add(1); });
  });
  a.join();
  b.join();
  EXPECT_EQ(total.load(), 20 * 10 + 20 * 5);
}

TEST(ThreadPool, DefaultIsEveryCore) {
  ThreadPool pool;
  EXPECT_EQ(pool.size(), ThreadPool::default_threads());
  EXPECT_GE(ThreadPool::default_threads(), 1);
}

// mpirun binds each rank to a core, taskset and containers to a few: "every core" is those.
TEST(ThreadPool, DefaultCountsOnlyTheCoresThisProcessIsBoundTo) {
  cpu_set_t all;
  ASSERT_EQ(sched_getaffinity(0, sizeof all, &all), 0);
  EXPECT_EQ(ThreadPool::default_threads(), CPU_COUNT(&all));
  int first = 0;
  while (!CPU_ISSET(first, &all)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  const int bound = ThreadPool::default_threads();
  ASSERT_EQ(sched_setaffinity(0, sizeof all, &all), 0);
  EXPECT_EQ(bound, 1);
}

}  // namespace
}  // namespace evo
