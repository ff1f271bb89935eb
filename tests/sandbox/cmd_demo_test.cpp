// The headless demo runs the whole pipeline and leaves every product where it says.
#include <gtest/gtest.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;

TEST(DemoCommand, RunsStageOneStageTwoFollowAndExport) {
  const evo::test::ScratchDir scratch("demo");
  const fs::path dir = scratch.path() / "out", log_file = scratch.path() / "demo.log";
  const std::string cmd = std::string(EVQ_BINARY) + " demo --out " + dir.string() +
                          " --population 8 --generations 2 --train-population 8 --train-generations 2 > " +
                          log_file.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"stage1/best.creature.json", "stage1/generations.csv", "stage1/checkpoint.json",
                        "stage2/best.creature.json", "stage2/generations.csv", "follow-s-curve.json", "creature.glb"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream report(dir / "follow-s-curve.json");
  const nlohmann::json r = nlohmann::json::parse(report);
  for (const char* k :
       {"mean_distance_m", "max_distance_m", "progress", "seconds", "body_length_m", "blew_up", "heading_failure"})
    EXPECT_TRUE(r.contains(k)) << k;
  EXPECT_GE(r["progress"].get<double>(), 0.0);
  EXPECT_LE(r["progress"].get<double>(), 1.0);
  std::ifstream glb(dir / "creature.glb", std::ios::binary);
  char magic[4] = {};
  glb.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  std::ifstream log(log_file);
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Everything is in"), std::string::npos) << text;
}

}  // namespace
