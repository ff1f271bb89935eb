#pragma once
// Measures how fast individuals swim (body lengths per second) on one background thread, for
// the Population table: requests are queued by id, results are read without waiting. One
// thread only, so it never takes more than a core from evolution or the render loop.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "evolve/swim_fitness.h"
#include "genome/genome.h"
#include "sim/swimmer.h"

namespace evo {

class SpeedMeter {
 public:
  // `sim` is the simulation every measurement uses, but for the physics and the water, which
  // come with each request (a run's creatures swim in the run's).
  explicit SpeedMeter(SimConfig sim = {}, double seconds = kSpeedReportSeconds);
  ~SpeedMeter();
  SpeedMeter(const SpeedMeter&) = delete;
  SpeedMeter& operator=(const SpeedMeter&) = delete;

  // Queues `genome` under `id` unless it is measured or queued already. Newer requests go
  // first when `urgent` (the row the user just selected).
  void request(uint64_t id, const Genome& genome, Physics physics, DragModel water, bool urgent = false);
  // Measured as `evoquarium swim` measures (measure_swim), so the table agrees with the
  // command line, the generation's "best ... BL/s" and generations.csv.
  std::optional<SwimReport> get(uint64_t id) const;
  // Drops every result and request, and the result of the measurement under way: ids are
  // generation and slot, so a new run reuses the ids of the last one for other creatures.
  void forget();
  // Drops the requests still waiting that were not urgent (results already measured stay). A
  // run's generations come faster than their swims can be measured (10 s each, a core at most):
  // each new generation replaces the rows the table shows, so the last one's waiting rows
  // would only delay the new one's, and keep a core busy long after the run pauses.
  void drop_waiting();
  size_t queued() const;
  // Blocks until the queue is empty (tests).
  void drain();

 private:
  void worker();

  SimConfig sim_;
  double seconds_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  struct Request {
    uint64_t id;
    Genome genome;
    Physics physics;
    DragModel water;
    bool urgent;
  };
  std::deque<Request> queue_;
  uint64_t epoch_ = 0;  // counts forget(): a result measured before the last one is dropped
  std::unordered_map<uint64_t, SwimReport> done_;
  std::unordered_map<uint64_t, bool> pending_;
  bool busy_ = false;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace evo
