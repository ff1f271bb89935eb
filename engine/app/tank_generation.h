#pragma once
// A generation swimming together in the tank: the best few of a stage-1 snapshot, each in
// its own lane (app/tank_layout.h), simulated as stage 1 swims them (straight, their own
// controllers) on one background thread. The render thread says how much tank time each
// frame adds (its wall time, or exactly 1 / fps while recording) and only ever takes the
// latest finished frame of poses (a pointer swap under a lock), never a step.
//
// Each body first swims a short warm-up out of sight; the way it went then sets its turn
// about +Y, so every lane's creature swims along +x. Turn and lane move the display only:
// a creature's simulation is its own, fixed steps from rest, the same whatever the thread
// timing or who swims beside it.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/tank_layout.h"
#include "genome/genome.h"
#include "scene/scene.h"
#include "sim/sim_config.h"

namespace evo {

inline constexpr double kTankWarmupSeconds = 2.0;

struct TankEntrant {
  uint64_t id = 0;  // the individual (its colour too)
  int rank = 0;     // in its generation, 0 = best
  double fitness = 0.0;
  Genome genome;
  SimConfig sim;  // its run's physics and water
};

struct TankMember {
  uint64_t id = 0;
  int rank = 0;
  double fitness = 0.0;
  int lane = 0;           // index into TankFrame::layout.centres
  double sim_time = 0.0;  // s since its swim from rest began (the warm-up included)
  int restarts = 0;       // swims begun again after a blow-up
};

// One published set of poses. creatures[i] and members[i] are the same creature; every
// capsule's `creature` indexes them.
struct TankFrame {
  std::vector<TankMember> members;
  std::vector<SceneCapsule> capsules;
  std::vector<SceneCreature> creatures;
  TankLayout layout;
};

// The creatures and their lanes, stepped by whoever owns them: no thread, no clock.
class TankSwimmers {
 public:
  explicit TankSwimmers(double warmup_seconds = kTankWarmupSeconds);
  ~TankSwimmers();
  TankSwimmers(TankSwimmers&&) noexcept;
  TankSwimmers& operator=(TankSwimmers&&) noexcept;

  // Who swims now, in lane order. An entrant already swimming (same id) goes on where it
  // is, in its new lane; the others are built and warmed up here.
  void replace(const std::vector<TankEntrant>& entrants);
  // Advances every creature by `seconds` (fixed steps, the remainder carried over; at most
  // max_steps each: after a stall time is dropped rather than caught up).
  void advance(double seconds, int max_steps = 8);
  void fill(TankFrame* frame) const;
  size_t size() const;
  const TankLayout& layout() const { return layout_; }

 private:
  struct Member;
  void place();  // the layout for the current members, and their lanes
  double warmup_seconds_;
  std::vector<std::unique_ptr<Member>> members_;
  TankLayout layout_;
};

// TankSwimmers on a thread of its own, paced by the time it is handed.
class TankGeneration {
 public:
  TankGeneration();
  ~TankGeneration();
  TankGeneration(const TankGeneration&) = delete;
  TankGeneration& operator=(const TankGeneration&) = delete;

  // Hands the thread a new set of entrants (the newest replaces one not yet taken up).
  void replace(std::vector<TankEntrant> entrants);
  // Adds `seconds` of tank time for the thread to swim (at its next tick, at most 0.1 s of
  // it: after a stall time is dropped rather than caught up).
  void advance(double seconds);
  // The latest poses (empty until the first set is built). Never waits on a step.
  std::shared_ptr<const TankFrame> frame() const;

 private:
  void worker();
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::vector<TankEntrant>> incoming_;
  std::shared_ptr<const TankFrame> frame_;
  double owed_ = 0.0;  // tank time handed over and not yet swum, s
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace evo
