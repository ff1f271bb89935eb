// `evoquarium turns` as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "assets.h"
#include "core/atomic_file.h"
#include "scratch_dir.h"
#include "subcommand.h"

namespace evo {
namespace {

using evo::test::asset;

int turns(const test::ScratchDir& dir, const std::string& args, std::string* out, std::string* err) {
  const test::Outcome r = test::run_subcommand(dir, "turns", args);
  *out = r.out;
  *err = r.err;
  return r.code;
}

// The report's radius is its speed over its yaw rate, the same on screen and in the file, and
// an unwritable --json or a missing creature is a one-line error.
TEST(TurnsCommand, PrintsAndWritesTheTightestTurnsAndNamesBadInput) {
  const test::ScratchDir dir("turns_cmd");
  std::string out, err;
  const std::string darter = "--creature '" + asset("creatures/darter.creature.json") + "' --samples 8";
  ASSERT_EQ(turns(dir, darter + " --json '" + dir.file("t.json") + "'", &out, &err), 0) << err;
  EXPECT_NE(out.find("straight  0.3"), std::string::npos) << out;  // the darter swims 0.32 BL/s
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("t.json")));
  EXPECT_EQ(j["samples"], 8);
  bool any = false;
  for (const char* side : {"left", "right", "quickest_left", "quickest_right"}) {
    if (j[side].is_null()) continue;
    any = true;
    const double r = j[side]["radius_bl"], v = j[side]["speed_bl_per_s"], w = j[side]["yaw_deg_per_s"];
    EXPECT_NEAR(r, v / (std::fabs(w) * 3.14159265358979323846 / 180.0), 1e-9 * r);
    EXPECT_EQ(w > 0.0, std::string(side).find("left") != std::string::npos);
    EXPECT_EQ(j[side]["outputs"].size(), 7u);  // 3 N + 1 for the darter's 2 motors
  }
  EXPECT_TRUE(any);
  // A side with a turn has a quickest one, never slower than its tightest.
  for (const char* side : {"left", "right"}) {
    const std::string quick = std::string("quickest_") + side;
    EXPECT_EQ(j[side].is_null(), j[quick].is_null());
    if (!j[side].is_null()) {
      EXPECT_GE(std::fabs(j[quick]["yaw_deg_per_s"].get<double>()), std::fabs(j[side]["yaw_deg_per_s"].get<double>()));
    }
  }
  EXPECT_NE(out.find("quickest"), std::string::npos) << out;
  EXPECT_EQ(turns(dir, darter + " --json /nonexistent/dir/t.json", &out, &err), 2);
  EXPECT_NE(err.find("/nonexistent/dir/t.json"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(turns(dir, "--creature /nonexistent.creature.json", &out, &err), 0);
  EXPECT_NE(err.find("/nonexistent.creature.json"), std::string::npos) << err;
}

// Several creatures: one row each, ranked by the worse side's radius, and the file an array in
// the same order.
TEST(TurnsCommand, RanksSeveralCreaturesByTheirWorseSide) {
  const test::ScratchDir dir("turns_rank");
  std::string out, err;
  ASSERT_EQ(turns(dir,
                  "--creature '" + asset("creatures/clapper.creature.json") + "' '" +
                      asset("creatures/swift.creature.json") + "' --samples 6 --json '" + dir.file("r.json") + "'",
                  &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("2 creatures"), std::string::npos) << out;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("r.json")));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  auto worse = [](const nlohmann::json& r) {
    double w = 0.0;
    for (const char* side : {"left", "right"})
      w = std::max(w, r[side].is_null() ? INFINITY : r[side]["radius_bl"].get<double>());
    return w;
  };
  EXPECT_LE(worse(j[0]), worse(j[1]));
  EXPECT_LT(out.find(j[0]["creature"].get<std::string>()), out.find(j[1]["creature"].get<std::string>()));
}

}  // namespace
}  // namespace evo
