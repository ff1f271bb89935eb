#pragma once
// A small fixed pool of worker threads for data-parallel loops. Work items are handed out
// one at a time from a shared counter, so uneven items (a creature that blows up early next
// to one that swims the whole run) balance themselves. Results must be written by index:
// which thread runs which item is not deterministic, so nothing may depend on it.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace evo {

// The most threads a run may be given (--threads, the GUI's field); 0 means every core.
inline constexpr int kMaxThreads = 1024;

class ThreadPool {
 public:
  // threads <= 0 means default_threads(): the cores this process may run on. `on_thread_start`
  // runs once in each worker before its first item, e.g. evo::ensure_ode_thread.
  explicit ThreadPool(int threads = 0, std::function<void()> on_thread_start = {});
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()); }

  // Calls fn(i) for every i in [0, n) on the workers and returns when all are done. The first
  // exception thrown by any fn(i) is rethrown here (the remaining items are skipped). One
  // parallel_for at a time: calls from several threads are serialised.
  void parallel_for(size_t n, const std::function<void(size_t)>& fn);

  static int default_threads();

 private:
  void worker_loop();

  std::vector<std::thread> workers_;
  std::function<void()> on_thread_start_;
  std::mutex call_mutex_;  // serialises parallel_for callers

  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  const std::function<void(size_t)>* fn_ = nullptr;
  size_t count_ = 0;
  size_t next_ = 0;      // next item to hand out
  size_t finished_ = 0;  // items completed (or skipped after an error)
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace evo
