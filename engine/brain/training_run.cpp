#include "brain/training_run.h"

#include <algorithm>
#include <exception>
#include <filesystem>

#include "brain/curriculum.h"
#include "brain/follow.h"
#include "brain/torso.h"
#include "brain/train_files.h"
#include "brain/train_recipe.h"
#include "brain/train_run.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "sim/ode_context.h"

namespace evo {

namespace fs = std::filesystem;

namespace {

std::shared_ptr<const TrainingSnapshot> make_snapshot(const TrainState& st, const TrainingJob& job,
                                                      double body_length) {
  if (st.generation < 0 || st.population.empty()) return nullptr;
  auto s = std::make_shared<TrainingSnapshot>();
  s->generation = st.generation;
  s->generations = st.settings.generations;
  s->dof = st.dof;
  s->hidden = st.hidden;
  s->brain = best_brain_record(st, job.brain_name, job.trained_on);
  s->best_result = st.saved().result;
  s->history = st.history;
  s->body_length = body_length;
  return s;
}

// The brain of `c` whose weights are an individual's of `st`: the one the run saved there.
int saved_brain(const Creature& c, const TrainState& st) {
  for (size_t b = 0; b < c.brains.size(); ++b)
    for (const BrainIndividual& ind : st.population)
      if (c.brains[b].weights == ind.weights) return int(b);
  return -1;
}

}  // namespace

TrainingJob new_training_job(const TrainSettings& settings, const Creature& creature, const Path& path) {
  TrainingJob job;
  const int dof = expand(creature.genome).dof();
  TrainSettings s = settings;
  resolve_hidden_units(s, dof);
  job.state = start_training(s, dof);
  job.creature = creature;
  job.path = path;
  job.trained_on = trained_on_text(s, path.name);
  return job;
}

TrainingJob continue_training_job(const std::string& dir, int generations, const std::optional<Path>& path) {
  TrainingJob job;
  job.out_dir = dir;
  job.checkpoint_file = (fs::path(dir) / "checkpoint.json").string();
  uint64_t hash = 0;
  job.state = load_train_checkpoint(job.checkpoint_file, &hash);
  job.course_hash = hash;
  const std::string creature_file = (fs::path(dir) / "best.creature.json").string();
  job.creature = load_creature(creature_file);
  const int b = saved_brain(job.creature, job.state);
  if (b < 0) throw InputError(input_message(creature_file, "brains", "no brain of " + job.checkpoint_file + "'s run"));
  job.brain_name = job.creature.brains[size_t(b)].name;
  job.trained_on = job.creature.brains[size_t(b)].trained_on;

  TrainSettings& s = job.state.settings;
  const int done = job.state.generation + 1;
  s.generations = std::max(s.generations, generations);
  if (done >= s.generations)
    throw InputError(input_message(job.checkpoint_file, "generation",
                                   std::to_string(done) + " generations already done; raise generations to go on"));
  if (!s.curriculum.active()) {
    const fs::path saved = fs::path(dir) / kTrainingPathFile;
    if (fs::exists(saved)) job.path = load_path(saved.string());
    else if (path) job.path = *path;
    else throw InputError(input_message(dir, kTrainingPathFile, "missing, and no path to train on"));
  }
  return job;
}

TrainingRun::TrainingRun(TrainingJob job)
    : job_(std::move(job)), state_(job_.state), run_(nullptr, state_.generation + 1) {
  // The creature swims in its own physics and water (a checkpoint stores only the step).
  state_.settings.follow.sim.physics = job_.creature.physics;
  state_.settings.follow.sim.drag_model = job_.creature.drag;
}

// Joined before the members the worker uses are destroyed.
TrainingRun::~TrainingRun() { run_.join(); }

void TrainingRun::start() {
  run_.start([this] { worker(); });
}
void TrainingRun::pause() { run_.pause(); }
void TrainingRun::resume() { run_.resume(); }
void TrainingRun::stop() { run_.stop(); }
void TrainingRun::wait() { run_.wait(); }

std::shared_ptr<const TrainingSnapshot> TrainingRun::snapshot() const { return run_.snapshot(); }
RunStatus TrainingRun::status() const { return run_.status(); }
RunProgress TrainingRun::progress() const { return run_.progress(); }

TrainState TrainingRun::final_state() const {
  // The worker's last write to state_ happens before end() marks the run ended under the
  // core's mutex, which ended() takes too.
  return run_.ended() ? state_ : TrainState{};
}

void TrainingRun::worker() {
  ensure_ode_thread();
  try {
    // The course as `evoquarium train` makes it: probed in the creature's own water, placed on
    // the path (a curriculum's generation-0 path is made for the probed body length).
    const BodyPlan plan = expand(job_.creature.genome);
    const CreatureProbe probe = probe_creature(plan, creature_sim(job_.creature));
    const TrainSettings& s = state_.settings;
    const Path path =
        s.curriculum.active() ? curriculum_paths(s.curriculum, s.seed, 0, probe.body_length).front() : job_.path;
    const FollowCourse course = make_course(plan, probe, path);
    if (job_.course_hash && *job_.course_hash != course_hash(course))
      throw InputError(
          input_message(job_.checkpoint_file, "course_hash", "the checkpoint was made with another creature or path"));
    run_.show(make_snapshot(state_, job_, course.body_length));  // a carried-on run's generations so far

    TrainRunOptions o;
    o.out_dir = job_.out_dir;
    o.brain_name = job_.brain_name;
    o.trained_on = job_.trained_on;
    o.threads = job_.threads;
    o.show_progress = false;
    o.proceed = [this] { return run_.proceed(); };
    o.on_evaluated = [this](size_t done, size_t total) { run_.evaluated(done, total); };
    o.on_saved = [&](const TrainState& st) {
      run_.publish(make_snapshot(st, job_, course.body_length), st.generation);
    };
    try {
      run_training(state_, course, job_.creature, o);
    } catch (const RunCancelled&) {
      // The generation under way is abandoned; state_ and the files hold the last one.
    }
    run_.end(run_.stop_requested() && !state_.finished() ? RunStatus::Stopped : RunStatus::Finished);
  } catch (const std::exception& e) {
    run_.end(RunStatus::Failed, e.what());
  }
}

}  // namespace evo
