// `evoquarium course` as a user runs it: a tiny set with the bundled follower, and bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "assets.h"
#include "core/atomic_file.h"
#include "scratch_dir.h"
#include "subcommand.h"

namespace evo {
namespace {

using evo::test::asset;

using test::Outcome;

Outcome course(const test::ScratchDir& dir, const std::string& args) {
  return test::run_subcommand(dir, "course", args);
}

TEST(CourseCommand, RunsTheBundledFollowerOverGeneratedPathsAndPresets) {
  const test::ScratchDir dir("course_cmd");
  const std::string json = dir.file("c.json"), creature = asset("creatures/darter-follow.creature.json");
  const Outcome r = course(dir, "--creature '" + creature + "' --paths 3 --presets --seconds 20 --json '" + json + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(json));
  int presets = 0;
  for (const auto& e : std::filesystem::directory_iterator(asset("paths")))
    presets += e.path().string().find(".path.json") != std::string::npos;
  ASSERT_EQ(j["paths"].size(), size_t(3 + presets));
  EXPECT_EQ(j["paths"][0]["seed"], 1000000000u);  // the benchmark's first seed
  EXPECT_EQ(j["paths"][0]["units"], "body_lengths");
  EXPECT_EQ(j["generated"]["paths"], 3);
  EXPECT_EQ(j["presets"]["paths"], presets);
  // The summary is of the rows: worst mean distance is their largest, heading failures their count.
  double worst = 0.0;
  int failures = 0;
  for (const auto& p : j["paths"]) {
    worst = std::max(worst, p["mean_distance_bl"].get<double>());
    failures += p["heading_failure"].get<bool>();
    EXPECT_LE(p["seconds"].get<double>(), 20.0 + 1e-9);
  }
  EXPECT_EQ(j["all"]["worst_mean_distance_bl"].get<double>(), worst);
  EXPECT_EQ(j["all"]["heading_failures"].get<int>(), failures);
  // The straight-line speed is swim's: the darter's 0.32 BL/s.
  EXPECT_NEAR(j["straight_speed_bl_per_s"].get<double>(), 0.32, 0.02);
  EXPECT_NEAR(j["speed_ratio"].get<double>(),
              j["all"]["median_speed_bl_per_s"].get<double>() / j["straight_speed_bl_per_s"].get<double>(), 1e-12);
  // The brain was trained on train-turns: that row says so.
  EXPECT_NE(r.out.find("train-turns"), std::string::npos);
  EXPECT_NE(r.out.find("(trained on it)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("generated    3 paths"), std::string::npos) << r.out;
  // The same command again with one thread: the same numbers.
  const std::string json1 = dir.file("c1.json");
  ASSERT_EQ(
      course(dir, "--creature '" + creature + "' --paths 3 --presets --seconds 20 --threads 1 --json '" + json1 + "'")
          .code,
      0);
  EXPECT_EQ(read_file(json1), read_file(json));
}

TEST(CourseCommand, BadInputIsOneLineAndExitTwo) {
  const test::ScratchDir dir("course_bad");
  const std::string follower = "--creature '" + asset("creatures/darter-follow.creature.json") + "' ";
  const auto one_line_error = [](const Outcome& r, const std::string& part) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  one_line_error(course(dir, "--creature /nonexistent/x.creature.json --paths 1"), "/nonexistent/x.creature.json");
  one_line_error(course(dir, follower + "--brain nope --paths 1"), "brains: no brain named \"nope\"");
  one_line_error(course(dir, "--creature '" + asset("creatures/darter.creature.json") + "' --paths 1"),
                 "brains: the creature has no brain");
  one_line_error(course(dir, follower + "--paths 0"), "--paths: no paths to run");
  one_line_error(course(dir, follower + "--paths 1 --json '" + dir.file("missing/c.json") + "'"), "missing/c.json");
  std::filesystem::create_directory(dir.file("p"));
  write_file_atomic(dir.file("p/bad.path.json"), R"({"units": "inches", "points": [[0,0,0],[1,0,0]]})");
  one_line_error(course(dir, follower + "--paths 0 --presets --presets-dir '" + dir.file("p") + "'"),
                 "bad.path.json: units: \"inches\" is not \"metres\" or \"body_lengths\"");
  EXPECT_NE(course(dir, follower + "--paths 1001").code, 0);  // out of range
  EXPECT_NE(course(dir, follower + "--seconds nan").code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing")));
}

}  // namespace
}  // namespace evo
