// Follow the pointer, the race and the unattended demo loop, in the real window under a
// virtual X display (xvfb-run, Mesa's llvmpipe), driven by scripts written here (the body
// length of the bundled follower sets the distances) or by --demo itself.

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scratch_dir.h"
#include "window_run.h"

namespace {

namespace fs = std::filesystem;
using evo::test::CommandResult;

// At half the scene's resolution, through the shared window runner (tried once more when the
// window could not open).
CommandResult run_window(const std::string& args) {
  return evo::test::run_in_window("EVQ_RENDER_SCALE=0.5 " + evo::test::under_xvfb(args));
}

std::string write_script(const fs::path& dir, const std::string& text) {
  const fs::path file = dir / "session.script";
  std::ofstream(file) << text;
  return file.string();
}

// The bundled follower the tests click: paddler-follow, which has a brain.
double follower_body_length() {
  const evo::Creature c = evo::load_creature(EVQ_SOURCE_DIR "/assets/creatures/paddler-follow.creature.json");
  return evo::body_length(evo::expand(c.genome));
}

TEST(GuiPointer, TheBundledFollowerSwimsToWhereThePointerTouchesTheWater) {
  const evo::test::ScratchDir scratch("gui_pointer");
  const double bl = follower_body_length();
  char point[160];
  // Three body lengths beyond where the camera looks (the creature, framed), straight away
  // from the eye so the target stays in view: the default camera's yaw is 0.6 rad and yaw 0
  // looks along -Z (scene/orbit_camera.h).
  const double yaw = 0.6;
  std::snprintf(point, sizeof point, "point_floor %.4f %.4f\n", -std::sin(yaw) * 3.0 * bl, -std::cos(yaw) * 3.0 * bl);
  const std::string shot = (scratch.path() / "pointer.png").string();
  const std::string script = write_script(scratch.path(),
                                          "frames 3\n"
                                          "click Stages/Bundled\n"
                                          "click Stages/bundled paddler-follow\n"
                                          "expect brains >= 1\n"
                                          "click Stages/Pointer\n"
                                          "wait_until following_pointer == 1 60\n"
                                          "frames 20\n" +
                                              std::string(point) +
                                              "frames 5\n"
                                              "expect target_distance_bl > 2.5\n"
                                              "wait_until target_distance_bl < 1.5 120\n"
                                              "screenshot " +
                                              shot +
                                              "\n"
                                              "expect following_pointer == 1\n"
                                              "expect errors == 0\n");
  const CommandResult r = run_window("--script " + script + " --out-dir " + scratch.str());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("follow the pointer: click or hold on the water"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(shot));
}

TEST(GuiPointer, ACreatureWithoutABrainIsRefusedThePointerAndSaysWhy) {
  const evo::test::ScratchDir scratch("gui_pointer_nobrain");
  const std::string script = write_script(scratch.path(),
                                          "frames 3\n"
                                          "click Stages/Bundled\n"
                                          "click Stages/bundled darter\n"
                                          "expect brains == 0\n"
                                          "wait_for Stages/Pointer needs a brain 10\n"
                                          "click Stages/Pointer\n"  // greyed: the click does nothing
                                          "frames 5\n"
                                          "expect following_pointer == 0\n"
                                          "expect has_creature == 1\n"
                                          "expect errors == 0\n");
  const CommandResult r = run_window("--script " + script + " --out-dir " + scratch.str());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("follow the pointer: click"), std::string::npos) << r.out;
}

TEST(GuiPointer, ARaceRunsEveryBrainAndTheGaitSideBySideOnThePath) {
  const evo::test::ScratchDir scratch("gui_race");
  const std::string shot = (scratch.path() / "race.png").string();
  const std::string script = write_script(scratch.path(),
                                          "frames 3\n"
                                          "click Stages/Bundled\n"
                                          "click Stages/bundled paddler-follow\n"
                                          "click Path/preset s-curve\n"
                                          "expect path_points >= 2\n"
                                          "expect brains >= 1\n"
                                          "click Stages/Race\n"
                                          "wait_until race_followers == 2 60\n"  // its one brain and the stage-1 gait
                                          "frames 60\n"
                                          "screenshot " +
                                              shot +
                                              "\n"
                                              "expect race_followers == 2\n"
                                              "expect errors == 0\n");
  const CommandResult r = run_window("--script " + script + " --out-dir " + scratch.str());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("race: 1 brain(s) of 1 creature(s) and the stage-1 gait of paddler on path"), std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(shot));
}

TEST(GuiPointer, TheDemoLoopsWithoutItsMemoryGrowing) {
  const evo::test::ScratchDir scratch("gui_demo_loop");
  const int loops = 8;
  const CommandResult r =
      run_window("--demo --demo-loops " + std::to_string(loops) + " --demo-seconds 2 --out-dir " + scratch.str());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::regex line("demo: loop ([0-9]+) done, resident ([0-9.]+) MiB");
  std::vector<double> resident;
  for (std::sregex_iterator it(r.out.begin(), r.out.end(), line), end; it != end; ++it) {
    EXPECT_EQ(std::stoi((*it)[1]), int(resident.size()) + 1);
    resident.push_back(std::stod((*it)[2]));
  }
  ASSERT_EQ(int(resident.size()), loops) << r.out;
  std::printf("resident after each loop, MiB:");
  for (double m : resident) std::printf(" %.1f", m);
  std::printf("\n");
  // The first loops warm up (fonts, shaders, ODE's per-thread data, allocator pools); after
  // them the loop makes and drops the same things each time.
  EXPECT_LT(resident.back() - resident[1], 8.0) << r.out;
  // Each phase happened, said as it went.
  EXPECT_NE(r.out.find("demo: evolution of 30 bodies, seed 8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("follow the pointer: click or hold"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("evoquarium: "), std::string::npos) << r.out;  // no error said
  EXPECT_FALSE(fs::exists(scratch.path() / "evolution-001"));         // the demo saves no runs
}

}  // namespace
