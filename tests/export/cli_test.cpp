// `evoquarium export` end to end: every file it writes goes through the Khronos glTF-Validator
// (tools/validate-gltf.js, node); bad input gives one line and no file.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <tiny_gltf.h>
#include "core/atomic_file.h"
#include "export_fixtures.h"
#include "genome/creature_file.h"
#include "scratch_dir.h"

namespace evo {
namespace {

struct Proc {
  int status = -1;
  std::string out, err;
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

Proc run(const std::string& command, const test::ScratchDir& dir) {
  const std::string out = dir.file(".stdout"), err = dir.file(".stderr");
  const int rc = std::system((command + " >" + quote(out) + " 2>" + quote(err)).c_str());
  Proc r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override { save_creature(creature_, test::finned_creature()); }
  Proc export_to(const std::string& args) {
    return run(std::string(EVQ_BINARY) + " export --creature " + quote(creature_) + " " + args, dir_);
  }
  // The validator's JSON report (and its exit status).
  nlohmann::json validate(const std::string& file) {
    const Proc r = run("node " + quote(std::string(EVQ_NODE_TOOLS) + "/validate-gltf.js") + " " + quote(file), dir_);
    EXPECT_NE(r.status, 2) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(r.status, j["errors"].get<int>() > 0 ? 1 : 0);
    return j;
  }
  void expect_valid(const std::string& args, const std::string& file) {
    const Proc r = export_to(args + " --out " + quote(file));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("5 parts"), std::string::npos) << r.out;
    const nlohmann::json report = validate(file);
    EXPECT_EQ(report["errors"], 0) << report.dump(1);
    // The exporter is meant to give the validator nothing to warn about.
    EXPECT_EQ(report["warnings"], 0) << report.dump(1);
  }

  test::ScratchDir dir_{"cli"};
  std::string creature_ = dir_.file("finned.creature.json");
};

TEST_F(ExportCli, SwimGlbValidates) { expect_valid("", dir_.file("finned.glb")); }
TEST_F(ExportCli, SwimEmbeddedGltfValidates) { expect_valid("--fps 24", dir_.file("finned.gltf")); }
TEST_F(ExportCli, SwimSideBufferGltfValidates) {
  expect_valid("--side-buffer", dir_.file("side.gltf"));
  EXPECT_TRUE(std::filesystem::exists(dir_.file("side.bin")));
}
TEST_F(ExportCli, SkinnedGlbValidates) { expect_valid("--skinned", dir_.file("skinned.glb")); }
TEST_F(ExportCli, SkinnedGltfValidates) { expect_valid("--skinned --fps 60", dir_.file("skinned.gltf")); }

TEST_F(ExportCli, FollowClipValidates) {
  save_creature(creature_, test::finned_with_brain());
  const std::string path = dir_.file("curve.path.json");
  write_file_atomic(path, "{\"points\": [[0, 0, 0], [2, 0, 0], [3, 1, 1]]}");
  const std::string out = dir_.file("follow.glb");
  expect_valid("--path " + quote(path) + " --seconds 3", out);
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(tinygltf::TinyGLTF().LoadBinaryFromFile(&m, &err, &warn, out)) << err;
  ASSERT_EQ(m.animations.size(), 2u);
  EXPECT_EQ(m.animations[1].name, "follow");
  EXPECT_NEAR(m.accessors[size_t(m.animations[1].samplers[0].input)].maxValues[0], 3.0, 1e-6);
}

TEST_F(ExportCli, ValidatorCatchesABrokenFile) {
  // The check above can fail: a truncated .glb gets errors and a non-zero status.
  const std::string good = dir_.file("good.glb"), bad = dir_.file("bad.glb");
  ASSERT_EQ(export_to("--out " + quote(good)).status, 0);
  const std::string bytes = read_file(good);
  write_file_atomic(bad, bytes.substr(0, bytes.size() / 2));
  const Proc r = run("node " + quote(std::string(EVQ_NODE_TOOLS) + "/validate-gltf.js") + " " + quote(bad), dir_);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["errors"].get<int>(), 0);
}

void expect_one_line_error(const Proc& r, const std::string& mentions) {
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
}

TEST_F(ExportCli, BadInputGivesOneLineAndNoFile) {
  const std::string garbage = dir_.file("garbage.creature.json");
  write_file_atomic(garbage, "{\"format\": \"evoquarium-creature\", \"version\": 1, \"genome\": 7}");
  const int before = dir_.entries() + 2;  // + the two path files written below
  expect_one_line_error(
      run(std::string(EVQ_BINARY) + " export --creature " + quote(garbage) + " --out " + quote(dir_.file("x.glb")),
          dir_),
      "garbage.creature.json");
  expect_one_line_error(run(std::string(EVQ_BINARY) + " export --creature " + quote(dir_.file("none.json")) +
                                " --out " + quote(dir_.file("x.glb")),
                            dir_),
                        "none.json");
  expect_one_line_error(export_to("--out " + quote(dir_.file("no_such_dir/x.glb"))), "x.glb");
  expect_one_line_error(export_to("--out " + quote(dir_.file("x.fbx"))), "x.fbx");
  // Paths: a broken file, and a creature without a brain to follow with.
  const std::string bad_path = dir_.file("bad.path.json"), good_path = dir_.file("good.path.json");
  write_file_atomic(bad_path, "{\"points\": [[0, 0, 0]]}");
  write_file_atomic(good_path, "{\"points\": [[0, 0, 0], [1, 0, 0]]}");
  expect_one_line_error(export_to("--path " + quote(bad_path) + " --out " + quote(dir_.file("x.glb"))),
                        "bad.path.json");
  expect_one_line_error(export_to("--path " + quote(good_path) + " --out " + quote(dir_.file("x.glb"))), "brain");
  EXPECT_EQ(dir_.entries(), before);
}

}  // namespace
}  // namespace evo
