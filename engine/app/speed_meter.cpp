#include "app/speed_meter.h"

#include "genome/expand.h"
#include "sim/ode_context.h"

namespace evo {

SpeedMeter::SpeedMeter(SimConfig sim, double seconds) : sim_(sim), seconds_(seconds), thread_([this] { worker(); }) {}

SpeedMeter::~SpeedMeter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void SpeedMeter::request(uint64_t id, const Genome& genome, Physics physics, DragModel water, bool urgent) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_.count(id) || pending_.count(id)) return;
    pending_[id] = true;
    if (urgent) queue_.push_front(Request{id, genome, physics, water, true});
    else queue_.push_back(Request{id, genome, physics, water, false});
  }
  wake_.notify_one();
}

void SpeedMeter::forget() {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.clear();
  done_.clear();
  pending_.clear();
  ++epoch_;
  if (!busy_) idle_.notify_all();
}

void SpeedMeter::drop_waiting() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::deque<Request> kept;
  for (Request& q : queue_) {
    if (q.urgent) kept.push_back(std::move(q));
    else pending_.erase(q.id);
  }
  queue_.swap(kept);
  if (queue_.empty() && !busy_) idle_.notify_all();
}

std::optional<SwimReport> SpeedMeter::get(uint64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = done_.find(id);
  if (it == done_.end()) return std::nullopt;
  return it->second;
}

size_t SpeedMeter::queued() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

void SpeedMeter::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [&] { return queue_.empty() && !busy_; });
}

void SpeedMeter::worker() {
  ensure_ode_thread();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return quit_ || !queue_.empty(); });
    if (quit_) return;
    Request q = std::move(queue_.front());
    queue_.pop_front();
    const uint64_t epoch = epoch_;
    busy_ = true;
    lock.unlock();
    SimConfig sim = sim_;
    sim.physics = q.physics;
    sim.drag_model = q.water;
    const SwimReport r = measure_swim(expand(q.genome), seconds_, sim);
    lock.lock();
    if (epoch == epoch_) {
      done_[q.id] = r;
      pending_.erase(q.id);
    }
    busy_ = false;
    if (queue_.empty()) idle_.notify_all();
  }
}

}  // namespace evo
