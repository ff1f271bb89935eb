#pragma once
// The course benchmark: one creature and brain over a fixed set of paths it never trained on
// (generated ones, brain/path_gen.h, and optionally the presets), each run as `follow` runs
// it (brain/path_run.h), in parallel. The result does not depend on the thread count: each
// path is its own run, written by index.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "brain/path_gen.h"
#include "brain/path_run.h"

namespace evo {

inline constexpr int kMaxCoursePaths = 1000;  // per set (the seeds of set S: brain/path_gen.h)
inline constexpr int kMaxCourseSets = 1000;

struct CoursePath {
  std::string name;
  Path path;          // as loaded or generated: scaled to the body by run_course
  uint64_t seed = 0;  // generated paths; 0 for a preset
};

// Seed of path i of set `set`: kCourseSeedBase + set * kMaxCoursePaths + i. Set 0 is the
// benchmark's; all sets lie in [kCourseSeedBase, kCourseSeedBase + 10^6).
uint64_t course_seed(int set, int i);
// Paths 0..count-1 of `set`, named "gen-<seed>".
std::vector<CoursePath> generated_course(int count, int set = 0, const PathGenParams& params = {});

struct CourseRun {
  std::string name;
  uint64_t seed = 0;
  PathUnits units = PathUnits::Metres;
  PathRun run;
};

struct CourseOptions {
  double seconds = 0.0;  // per path; 0: follow_seconds_limit
  int threads = 0;       // 0: every core
  // Called after each path with (paths done, total), one call at a time.
  std::function<void(size_t, size_t)> progress;
};

// Probes the body once, scales each path to it (scale_to_body) and follows it with `brain`
// (null: the stage-1 gait). Throws InputError for a path degenerate once scaled.
std::vector<CourseRun> run_course(const BodyPlan& rest_plan, const FollowParams& params, const Network* brain,
                                  const std::vector<CoursePath>& paths, const CourseOptions& options = {});

struct CourseSummary {
  int paths = 0;
  double median_distance_bl = 0.0, worst_distance_bl = 0.0;  // of each run's mean distance
  double median_progress = 0.0, worst_progress = 0.0;
  int heading_failures = 0, blow_ups = 0;
  double median_speed_bl_per_s = 0.0, worst_speed_bl_per_s = 0.0;  // along the path
};

// Median (the mean of the middle two for an even count) and worst over `runs`.
CourseSummary summarise_course(const std::vector<CourseRun>& runs);

// Whether a follows better than b on the same paths: fewer heading failures, then fewer
// blow-ups, then the smaller median mean distance (a failure costs a path; distance ranks
// brains that finish). Ties are not better.
bool follows_better(const CourseSummary& a, const CourseSummary& b);

double median(std::vector<double> values);  // 0 for none

}  // namespace evo
