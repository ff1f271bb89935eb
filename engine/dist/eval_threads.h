#pragma once
// Evaluation threads that take tasks one at a time while the caller's thread goes on talking
// to other ranks (ThreadPool::parallel_for would hold it until the batch is done). Each thread
// prepares ODE once, as the threaded evaluators' pools do. The destructor waits for the tasks
// already submitted.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace evo::dist {

class EvalThreads {
 public:
  explicit EvalThreads(int threads);  // <= 0: every core
  ~EvalThreads();
  EvalThreads(const EvalThreads&) = delete;
  EvalThreads& operator=(const EvalThreads&) = delete;

  int size() const { return int(threads_.size()); }
  void submit(std::function<void()> task);

 private:
  void loop();
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> tasks_;
  bool stopping_ = false;
};

// Wakes a thread that waits for something to do: the main loop of a rank, which otherwise
// polls for messages at a short period.
class Doorbell {
 public:
  void ring();
  // Returns at a ring (also one made since the last wait) or after `seconds`.
  void wait(double seconds);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool rung_ = false;
};

}  // namespace evo::dist
