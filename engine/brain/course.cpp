#include "brain/course.h"

#include <algorithm>
#include <mutex>

#include "core/thread_pool.h"
#include "sim/ode_context.h"

namespace evo {

uint64_t course_seed(int set, int i) {
  return kCourseSeedBase + uint64_t(set) * uint64_t(kMaxCoursePaths) + uint64_t(i);
}

std::vector<CoursePath> generated_course(int count, int set, const PathGenParams& params) {
  std::vector<CoursePath> paths;
  for (int i = 0; i < count; ++i) {
    const uint64_t seed = course_seed(set, i);
    paths.push_back({"gen-" + std::to_string(seed), generate_path(seed, params).path, seed});
  }
  return paths;
}

std::vector<CourseRun> run_course(const BodyPlan& rest_plan, const FollowParams& params, const Network* brain,
                                  const std::vector<CoursePath>& paths, const CourseOptions& options) {
  const CreatureProbe probe = probe_creature(rest_plan, params.sim);
  std::vector<CourseRun> runs(paths.size());
  std::vector<Path> scaled;
  for (const CoursePath& p : paths) scaled.push_back(scale_to_body(p.path, probe.body_length, p.name));
  ThreadPool pool(options.threads, [] { ensure_ode_thread(); });
  std::mutex progress_mutex;
  size_t done = 0;
  pool.parallel_for(paths.size(), [&](size_t i) {
    CourseRun& r = runs[i];
    r.name = paths[i].name;
    r.seed = paths[i].seed;
    r.units = paths[i].path.units;
    r.run = run_path(rest_plan, probe, scaled[i], brain, params, options.seconds);
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (options.progress) options.progress(done, paths.size());
  });
  return runs;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

CourseSummary summarise_course(const std::vector<CourseRun>& runs) {
  CourseSummary s;
  s.paths = int(runs.size());
  if (runs.empty()) return s;
  std::vector<double> distance, progress, speed;
  for (const CourseRun& r : runs) {
    distance.push_back(r.run.mean_distance_bl());
    progress.push_back(r.run.result.progress);
    speed.push_back(r.run.speed_bl_per_s);
    s.heading_failures += r.run.result.heading_failure();
    s.blow_ups += r.run.result.blew_up();
  }
  s.median_distance_bl = median(distance);
  s.worst_distance_bl = *std::max_element(distance.begin(), distance.end());
  s.median_progress = median(progress);
  s.worst_progress = *std::min_element(progress.begin(), progress.end());
  s.median_speed_bl_per_s = median(speed);
  s.worst_speed_bl_per_s = *std::min_element(speed.begin(), speed.end());
  return s;
}

bool follows_better(const CourseSummary& a, const CourseSummary& b) {
  if (a.heading_failures != b.heading_failures) return a.heading_failures < b.heading_failures;
  if (a.blow_ups != b.blow_ups) return a.blow_ups < b.blow_ups;
  return a.median_distance_bl < b.median_distance_bl;
}

}  // namespace evo
