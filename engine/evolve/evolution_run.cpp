#include "evolve/evolution_run.h"

#include <algorithm>
#include <exception>

#include "evolve/checkpoint.h"
#include "evolve/evolve_run.h"

namespace evo {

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
    : state_(std::move(state)),
      threads_(threads),
      out_dir_(std::move(out_dir)),
      run_(make_snapshot(state_), state_.generation + 1) {}

// Joined before the members the worker uses are destroyed.
EvolutionRun::~EvolutionRun() { run_.join(); }

void EvolutionRun::start() {
  run_.start([this] { worker(); });
}
void EvolutionRun::pause() { run_.pause(); }
void EvolutionRun::resume() { run_.resume(); }
void EvolutionRun::stop() { run_.stop(); }
void EvolutionRun::wait() { run_.wait(); }

bool EvolutionRun::request(const Request& r) {
  // The snapshot shows the request at once (a new copy: readers keep the old one); the
  // worker applies it before the next generation.
  std::lock_guard<std::mutex> lock(requests_mutex_);
  const std::shared_ptr<const EvolutionSnapshot> shown = run_.snapshot();
  const auto& pop = shown->population;
  if (std::none_of(pop.begin(), pop.end(), [&](const Individual& i) { return i.id == r.id; })) return false;
  auto copy = std::make_shared<EvolutionSnapshot>(*shown);
  apply_request(r, copy->population);
  rank_snapshot(*copy);
  run_.show(std::move(copy));
  requests_.push_back(r);
  return true;
}

bool EvolutionRun::remove(uint64_t id) { return request({id, Request::Remove}); }

bool EvolutionRun::keep(uint64_t id, bool pinned) { return request({id, pinned ? Request::Keep : Request::Unkeep}); }

std::shared_ptr<const EvolutionSnapshot> EvolutionRun::snapshot() const { return run_.snapshot(); }

RunStatus EvolutionRun::status() const { return run_.status(); }

RunProgress EvolutionRun::progress() const { return run_.progress(); }

EvolutionState EvolutionRun::final_state() const {
  // The worker's last write to state_ happens before end() marks the run ended under the
  // core's mutex, which ended() takes too.
  return run_.ended() ? state_ : EvolutionState{};
}

void EvolutionRun::apply_requests(const std::vector<Individual>* previous) {
  std::vector<Request> reqs;
  {
    std::lock_guard<std::mutex> lock(requests_mutex_);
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
  std::lock_guard<std::mutex> lock(requests_mutex_);
  // Requests made since apply_requests() stay visible until they are applied.
  if (!requests_.empty()) {
    for (const Request& r : requests_) apply_request(r, s->population);
    rank_snapshot(*s);
  }
  run_.publish(std::move(s), state_.generation);
}

void EvolutionRun::worker() {
  try {
    ThreadEvaluator evaluator(threads_);
    EvolveRunOptions o;
    o.out_dir = out_dir_;
    o.show_progress = false;
    o.proceed = [this] {
      if (!run_.proceed()) return false;
      apply_requests(nullptr);
      previous_ = state_.population;
      return true;
    };
    o.on_evaluated = [this](size_t done, size_t total) { run_.evaluated(done, total); };
    o.on_generation = [this] { apply_requests(&previous_); };
    o.on_saved = [this](const EvolutionState&) { publish(); };
    try {
      run_evolution(state_, evaluator, o);
    } catch (const RunCancelled&) {
      // The generation under way is abandoned; state_ and the files hold the last one.
    }
    const bool stopped = run_.stop_requested() && !state_.finished();
    if (stopped) {
      // Keeps and removals the user made since the last generation's files (applied at the
      // top of the abandoned generation, or still queued) are what the snapshot shows: the
      // final state and the saved run hold them too.
      apply_requests(nullptr);
      if (!out_dir_.empty() && state_.generation >= 0) write_generation_files(out_dir_, state_);
    }
    run_.end(stopped ? RunStatus::Stopped : RunStatus::Finished);
  } catch (const std::exception& e) {
    run_.end(RunStatus::Failed, e.what());
  }
}

}  // namespace evo
