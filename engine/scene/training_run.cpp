#include "scene/training_run.h"

#include <chrono>

#include "brain/follow.h"
#include "core/thread_pool.h"
#include "sim/ode_context.h"

namespace evo {

TrainingRun::TrainingRun(const TrainSettings& settings, const BodyPlan& plan, const Path& path,
                         int threads)
    : settings_(settings), plan_(plan), path_(path), threads_(threads) {}

TrainingRun::~TrainingRun() {
  stop();
  wait();
}

void TrainingRun::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_) return;
  started_ = true;
  status_.set(RunStatus::Running);
  thread_ = std::thread([this] { worker(); });
}

void TrainingRun::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.get() == RunStatus::Running) {
    pause_requested_ = true;
    status_.set(RunStatus::Paused);
  }
}

void TrainingRun::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.get() != RunStatus::Paused) return;
    pause_requested_ = false;
    status_.set(RunStatus::Running);
  }
  changed_.notify_all();
}

void TrainingRun::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
    pause_requested_ = false;
  }
  changed_.notify_all();
}

void TrainingRun::wait() {
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<const TrainingSnapshot> TrainingRun::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

RunStatus TrainingRun::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.get();
}

RunProgress TrainingRun::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  RunProgress p;
  p.status = status_.get();
  p.generation = generation_;
  p.evaluated = evaluated_;
  p.to_evaluate = to_evaluate_;
  p.error = error_;
  p.running_seconds = status_.running_seconds();
  return p;
}

void TrainingRun::on_evaluated(size_t done, size_t total) {
  std::unique_lock<std::mutex> lock(mutex_);
  evaluated_ = done;
  to_evaluate_ = total;
  // Pausing holds this worker here; the others finish their simulation and queue behind it.
  changed_.wait(lock, [&] { return !pause_requested_ || stop_requested_; });
  if (stop_requested_) throw Cancelled{};
}

void TrainingRun::worker() {
  ensure_ode_thread();
  try {
    const FollowCourse course = make_course(plan_, path_, settings_.follow.sim);
    TrainState state = start_training(settings_, course.dof);
    ThreadPool pool(threads_, [] { ensure_ode_thread(); });
    while (!state.finished()) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return !pause_requested_ || stop_requested_; });
        if (stop_requested_) break;
        generation_ = state.generation + 1;
        evaluated_ = 0;
      }
      run_training_generation(state, course, pool,
                              [this](size_t done, size_t total) { on_evaluated(done, total); });
      auto snap = std::make_shared<TrainingSnapshot>();
      snap->generation = state.generation;
      snap->generations = settings_.generations;
      snap->dof = state.dof;
      snap->hidden = state.hidden;
      snap->best_weights = state.best().weights;
      snap->best_result = state.best().result;
      snap->history = state.history;
      snap->body_length = course.body_length;
      std::lock_guard<std::mutex> lock(mutex_);
      snapshot_ = std::move(snap);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    status_.set(stop_requested_ ? RunStatus::Stopped : RunStatus::Finished);
  } catch (const Cancelled&) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.set(RunStatus::Stopped);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.set(RunStatus::Failed);
    error_ = e.what();
  }
}

}  // namespace evo
