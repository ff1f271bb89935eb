#include "core/thread_pool.h"

#include <algorithm>

#include <sched.h>

namespace evo {

int ThreadPool::default_threads() {
  // The cores this process may run on: fewer than the machine's when it is bound to some
  // (taskset, a container's CPU set, mpirun binding each rank to a core).
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads, std::function<void()> on_thread_start)
    : on_thread_start_(std::move(on_thread_start)) {
  if (threads <= 0) threads = default_threads();
  workers_.reserve(size_t(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::parallel_for(size_t n, const std::function<void(size_t)>& fn) {
  if (n == 0) return;
  std::lock_guard<std::mutex> call(call_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  fn_ = &fn;
  count_ = n;
  next_ = 0;
  finished_ = 0;
  error_ = nullptr;
  work_ready_.notify_all();
  work_done_.wait(lock, [&] { return finished_ == count_; });
  fn_ = nullptr;
  count_ = next_ = finished_ = 0;
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void ThreadPool::worker_loop() {
  if (on_thread_start_) on_thread_start_();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [&] { return stopping_ || next_ < count_; });
    if (stopping_) return;
    const size_t i = next_++;
    const std::function<void(size_t)>* fn = fn_;
    lock.unlock();
    std::exception_ptr err;
    try {
      (*fn)(i);
    } catch (...) {
      err = std::current_exception();
    }
    lock.lock();
    if (err) {
      if (!error_) error_ = err;
      // Skip what is left: count the unstarted items as finished.
      finished_ += count_ - next_;
      next_ = count_;
    }
    if (++finished_ == count_) work_done_.notify_all();
  }
}

}  // namespace evo
