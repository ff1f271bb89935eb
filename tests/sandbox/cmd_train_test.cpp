// The train and curriculum commands end to end: a default run trains on generated paths with
// bend outputs and saves that layout; the paper's form trains on --path; a resume of a
// curriculum run ends as an unbroken one; wrong combinations are one-line errors.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "run_command.h"
#include "scratch_dir.h"

namespace {

using Result = evo::test::CommandResult;

// Runs evoquarium with `args`.
Result run(const std::string& args) { return evo::test::run_command(std::string(EVQ_BINARY) + " " + args); }

const std::string kAssets = std::string(EVQ_SOURCE_DIR) + "/assets/";
const std::string kDarter = " --creature " + kAssets + "creatures/darter.creature.json";

nlohmann::json brain_of(const std::string& creature_file) {
  return nlohmann::json::parse(evo::read_file(creature_file))["brains"][0];
}

TEST(TrainCommand, ByDefaultTrainsOnGeneratedPathsWithBendOutputsAndResumesExactly) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_train");
  const std::string a = d.file("a"), b = d.file("b");
  const std::string small = kDarter + " --population 6 --steps 150 --curriculum-length 3 --seed 4";
  Result r = run("train" + small + " --generations 2 --out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("validation paths"), std::string::npos) << r.out;
  const nlohmann::json brain = brain_of(a + "/best.creature.json");
  EXPECT_EQ(brain["layout"], "bend");
  EXPECT_EQ(brain["trained_on"], "curriculum: 3 generated paths of 3 BL a generation, seed 4");
  EXPECT_EQ(brain["weights"].size(), 4u * (3 * 2 + 8) + (3 * 2 + 1) * 5u);  // 2 motors, 4 hidden, bend

  ASSERT_EQ(run("train" + small + " --generations 1 --out " + b).code, 0);
  r = run("train" + kDarter + " --generations 2 --resume --out " + b);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(evo::read_file(a + "/checkpoint.json"), evo::read_file(b + "/checkpoint.json"));
  EXPECT_EQ(evo::read_file(a + "/best.creature.json"), evo::read_file(b + "/best.creature.json"));
  r = run("train" + kDarter + " --generations 3 --curriculum 2 --resume --out " + b);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("settings.curriculum_paths"), std::string::npos) << r.out;
}

TEST(TrainCommand, ThePapersFormTrainsOnThePathAndSavesNoLayout) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_train_paper");
  const std::string path = " --path " + kAssets + "paths/train-wave.path.json";
  const Result r = run("train" + kDarter + path +
                       " --curriculum 0 --layout paper --population 4 --generations 1 --steps 50 --out " + d.file("p"));
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json brain = brain_of(d.file("p") + "/best.creature.json");
  EXPECT_EQ(brain.count("layout"), 0u);
  EXPECT_EQ(brain["trained_on"], "train-wave.path.json");
  EXPECT_EQ(brain["weights"].size(), 2u * (2 * 2 + 8) + (2 * 2 + 1) * 3u);
}

TEST(TrainCommand, APathWithTheCurriculumOrNoneWithoutItIsAnError) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_train_errors");
  Result r = run("train" + kDarter + " --path " + kAssets + "paths/train-wave.path.json --out " + d.file("x"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out.rfind("evoquarium: --path: the curriculum generates the training paths", 0), 0u) << r.out;
  r = run("train" + kDarter + " --curriculum 0 --out " + d.file("x"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--path: required without a curriculum (--recipe paper or --curriculum 0)"), std::string::npos)
      << r.out;
  EXPECT_EQ(d.entries(), 0);
}

TEST(TrainCommand, ARecipeIsItsOptionsAndAnOptionGivenChangesIt) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_train_recipe");
  const std::string swift = " --creature " + kAssets + "creatures/swift.creature.json";
  const std::string small = " --population 6 --steps 150 --curriculum-length 3 --seed 4 --generations 1 --threads 1";
  // fast: the fast-body recipe of docs/training.md, spelled out; --generations 1 overrides its 100.
  ASSERT_EQ(run("train" + swift + small + " --recipe fast --out " + d.file("fast")).code, 0);
  ASSERT_EQ(run("train" + swift + small +
                " --layout rudder --curriculum-ramp 30 --heading-failure-start 5 --fitness relative --k1 0.32"
                " --k2 2 --k3 0.32 --k4 1.5 --min-pace 0.33 --out " +
                d.file("flags"))
                .code,
            0);
  for (const char* f : {"/checkpoint.json", "/best.creature.json"})
    EXPECT_EQ(evo::read_file(d.file("fast") + f), evo::read_file(d.file("flags") + f)) << f;
  const nlohmann::json settings =
      nlohmann::json::parse(evo::read_file(d.file("fast") + "/checkpoint.json"))["settings"];
  EXPECT_EQ(settings["layout"], "rudder");
  EXPECT_EQ(settings["generations"], 1);
  EXPECT_EQ(settings["hidden"], 8);  // two per motor with bends: swift has 4
  EXPECT_EQ(brain_of(d.file("fast") + "/best.creature.json")["layout"], "rudder");

  // paper: the paper's form as the options always gave it.
  const std::string path = " --path " + kAssets + "paths/circle.path.json";
  ASSERT_EQ(run("train" + kDarter + small + path + " --recipe paper --out " + d.file("paper")).code, 0);
  ASSERT_EQ(run("train" + kDarter + small + path + " --curriculum 0 --layout paper --k4 0 --out " + d.file("old")).code,
            0);
  for (const char* f : {"/checkpoint.json", "/best.creature.json"})
    EXPECT_EQ(evo::read_file(d.file("paper") + f), evo::read_file(d.file("old") + f)) << f;
  EXPECT_EQ(brain_of(d.file("paper") + "/best.creature.json")["trained_on"], "circle.path.json");

  // A resumed run keeps its checkpoint's settings; an unknown recipe is refused.
  Result r = run("train" + swift + " --recipe fast --generations 2 --resume --out " + d.file("fast"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--recipe: a resumed run keeps the settings of " + d.file("fast") + "/checkpoint.json"),
            std::string::npos)
      << r.out;
  r = run("train" + swift + " --recipe quick --out " + d.file("q"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--recipe"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(d.file("q")));
}

TEST(TrainCommand, AFastBodyWithoutARecipeTrainsWithTheFastOneSaidOnceAlsoWithRestarts) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_train_default_recipe");
  // swift swims 2.40 BL/s: without --recipe it trains with fast, said once for the whole set.
  const std::string small = " --creature " + kAssets +
                            "creatures/swift.creature.json --population 6 --steps 150 --curriculum-length 3 "
                            "--generations 1 --threads 2 --restart-paths 2";
  const Result r = run("train" + small + " --restarts 2 --out " + d.file("r"));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string said = "train: this body swims 2.40 BL/s: --recipe fast, the default for bodies of 1.5 BL/s";
  const size_t first = r.out.find(said);
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(said, first + 1), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("restart 2 of 2"), std::string::npos) << r.out;
  for (const char* run_dir : {"/restart-1", "/restart-2"}) {
    const nlohmann::json settings =
        nlohmann::json::parse(evo::read_file(d.file("r") + run_dir + "/checkpoint.json"))["settings"];
    EXPECT_EQ(settings["layout"], "rudder") << run_dir;
    EXPECT_EQ(settings["relative_fitness"], true) << run_dir;
    EXPECT_EQ(settings["generations"], 1) << run_dir;  // the option given still changes its field
  }
  // Asked for, paths it is, with nothing said.
  const Result paths = run("train" + small + " --recipe paths --out " + d.file("p"));
  ASSERT_EQ(paths.code, 0) << paths.out;
  EXPECT_EQ(paths.out.find("train: this body swims"), std::string::npos) << paths.out;
  EXPECT_EQ(nlohmann::json::parse(evo::read_file(d.file("p") + "/checkpoint.json"))["settings"]["layout"], "bend");
}

TEST(TrainCommand, RestartsTrainOneRunPerSeedAndKeepTheOneThatFollowsBestOnSetOne) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_train_restarts");
  const std::string small = kDarter + " --population 6 --steps 150 --curriculum-length 3 --generations 1 --threads 2";
  Result r = run("train" + small + " --seed 4 --restarts 2 --restart-paths 2 --out " + d.file("r"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("restart 2 of 2, seed 5"), std::string::npos) << r.out;
  // Each restart is the run `train --seed S` makes on its own.
  ASSERT_EQ(run("train" + small + " --seed 5 --out " + d.file("alone")).code, 0);
  EXPECT_EQ(evo::read_file(d.file("r") + "/restart-2/checkpoint.json"),
            evo::read_file(d.file("alone") + "/checkpoint.json"));
  EXPECT_EQ(nlohmann::json::parse(evo::read_file(d.file("r") + "/restart-1/checkpoint.json"))["settings"]["seed"], 4);
  // restarts.csv: a row per restart, one kept, and the kept one's file is the result.
  const std::string csv = evo::read_file(d.file("r") + "/restarts.csv");
  std::vector<std::vector<std::string>> rows;
  size_t start = csv.find('\n') + 1;
  while (start < csv.size()) {
    const size_t end = csv.find('\n', start);
    std::vector<std::string> cells;
    size_t a = start;
    for (size_t comma; (comma = csv.find(',', a)) < end; a = comma + 1) cells.push_back(csv.substr(a, comma - a));
    cells.push_back(csv.substr(a, end - a));
    rows.push_back(cells);
    start = end + 1;
  }
  ASSERT_EQ(rows.size(), 2u) << csv;
  int kept = -1;
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 10u) << csv;
    EXPECT_EQ(rows[k][0], std::to_string(1 + k));
    EXPECT_EQ(rows[k][1], std::to_string(4 + k));
    if (rows[k][9] == "1") {
      EXPECT_EQ(kept, -1) << csv;
      kept = int(k);
    }
  }
  ASSERT_GE(kept, 0) << csv;
  EXPECT_EQ(evo::read_file(d.file("r") + "/best.creature.json"),
            evo::read_file(d.file("r") + "/restart-" + std::to_string(kept + 1) + "/best.creature.json"));
  // The kept one is no worse than the other: fewer heading failures, or as many and no farther.
  const auto& k = rows[size_t(kept)];
  const auto& o = rows[size_t(1 - kept)];
  EXPECT_TRUE(
      std::stoi(k[2]) < std::stoi(o[2]) ||
      (k[2] == o[2] && (std::stoi(k[3]) < std::stoi(o[3]) || (k[3] == o[3] && std::stod(k[4]) <= std::stod(o[4])))))
      << csv;
  // Resumed, each restart is finished already: the same choice and files.
  const std::string before = evo::read_file(d.file("r") + "/restarts.csv");
  const std::string second = evo::read_file(d.file("r") + "/restart-2/checkpoint.json");
  r = run("train" + kDarter + " --restarts 2 --restart-paths 2 --seed 4 --resume --out " + d.file("r"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(evo::read_file(d.file("r") + "/restarts.csv"), before);
  // Stopped before the second began: resumed without the seed or the options, it begins as the
  // first did (its settings, the next seed) and the set ends as an unbroken one.
  std::filesystem::remove_all(d.file("r") + "/restart-2");
  r = run("train" + kDarter + " --restarts 2 --restart-paths 2 --resume --threads 2 --out " + d.file("r"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("restart 2 of 2, seed 5"), std::string::npos) << r.out;
  EXPECT_EQ(evo::read_file(d.file("r") + "/restart-2/checkpoint.json"), second);
  EXPECT_EQ(evo::read_file(d.file("r") + "/restarts.csv"), before);
  // Nothing to resume: a one-line error naming the first restart's checkpoint.
  r = run("train" + kDarter + " --restarts 2 --resume --out " + d.file("none"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(d.file("none") + "/restart-1/checkpoint.json"), std::string::npos) << r.out;
}

TEST(CurriculumCommand, WritesTheGeneratedPathsSizedForTheCreature) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_curriculum");
  const Result r = run("curriculum" + kDarter + " --seed 9 --paths 3 --length 6 --difficulty 1 --out " + d.file("c"));
  ASSERT_EQ(r.code, 0) << r.out;
  for (int i = 0; i < 3; ++i) {
    const auto p = nlohmann::json::parse(evo::read_file(d.file("c") + "/path-0" + std::to_string(i) + ".path.json"));
    double length = 0.0;
    for (size_t k = 1; k < p["points"].size(); ++k) {
      double s = 0.0;
      for (int c = 0; c < 3; ++c) s += std::pow(double(p["points"][k][c]) - double(p["points"][k - 1][c]), 2);
      length += std::sqrt(s);
    }
    EXPECT_NEAR(length, 6.0 * 1.682, 0.01);  // 6 body lengths of the 1.68 m darter
  }
  // The same seed, the same files.
  ASSERT_EQ(run("curriculum" + kDarter + " --seed 9 --paths 3 --length 6 --difficulty 1 --out " + d.file("e")).code, 0);
  EXPECT_EQ(evo::read_file(d.file("c") + "/path-02.path.json"), evo::read_file(d.file("e") + "/path-02.path.json"));
}

}  // namespace
