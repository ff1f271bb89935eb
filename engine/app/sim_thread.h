#pragma once
// A tank simulation on its own thread, paced by the wall clock, for the sandbox: the render
// loop posts commands (a new pointer target) and reads the latest published frame, and never
// waits for a simulation step. The worker makes the model first (a probe swim of a few thousand
// steps), then loops: apply the commands posted since the last pass, advance by the wall time
// that passed (times the speed), publish an immutable frame.
//
// A Model has: `int advance(double seconds, int max_steps)` (wall seconds already scaled by
// the speed; returns the steps run) and `Frame frame() const` (what the render loop shows).
// Only the worker touches the model; frames and commands cross under one mutex held for a
// pointer swap or a vector swap, never for a step.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace evo {

template <class Model>
class SimThread {
 public:
  using Frame = typename Model::Frame;
  using Factory = std::function<std::unique_ptr<Model>()>;
  using Command = std::function<void(Model&)>;

  // Starts the worker, which calls `make` (on the worker: it may take a while).
  explicit SimThread(Factory make, int max_steps = 40)
      : max_steps_(max_steps), thread_([this, m = std::move(make)] { run(m); }) {}
  ~SimThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  // Applied on the worker, in the order posted, before its next advance.
  void post(Command command) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      commands_.push_back(std::move(command));
    }
    wake_.notify_all();
  }
  // Playback rate (0 pauses); read by the worker at every pass.
  void set_speed(double speed) { speed_.store(speed); }

  // The latest frame; null until the model is made (or when making it failed).
  std::shared_ptr<const Frame> frame() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frame_;
  }
  // Why the model could not be made or stepped (empty: no failure).
  std::string error() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }
  // Passes the worker has run (tests wait on it instead of on the clock).
  long passes() const { return passes_.load(); }

 private:
  void run(const Factory& make) {
    std::unique_ptr<Model> model;
    try {
      model = make();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
      return;
    }
    using clock = std::chrono::steady_clock;
    auto last = clock::now();
    std::vector<Command> batch;  // the commands taken this pass
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // About a simulation step of 10 ms a pass; a posted command wakes it at once.
        wake_.wait_for(lock, std::chrono::milliseconds(8), [&] { return stop_ || !commands_.empty(); });
        if (stop_) return;
        batch.swap(commands_);
      }
      try {
        for (Command& c : batch) c(*model);
        batch.clear();
        const auto now = clock::now();
        const double seconds = std::chrono::duration<double>(now - last).count();
        last = now;
        model->advance(seconds * speed_.load(), max_steps_);
        auto f = std::make_shared<const Frame>(model->frame());
        std::lock_guard<std::mutex> lock(mutex_);
        frame_ = std::move(f);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = e.what();
        return;
      }
      passes_.fetch_add(1);
    }
  }

  const int max_steps_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::vector<Command> commands_;
  std::shared_ptr<const Frame> frame_;
  std::string error_;
  std::atomic<double> speed_{1.0};
  std::atomic<long> passes_{0};
  std::thread thread_;  // last: the worker starts once everything above exists
};

}  // namespace evo
