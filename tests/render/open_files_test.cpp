// Opening what the user gives: creature and path files on the command line, and dropped on
// the window (the script's drop step queues them as GLFW's drop callback does).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "assets.h"
#include "brain/path.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scratch_dir.h"
#include "window_run.h"

namespace {

namespace fs = std::filesystem;
using evo::test::run_command;
using evo::test::run_in_window;
using evo::test::under_xvfb;

using evo::test::asset;

size_t links_of(const std::string& creature_file) {
  return evo::expand(evo::load_creature(creature_file).genome).parts.size();
}

TEST(OpenFiles, DroppedFilesOpenACreatureAndAPathAndABadOneChangesNothing) {
  const evo::test::ScratchDir scratch("open_drop");
  const std::string paddler = asset("creatures/paddler.creature.json");
  const std::string circle = asset("paths/circle.path.json");
  const std::string bad_creature = scratch.file("broken.creature.json");
  const std::string bad_path = scratch.file("one-point.path.json");
  const std::string notes = scratch.file("notes.txt");
  std::ofstream(bad_creature) << "{\"format\": \"evoquarium-creature\", \"version\": 1, ";
  std::ofstream(bad_path) << "{\"points\": [[0, 0, 0]]}";
  std::ofstream(notes) << "not a creature\n";
  const size_t paddler_links = links_of(paddler);
  // The sandbox opens on the first bundled creature: it must differ from the paddler to tell.
  ASSERT_NE(links_of(asset("creatures/darter-follow.creature.json")), paddler_links);
  const size_t circle_points = evo::load_path(circle).points.size();

  const fs::path script = scratch.path() / "drop.script";
  std::ofstream(script) << "frames 3\n"
                           "expect errors == 0\n"
                           "drop "
                        << paddler
                        << "\n"
                           "frames 2\n"
                           "expect links == "
                        << paddler_links
                        << "\n"
                           "expect brains == 0\n"
                           "drop "
                        << bad_creature
                        << "\n"
                           "frames 2\n"
                           "expect errors == 1\n"
                           "expect links == "
                        << paddler_links
                        << "\n"
                           "drop "
                        << circle
                        << "\n"
                           "frames 2\n"
                           "expect path_points == "
                        << circle_points
                        << "\n"
                           "drop "
                        << bad_path << " " << notes
                        << "\n"
                           "frames 2\n"
                           "expect errors == 3\n"
                           "expect path_points == "
                        << circle_points
                        << "\n"
                           "expect links == "
                        << paddler_links << "\n";
  const auto r =
      run_in_window(under_xvfb("--script " + script.string() + " --size 640 480 --out-dir " + scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;  // every expect held
  EXPECT_NE(r.out.find("opened " + paddler), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evoquarium: " + bad_creature + ": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": " + std::to_string(circle_points) + " points"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evoquarium: " + bad_path + ": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evoquarium: " + notes + ": not a creature (.creature.json) or path (.path.json) file"),
            std::string::npos)
      << r.out;
}

TEST(OpenFiles, FilesOnTheCommandLineOpenInOrderAndABrainFollowsThePathItIsGiven) {
  const evo::test::ScratchDir scratch("open_args");
  const std::string follower = asset("creatures/paddler-follow.creature.json");
  const std::string circle = asset("paths/circle.path.json");
  const std::string missing = scratch.file("missing.creature.json");
  ASSERT_FALSE(evo::load_creature(follower).brains.empty());
  const fs::path script = scratch.path() / "args.script";
  std::ofstream(script) << "frames 2\n"
                           "expect links == "
                        << links_of(follower)
                        << "\n"
                           "expect path_points == "
                        << evo::load_path(circle).points.size()
                        << "\n"
                           "wait_until following == 1 60\n"
                           "expect errors == 1\n";
  // A file that cannot be read is an error in the status line; the sandbox keeps running.
  const auto r = run_in_window(under_xvfb("--script " + script.string() + " --size 640 480 --out-dir " + scratch.str() +
                                          " " + follower + " " + circle + " " + missing));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("opened " + follower), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evoquarium: " + missing + ": cannot read"), std::string::npos) << r.out;
}

TEST(OpenFiles, AMistypedCommandIsNotTakenForAFile) {
  const auto r = run_command(std::string(EVQ_BINARY) + " evolv");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("evoquarium: evolv: not a command"), std::string::npos) << r.out;
}

}  // namespace
