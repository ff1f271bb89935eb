#include "brain/course.h"

#include <gtest/gtest.h>

#include "brain/train_files.h"
#include "brain_fixtures.h"

namespace evo {
namespace {

TEST(Median, IsTheMiddleValueOrTheMeanOfTheMiddleTwo) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

TEST(CourseSummary, GivesMedianAndWorstOfEachMeasure) {
  std::vector<CourseRun> runs(3);
  const double d[3] = {0.2, 0.6, 0.4}, prog[3] = {1.0, 0.5, 0.9}, v[3] = {0.3, 0.1, 0.2};
  for (int i = 0; i < 3; ++i) {
    runs[size_t(i)].run.body_length = 2.0;
    runs[size_t(i)].run.result.mean_distance = 2.0 * d[i];
    runs[size_t(i)].run.result.progress = prog[i];
    runs[size_t(i)].run.speed_bl_per_s = v[i];
  }
  runs[1].run.result.group = FollowGroup::HeadingFailure;
  const CourseSummary s = summarise_course(runs);
  EXPECT_EQ(s.paths, 3);
  EXPECT_DOUBLE_EQ(s.median_distance_bl, 0.4);
  EXPECT_DOUBLE_EQ(s.worst_distance_bl, 0.6);
  EXPECT_DOUBLE_EQ(s.median_progress, 0.9);
  EXPECT_DOUBLE_EQ(s.worst_progress, 0.5);
  EXPECT_EQ(s.heading_failures, 1);
  EXPECT_EQ(s.blow_ups, 0);
  EXPECT_DOUBLE_EQ(s.median_speed_bl_per_s, 0.2);
  EXPECT_DOUBLE_EQ(s.worst_speed_bl_per_s, 0.1);
}

TEST(CourseSummary, AFollowerIsBetterForFewerFailuresThenFewerBlowUpsThenLessDistance) {
  CourseSummary a, b;
  a.heading_failures = 1, a.median_distance_bl = 0.1;
  b.heading_failures = 2, b.median_distance_bl = 0.05;
  EXPECT_TRUE(follows_better(a, b));  // a failure costs more than any distance
  EXPECT_FALSE(follows_better(b, a));
  b.heading_failures = 1, b.blow_ups = 1;
  EXPECT_TRUE(follows_better(a, b));
  b.blow_ups = 0;
  EXPECT_FALSE(follows_better(a, b));  // then the nearer median
  EXPECT_TRUE(follows_better(b, a));
  b.median_distance_bl = 0.1;
  EXPECT_FALSE(follows_better(a, b));  // a tie is not better
  EXPECT_FALSE(follows_better(b, a));
}

TEST(RunCourse, IsEachPathRunAsFollowRunsItWhateverTheThreadCount) {
  const Creature c = load_creature(test::asset("creatures/darter-follow.creature.json"));
  const BodyPlan plan = expand(c.genome);
  FollowParams params;
  params.sim = creature_sim(c);
  const Network net = network_from_record(c.brains.at(0), plan.dof(), "darter-follow", 0);
  std::vector<CoursePath> paths = generated_course(3);
  paths.push_back({"straight", test::preset("straight"), 0});
  CourseOptions o;
  o.seconds = 15.0;
  o.threads = 1;
  size_t calls = 0;
  o.progress = [&](size_t done, size_t total) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(total, 4u);
  };
  const std::vector<CourseRun> one = run_course(plan, params, &net, paths, o);
  EXPECT_EQ(calls, 4u);
  o.threads = 3;
  o.progress = {};
  const std::vector<CourseRun> three = run_course(plan, params, &net, paths, o);
  ASSERT_EQ(one.size(), 4u);
  const CreatureProbe probe = probe_creature(plan, params.sim);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].name, paths[i].name);
    EXPECT_EQ(one[i].run.result.mean_distance, three[i].run.result.mean_distance) << i;  // bit for bit
    EXPECT_EQ(one[i].run.result.progress, three[i].run.result.progress) << i;
    // The same run as follow's, on the path scaled to the body.
    const PathRun direct =
        run_path(plan, probe, scale_to_body(paths[i].path, probe.body_length, "p"), &net, params, 15.0);
    EXPECT_EQ(one[i].run.result.mean_distance, direct.result.mean_distance) << i;
    EXPECT_EQ(one[i].run.speed_bl_per_s, direct.speed_bl_per_s) << i;
  }
  // Generated paths are in body lengths: scaled, so their length in BL is the generated one.
  EXPECT_NEAR(one[0].run.path_length / one[0].run.body_length, paths[0].path.length(), 1e-9);
  EXPECT_EQ(one[0].units, PathUnits::BodyLengths);
  EXPECT_EQ(one[3].units, PathUnits::Metres);
  EXPECT_DOUBLE_EQ(one[3].run.path_length, test::preset("straight").length());
}

// A bundled follower's path brain on the whole benchmark: 50 generated paths and every preset,
// as `evoquarium course --creature assets/creatures/NAME.creature.json --presets` runs it.
CourseSummary bundled_follower_on_the_course(const char* name) {
  const Creature c = load_creature(test::asset(std::string("creatures/") + name + ".creature.json"));
  const BodyPlan plan = expand(c.genome);
  FollowParams params;
  params.sim = creature_sim(c);
  EXPECT_EQ(c.brains.at(0).name, "follow");  // paths; "target" is for points (targets_test)
  const Network net = network_from_record(c.brains.at(0), plan.dof(), name, 0);
  EXPECT_TRUE(net.shape().previews());  // preview, or rudder on a body with a rudder
  std::vector<CoursePath> paths = generated_course(50);
  for (const char* preset : {"circle", "figure-eight", "hairpin", "heart", "lane-change", "s-curve", "slalom-tight",
                             "spiral", "square", "straight", "train-turns", "train-wave", "zigzag"})
    paths.push_back({preset, test::preset(preset), 0});
  CourseOptions o;
  o.threads = 2;
  return summarise_course(run_course(plan, params, &net, paths, o));
}

// The sandbox's follower, on the efficient body, meets every aim of the steering issue
// (docs/training.md, Choosing the brain to save): no heading failure of 63, every path to its
// end, mean distance median 0.29 BL and worst 0.43, 1.45 BL/s along the paths, 93 % of its
// straight speed. Its brain before (the preview layout, the elite best on 6 short validation
// paths) failed 4 and kept a worst of 0.68 BL.
TEST(RunCourse, TheFeaturedFollowerTakesEveryPathToItsEndCloseAtNineTenthsOfItsStraightSpeed) {
  const CourseSummary s = bundled_follower_on_the_course("skipper-follow");
  EXPECT_EQ(s.paths, 63);
  EXPECT_EQ(s.heading_failures, 0);
  EXPECT_EQ(s.blow_ups, 0);
  EXPECT_LT(s.median_distance_bl, 0.3);  // 0.29
  EXPECT_LT(s.worst_distance_bl, 0.5);   // 0.43
  EXPECT_EQ(s.worst_progress, 1.0);
  EXPECT_GT(s.median_speed_bl_per_s, 1.4);  // 1.45; straight 1.57
  EXPECT_GT(s.worst_speed_bl_per_s, 1.0);   // 1.22
}

// swift-follow (docs/training.md, Restarts and a second brain: no heading failure of 63, every
// path to its end, mean distance median 0.31 BL and worst 0.59, 1.11 BL/s along the paths).
// The brain before it (now its "target" brain) failed 2 of the 63 and reached 74 % of the
// tight slalom; the one before the preview input failed 17.
TEST(RunCourse, TheFastFollowerTakesEveryPathItNeverSawToItsEndAtOverABodyLengthASecond) {
  const CourseSummary s = bundled_follower_on_the_course("swift-follow");
  EXPECT_EQ(s.paths, 63);
  EXPECT_EQ(s.heading_failures, 0);
  EXPECT_EQ(s.blow_ups, 0);
  EXPECT_LT(s.median_distance_bl, 0.33);  // 0.31
  EXPECT_LT(s.worst_distance_bl, 0.62);   // 0.59, the tight slalom
  EXPECT_EQ(s.median_progress, 1.0);
  EXPECT_GT(s.worst_progress, 0.99);         // every path to its end
  EXPECT_GT(s.median_speed_bl_per_s, 1.05);  // 1.11
}

}  // namespace
}  // namespace evo
