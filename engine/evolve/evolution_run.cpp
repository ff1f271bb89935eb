#include "evolve/evolution_run.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "core/progress.h"
#include "evolve/checkpoint.h"

namespace evo {

const char* run_status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Idle: return "idle";
    case RunStatus::Running: return "running";
    case RunStatus::Paused: return "paused";
    case RunStatus::Stopped: return "stopped";
    case RunStatus::Finished: return "finished";
    case RunStatus::Failed: return "failed";
  }
  return "?";
}

double remaining_seconds(const RunProgress& p, int generations) {
  if (p.status == RunStatus::Finished) return 0.0;
  const double within = p.to_evaluate > 0 ? double(p.evaluated) / double(p.to_evaluate) : 0.0;
  return estimate_remaining(p.running_seconds, p.first_generation, p.generation + within, generations);
}

void TimedStatus::set(RunStatus s) {
  status_ = s;
  clock_.set_running(s == RunStatus::Running, std::chrono::steady_clock::now());
}

double TimedStatus::running_seconds() const { return clock_.seconds(std::chrono::steady_clock::now()); }

void EvolutionRun::apply_request(const Request& r, std::vector<Individual>& pop) {
  for (Individual& ind : pop) {
    if (ind.id != r.id) continue;
    if (r.what == Request::Remove) {
      ind.removed = true;
      ind.pinned = false;
    } else {
      ind.pinned = r.what == Request::Keep;
      if (ind.pinned) ind.removed = false;
    }
  }
}

void rank_snapshot(EvolutionSnapshot& s) {
  s.rank.assign(s.population.size(), -1);
  const std::vector<int> ranked = rank_population(s.population);
  for (size_t r = 0; r < ranked.size(); ++r) s.rank[size_t(ranked[r])] = int(r);
}

namespace {

std::shared_ptr<EvolutionSnapshot> make_snapshot(const EvolutionState& st) {
  auto s = std::make_shared<EvolutionSnapshot>();
  s->generation = st.generation;
  s->generations = st.settings.generations;
  s->population = st.population;
  s->history = st.history;
  s->physics = st.settings.trial.sim.physics;
  s->drag = st.settings.trial.sim.drag_model;
  rank_snapshot(*s);
  return s;
}

}  // namespace

EvolutionRun::EvolutionRun(EvolutionState state, int threads, std::string out_dir)
    : state_(std::move(state)), threads_(threads), out_dir_(std::move(out_dir)),
      snapshot_(make_snapshot(state_)), first_generation_(state_.generation + 1) {}

EvolutionRun::~EvolutionRun() {
  stop();
  if (thread_.joinable()) thread_.join();
}

void EvolutionRun::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_) return;
  started_ = true;
  status_.set(pause_requested_ ? RunStatus::Paused : RunStatus::Running);
  thread_ = std::thread([this] { worker(); });
}

void EvolutionRun::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  pause_requested_ = true;
  if (status_.get() == RunStatus::Running) status_.set(RunStatus::Paused);
}

void EvolutionRun::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pause_requested_ = false;
    if (status_.get() == RunStatus::Paused) status_.set(RunStatus::Running);
  }
  changed_.notify_all();
}

void EvolutionRun::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
    if (!started_) {
      // Never started: nothing runs, nothing to wait for.
      started_ = ended_ = true;
      status_.set(RunStatus::Stopped);
    }
  }
  changed_.notify_all();
}

void EvolutionRun::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return ended_ || !started_; });
}

bool EvolutionRun::request(const Request& r) {
  // Caller holds mutex_. The snapshot shows the request at once (a new copy: readers keep
  // the old one); the worker applies it before the next generation.
  const auto& pop = snapshot_->population;
  if (std::none_of(pop.begin(), pop.end(), [&](const Individual& i) { return i.id == r.id; })) return false;
  auto copy = std::make_shared<EvolutionSnapshot>(*snapshot_);
  apply_request(r, copy->population);
  rank_snapshot(*copy);
  snapshot_ = std::move(copy);
  requests_.push_back(r);
  return true;
}

bool EvolutionRun::remove(uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  return request({id, Request::Remove});
}

bool EvolutionRun::keep(uint64_t id, bool pinned) {
  std::lock_guard<std::mutex> lock(mutex_);
  return request({id, pinned ? Request::Keep : Request::Unkeep});
}

std::shared_ptr<const EvolutionSnapshot> EvolutionRun::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

RunStatus EvolutionRun::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.get();
}

RunProgress EvolutionRun::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  RunProgress p;
  p.status = status_.get();
  p.generation = snapshot_->generation + 1;
  p.evaluated = evaluated_;
  p.to_evaluate = to_evaluate_;
  p.error = error_;
  p.running_seconds = status_.running_seconds();
  p.first_generation = first_generation_;
  return p;
}

EvolutionState EvolutionRun::final_state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  // The worker's last write to state_ happens before it sets ended_ under this mutex.
  return ended_ ? state_ : EvolutionState{};
}

void EvolutionRun::apply_requests(const std::vector<Individual>* previous) {
  std::vector<Request> reqs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reqs.swap(requests_);
  }
  bool replaced = false;
  for (const Request& r : reqs) {
    auto& pop = state_.population;
    const bool present = std::any_of(pop.begin(), pop.end(), [&](const Individual& i) { return i.id == r.id; });
    if (present || r.what != Request::Keep || !previous) {
      apply_request(r, pop);
      continue;
    }
    // The user kept a creature of the generation on screen while the next one was being made
    // from it without the pin, and it was not an elite. Bring it back in place of the worst
    // offspring, so "keep" means kept whenever it was clicked.
    auto was = std::find_if(previous->begin(), previous->end(), [&](const Individual& i) { return i.id == r.id; });
    if (was == previous->end()) continue;
    int worst = -1;
    for (size_t i = 0; i < pop.size(); ++i)
      if (pop[i].origin != Origin::Elite && !pop[i].pinned &&
          (worst < 0 || pop[i].fitness() <= pop[size_t(worst)].fitness()))
        worst = int(i);
    if (worst < 0) continue;
    pop[size_t(worst)] = *was;
    pop[size_t(worst)].pinned = true;
    pop[size_t(worst)].removed = false;
    pop[size_t(worst)].origin = Origin::Elite;
    replaced = true;
  }
  if (replaced && !state_.history.empty()) {
    // Keep the statistics of the generation true to the population it now holds.
    GenerationStats& g = state_.history.back();
    const GenerationStats fresh = population_stats(state_.population, g.generation);
    g.best = fresh.best;
    g.mean = fresh.mean;
    g.min = fresh.min;
    g.blowups = fresh.blowups;
    g.cutoffs = fresh.cutoffs;
    g.best_bl_per_s = best_speed_bl_per_s(state_.population, state_.settings.trial.sim);
  }
}

void EvolutionRun::publish() {
  auto s = make_snapshot(state_);
  std::lock_guard<std::mutex> lock(mutex_);
  // Requests made since apply_requests() stay visible until they are applied.
  if (!requests_.empty()) {
    for (const Request& r : requests_) apply_request(r, s->population);
    rank_snapshot(*s);
  }
  snapshot_ = std::move(s);
  evaluated_ = to_evaluate_ = 0;
}

bool EvolutionRun::wait_while_paused() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !pause_requested_ || stop_requested_; });
  return !stop_requested_;
}

void EvolutionRun::on_evaluated(size_t done, size_t total) {
  std::unique_lock<std::mutex> lock(mutex_);
  evaluated_ = done;
  to_evaluate_ = total;
  // Holding here (under the evaluator's progress lock) stops the other workers as they finish
  // their current simulation: a pause takes effect within one evaluation.
  changed_.wait(lock, [&] { return !pause_requested_ || stop_requested_; });
  if (stop_requested_) throw EvaluationCancelled{};
}

void EvolutionRun::set_status(RunStatus s, std::string error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.set(s);
    error_ = std::move(error);
    ended_ = true;
  }
  changed_.notify_all();
}

void EvolutionRun::worker() {
  try {
    ThreadEvaluator evaluator(threads_);
    while (!state_.finished()) {
      if (!wait_while_paused()) break;
      apply_requests(nullptr);
      const std::vector<Individual> previous = state_.population;
      try {
        run_generation(state_, evaluator, [this](size_t done, size_t total) { on_evaluated(done, total); });
      } catch (const EvaluationCancelled&) {
        break;
      }
      apply_requests(&previous);
      if (!out_dir_.empty()) write_generation_files(out_dir_, state_);
      publish();
    }
    bool stopped;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopped = stop_requested_ && !state_.finished();
    }
    if (stopped) {
      // Keeps and removals the user made since the last generation's files (applied at the
      // top of the abandoned generation, or still queued) are what the snapshot shows: the
      // final state and the saved run hold them too.
      apply_requests(nullptr);
      if (!out_dir_.empty() && state_.generation >= 0) write_generation_files(out_dir_, state_);
    }
    set_status(stopped ? RunStatus::Stopped : RunStatus::Finished);
  } catch (const std::exception& e) {
    set_status(RunStatus::Failed, e.what());
  }
}

}  // namespace evo
