// `evoquarium follow` as a user runs it: the report file and the printed summary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "assets.h"
#include "core/atomic_file.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scratch_dir.h"

namespace evo {
namespace {

using evo::test::asset;

TEST(FollowCommand, ReportsTheSpeedAlongThePathInBodyLengthsPerSecond) {
  const test::ScratchDir dir("follow_cmd");
  const std::string creature = asset("creatures/darter-follow.creature.json"), report = dir.file("r.json");
  const std::string cmd = std::string(EVQ_BINARY) + " follow --creature '" + creature + "' --path '" +
                          asset("paths/straight.path.json") + "' --seconds 30 --report '" + report + "' > '" +
                          dir.file("out.txt") + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  const nlohmann::json r = nlohmann::json::parse(read_file(report));
  const double bl = body_length(expand(load_creature(creature).genome));
  EXPECT_DOUBLE_EQ(r["body_length_m"].get<double>(), bl);
  const double speed = r["speed_bl_per_s"].get<double>();
  EXPECT_DOUBLE_EQ(speed,
                   r["progress"].get<double>() * r["path_length_m"].get<double>() / r["seconds"].get<double>() / bl);
  EXPECT_GT(speed, 0.1);  // it did swim along the path
  char printed[32];
  std::snprintf(printed, sizeof printed, "%.2f BL/s along it", speed);
  EXPECT_NE(read_file(dir.file("out.txt")).find(printed), std::string::npos) << read_file(dir.file("out.txt"));
}

TEST(FollowCommand, ScalesAPathInBodyLengthsToTheCreature) {
  const test::ScratchDir dir("follow_cmd");
  const std::string creature = asset("creatures/darter-follow.creature.json"), report = dir.file("r.json");
  const std::string path = dir.file("bl.path.json"), feet = dir.file("feet.path.json");
  write_file_atomic(path, R"({"units": "body_lengths", "points": [[0, 0, 0], [0, 0, 12], [4, 0, 20]]})");
  write_file_atomic(feet, R"({"units": "feet", "points": [[0, 0, 0], [0, 0, 12]]})");
  const auto follow = [&](const std::string& p) {
    const std::string cmd = std::string(EVQ_BINARY) + " follow --creature '" + creature + "' --path '" + p +
                            "' --seconds 10 --report '" + report + "' > '" + dir.file("out.txt") + "' 2> '" +
                            dir.file("err.txt") + "'";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(follow(path), 0) << read_file(dir.file("err.txt"));
  const nlohmann::json r = nlohmann::json::parse(read_file(report));
  const double bl = body_length(expand(load_creature(creature).genome));
  EXPECT_EQ(r["path_units"], "body_lengths");
  EXPECT_NEAR(r["path_length_m"].get<double>(), (12.0 + std::sqrt(80.0)) * bl, 1e-9);
  std::filesystem::remove(report);
  EXPECT_EQ(follow(feet), 2);
  EXPECT_EQ(read_file(dir.file("err.txt")),
            "evoquarium: " + feet + ": units: \"feet\" is not \"metres\" or \"body_lengths\"\n");
  EXPECT_FALSE(std::filesystem::exists(report));
}

}  // namespace
}  // namespace evo
