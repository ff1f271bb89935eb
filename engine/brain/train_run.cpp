#include "brain/train_run.h"

#include <cstdio>
#include <memory>

#include "core/progress.h"
#include "core/thread_pool.h"
#include "sim/ode_context.h"

namespace evo {

void run_training(TrainState& st, const FollowCourse& course, const Creature& base, const TrainRunOptions& o) {
  std::unique_ptr<ThreadPool> pool;
  std::unique_ptr<ThreadBrainEvaluator> threads;
  if (!o.evaluator) {
    pool = std::make_unique<ThreadPool>(o.threads, [] { ensure_ode_thread(); });
    threads = std::make_unique<ThreadBrainEvaluator>(*pool);
  }
  BrainEvaluator& evaluator = o.evaluator ? *o.evaluator : *threads;
  const uint64_t hash = course_hash(course);
  std::unique_ptr<ProgressBar> bar;
  if (o.show_progress)
    bar = std::make_unique<ProgressBar>("train", double(st.settings.generations), double(st.generation + 1),
                                        o.progress_out);
  std::string status;
  auto save = [&] {
    if (!o.out_dir.empty()) write_train_files(o.out_dir, st, hash, base, o.brain_name, o.trained_on);
    if (o.on_saved) o.on_saved(st);
  };
  while (!st.finished()) {
    if (o.proceed && !o.proceed()) return;
    const int g = st.generation + 1;
    const TrainGenerationStats stats = run_training_generation(st, course, evaluator, [&](size_t done, size_t total) {
      if (bar) bar->update(g + double(done) / double(total), status);
      if (o.on_evaluated) o.on_evaluated(done, total);
    });
    char buf[160];
    std::snprintf(buf, sizeof buf, "best %.2f  normal %d (stayed %d)/%d  t_c %.1fs  d %.2f BL  progress %.2f",
                  stats.best, stats.normal, stats.stayed, st.settings.population, stats.check_time,
                  stats.best_mean_distance_bl, stats.best_progress);
    status = buf;
    save();
    if (bar) bar->update(g + 1, status);
  }
  if (bar) bar->finish();
  // The curriculum's champion (brain/trainer.h), also when a finished run is resumed.
  if (st.settings.curriculum.active() && st.finished() && !st.population.empty() && st.generation >= 0 &&
      st.settings.validation_paths > 0) {
    const int paths = st.settings.validation_paths;
    std::unique_ptr<ProgressBar> choosing;
    if (o.show_progress) choosing = std::make_unique<ProgressBar>("choose", double(paths), 0.0, o.progress_out);
    // In validation paths (each runs every elite): the brain to save (brain/trainer.h).
    // A host sees the count move, and its stop ends the choice (the files keep the last
    // generation's best; a resume chooses again).
    choose_champion(st, course, evaluator, [&](size_t done, size_t total) {
      if (choosing)
        choosing->update(double(paths) * double(done) / double(total), "the elites on the validation paths");
      if (o.on_evaluated) o.on_evaluated(done, total);
    });
    if (choosing) choosing->finish();
  }
  // Again after the champion, and for a resumed finished run, whose loop wrote nothing.
  save();
}

}  // namespace evo
