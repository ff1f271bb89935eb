#include "dist/eval_threads.h"

#include <chrono>

#include "core/thread_pool.h"
#include "sim/ode_context.h"

namespace evo::dist {

EvalThreads::EvalThreads(int threads) {
  if (threads <= 0) threads = ThreadPool::default_threads();
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { loop(); });
}

EvalThreads::~EvalThreads() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void EvalThreads::submit(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  ready_.notify_one();
}

void EvalThreads::loop() {
  ensure_ode_thread();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    ready_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
    if (tasks_.empty()) return;  // stopping, and everything submitted is done
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    lock.unlock();
    task();  // tasks catch their own exceptions: they report them as results
    lock.lock();
  }
}

void Doorbell::ring() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    rung_ = true;
  }
  cv_.notify_all();
}

void Doorbell::wait(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return rung_; });
  rung_ = false;
}

}  // namespace evo::dist
