// The evolve and swim commands end to end: files written, resume equal to an unbroken run,
// one-line errors with a non-zero exit; and every command's real-valued options refuse NaN.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "run_command.h"
#include "scratch_dir.h"

namespace {

using Result = evo::test::CommandResult;

// Runs evoquarium with `args`.
Result run(const std::string& args) { return evo::test::run_command(std::string(EVQ_BINARY) + " " + args); }

TEST(EvolveCommand, WritesTheRunAndResumesExactly) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_evolve");
  const std::string a = (d.path() / "a").string(), b = (d.path() / "b").string();
  const std::string common = " --population 12 --steps 120 --seed 5";
  Result r = run("evolve" + common + " --generations 3 --threads 2 --out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string evolve_out = r.out;
  for (const char* f : {"best.creature.json", "checkpoint.json", "generations.csv", "population/000.creature.json",
                        "population/001.creature.json"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(a) / f)) << f;
  const std::string csv = evo::read_file(a + "/generations.csv");
  EXPECT_EQ(
      csv.rfind("generation,best,mean,min,blowups,cutoffs,evals_per_s,seconds,evaluations,reused,best_bl_per_s\n", 0),
      0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);

  // Two generations, then resumed to three on one thread: the same best creature, bit for bit.
  ASSERT_EQ(run("evolve" + common + " --generations 2 --out " + b).code, 0);
  r = run("evolve --generations 3 --threads 1 --resume --out " + b);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(evo::read_file(a + "/best.creature.json"), evo::read_file(b + "/best.creature.json"));

  // The run ends by saying how fast its best swims: what `swim` measures (10 s from rest).
  r = run("swim --json --creature " + a + "/best.creature.json");
  ASSERT_EQ(r.code, 0) << r.out;
  char said[64];
  std::snprintf(said, sizeof said, "= %.3f body lengths/s",
                nlohmann::json::parse(r.out)["speed_bl_per_s"].get<double>());
  EXPECT_NE(evolve_out.find(said), std::string::npos) << said << "\n" << evolve_out;

  r = run("swim --seconds 2 --json --creature " + a + "/best.creature.json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"distance_m", "speed_m_per_s", "body_length_m", "speed_bl_per_s", "blew_up"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["speed_m_per_s"].get<double>(), j["distance_m"].get<double>() / 2.0, 1e-9);
  EXPECT_NEAR(j["speed_bl_per_s"].get<double>(), j["speed_m_per_s"].get<double>() / j["body_length_m"].get<double>(),
              1e-9);
  EXPECT_EQ(j["dt"].get<double>(), 0.01);

  // A finer step for checking convergence: the same simulated time in 4x the steps.
  r = run("swim --seconds 2 --dt 0.0025 --json --creature " + a + "/best.creature.json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto fine = nlohmann::json::parse(r.out);
  EXPECT_EQ(fine["dt"].get<double>(), 0.0025);
  EXPECT_NEAR(fine["seconds"].get<double>(), 2.0, 1e-9);
  EXPECT_NE(run("swim --dt 0.5 --creature " + a + "/best.creature.json").code, 0);
}

TEST(EvolveCommand, TheDragModelIsChosenOnceAndKeptOnResume) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  // The bundled open-ends champion swims three times as far in its own water, which its
  // file names, as in the default one.
  const std::string streak = std::string(EVQ_SOURCE_DIR) + "/tests/evolve/data/streak.creature.json";
  Result r = run("swim --seconds 5 --json --creature " + streak);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto open = nlohmann::json::parse(r.out);
  EXPECT_EQ(open["drag"].get<std::string>(), "open-ends");
  r = run("swim --seconds 5 --json --drag crossflow --creature " + streak);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto cross = nlohmann::json::parse(r.out);
  EXPECT_EQ(cross["drag"].get<std::string>(), "crossflow");
  EXPECT_GT(open["distance_m"].get<double>(), 2.5 * cross["distance_m"].get<double>());
  r = run("swim --drag syrup --creature " + streak);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--drag: syrup not in"), std::string::npos) << r.out;

  const evo::test::ScratchDir d("cmd_evolve");
  const std::string c = (d.path() / "c").string();
  ASSERT_EQ(run("evolve --population 6 --generations 1 --steps 20 --drag paper --out " + c).code, 0);
  EXPECT_NE(evo::read_file(c + "/checkpoint.json").find("\"drag\": \"paper\""), std::string::npos);
  // The creatures it writes remember their physics and water, and swim in them unless told
  // otherwise.
  const std::string best = evo::read_file(c + "/best.creature.json");
  EXPECT_NE(best.find("\"physics\": \"muscle\""), std::string::npos);
  EXPECT_NE(best.find("\"drag\": \"paper\""), std::string::npos);
  r = run("swim --seconds 1 --json --creature " + c + "/best.creature.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["drag"].get<std::string>(), "paper");
  r = run("evolve --generations 2 --drag reactive --resume --out " + c);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("settings.sim.drag: paper in the checkpoint"), std::string::npos) << r.out;
  EXPECT_EQ(run("evolve --generations 2 --drag paper --resume --out " + c).code, 0);
  // The fitness's unit is chosen once too.
  const std::string f = (d.path() / "f").string();
  ASSERT_EQ(run("evolve --population 6 --generations 1 --steps 20 --fitness body-lengths --out " + f).code, 0);
  EXPECT_NE(evo::read_file(f + "/checkpoint.json").find("\"fitness_in_body_lengths\": true"), std::string::npos);
  r = run("evolve --generations 2 --fitness metres --resume --out " + f);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("settings.fitness_in_body_lengths: 1 in the checkpoint"), std::string::npos) << r.out;
  // And the cost budget: saved, and a resume with another refused.
  const std::string b = (d.path() / "b").string();
  r = run("evolve --population 6 --generations 1 --steps 20 --max-cost-of-transport 0.3 --out " + b);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("cost of transport budget 0.3"), std::string::npos) << r.out;
  EXPECT_NE(evo::read_file(b + "/checkpoint.json").find("\"max_cost_of_transport\": 0.3"), std::string::npos);
  r = run("evolve --generations 2 --max-cost-of-transport 0.25 --resume --out " + b);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("settings.max_cost_of_transport: 0.3 in the checkpoint, "
                       "--max-cost-of-transport 0.25 given"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  r = run("evolve --generations 2 --max-cost-of-transport 0.3 --resume --out " + b);
  EXPECT_EQ(r.code, 0) << r.out;
  // A run without a budget cannot be resumed with one.
  r = run("evolve --generations 2 --max-cost-of-transport 0.3 --resume --out " + f);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("settings.max_cost_of_transport: 0 in the checkpoint"), std::string::npos) << r.out;
  // The steering term likewise.
  const std::string t = (d.path() / "t").string();
  r = run("evolve --population 4 --generations 1 --steps 20 --steer-radius 2 --steer-samples 2 --out " + t);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("steering aim 2 BL at 1 BL/s over 2 commands"), std::string::npos) << r.out;
  EXPECT_NE(evo::read_file(t + "/checkpoint.json").find("\"radius_bl\": 2.0"), std::string::npos);
  EXPECT_EQ(evo::read_file(t + "/checkpoint.json").find("\"power\""), std::string::npos);  // the default: unwritten
  for (const char* other : {"--steer-radius 3", "--steer-speed 2", "--steer-samples 4", "--steer-power 1"}) {
    r = run(std::string("evolve --generations 2 --resume ") + other + " --out " + t);
    EXPECT_NE(r.code, 0) << other;
    EXPECT_NE(r.out.find("in the checkpoint, " + std::string(other) + " given"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  r = run("evolve --generations 2 --steer-radius 2 --resume --out " + t);
  EXPECT_EQ(r.code, 0) << r.out;
  // Another power is written, shown and kept on resume.
  const std::string p = (d.path() / "p").string();
  r = run("evolve --population 4 --generations 1 --steps 20 --steer-radius 1 --steer-samples 2 --steer-power 1 --out " +
          p);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("over 2 commands, power 1"), std::string::npos) << r.out;
  EXPECT_NE(evo::read_file(p + "/checkpoint.json").find("\"power\": 1.0"), std::string::npos);
  r = run("evolve --generations 2 --resume --steer-power 0.5 --out " + p);
  EXPECT_NE(r.out.find("settings.steer.power: 1 in the checkpoint, --steer-power 0.5 given"), std::string::npos)
      << r.out;
  r = run("evolve --generations 2 --resume --out " + p);
  EXPECT_EQ(r.code, 0) << r.out;
  r = run("evolve --population 6 --generations 1 --steps 20 --fitness furlongs --out " + f + "x");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--fitness: furlongs not in"), std::string::npos) << r.out;
  // Servo-era waters are for old files only: a new run cannot choose them.
  r = run("evolve --population 6 --generations 1 --steps 20 --drag open-ends --out " + c + "x");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--drag: open-ends not in"), std::string::npos) << r.out;
}

TEST(EvolveCommand, BadInputGivesOneLineAndNonZeroExit) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_evolve");
  Result r = run("evolve --resume --out " + (d.path() / "none").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("checkpoint.json: cannot read"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;

  r = run("swim --creature " + (d.path() / "missing.creature.json").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("missing.creature.json"), std::string::npos) << r.out;

  const std::string c = (d.path() / "c").string();
  ASSERT_EQ(run("evolve --population 6 --generations 1 --steps 20 --out " + c).code, 0);
  r = run("evolve --population 7 --generations 2 --resume --out " + c);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("settings.population"), std::string::npos) << r.out;
}

// Breeding on from a creature: generation 0 holds the file's genome once, unchanged, and its
// mutants in the other slots; one thread gives the run that two threads give; a founder from
// another world, or --from with --resume, is a one-line refusal naming the file and the field.
TEST(EvolveCommand, BreedsOnFromACreatureFileAndRefusesOneFromAnotherWorld) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_evolve");
  const std::string founder = std::string(EVQ_SOURCE_DIR) + "/assets/creatures/clapper.creature.json";
  const std::string a = (d.path() / "a").string(), b = (d.path() / "b").string();
  const std::string common = " --population 6 --generations 1 --steps 300 --phase-offsets --fitness body-lengths";
  Result r = run("evolve" + common + " --threads 2 --from " + founder + " --out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("bred on from 1 creature file"), std::string::npos) << r.out;
  const auto checkpoint = nlohmann::json::parse(evo::read_file(a + "/checkpoint.json"));
  const auto founder_genome = nlohmann::json::parse(evo::read_file(founder))["genome"];
  int unchanged = 0, founders = 0;
  for (const auto& ind : checkpoint["population"]) {
    founders += ind["origin"] == "founder";
    unchanged += ind["creature"]["genome"] == founder_genome;
  }
  EXPECT_EQ(founders, 6);
  EXPECT_EQ(unchanged, 1);
  // One thread gives the same run.
  ASSERT_EQ(run("evolve" + common + " --threads 1 --from " + founder + " --out " + b).code, 0);
  EXPECT_EQ(evo::read_file(a + "/best.creature.json"), evo::read_file(b + "/best.creature.json"));

  r = run("evolve --generations 2 --resume --from " + founder + " --out " + a);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--from starts a run"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;

  const std::string servo = std::string(EVQ_SOURCE_DIR) + "/assets/creatures/darter.creature.json";
  r = run("evolve" + common + " --from " + servo + " --out " + (d.path() / "c").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("darter.creature.json: physics: servo"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  r = run("evolve --population 6 --generations 1 --steps 300 --from " + founder + " --out " +
          (d.path() / "e").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("clapper.creature.json: genome.phase_offsets: true"), std::string::npos) << r.out;
}

// A range check alone lets NaN through (it fails every comparison): `swim --seconds nan` used
// to swim for NaN seconds and exit 0, `export --fps nan` wrote a clip.
TEST(Commands, EveryRealValuedOptionRefusesNotANumber) {
  if (!std::filesystem::exists(EVQ_BINARY)) GTEST_SKIP() << "evoquarium not built";
  const evo::test::ScratchDir d("cmd_nan");
  const std::string assets = std::string(EVQ_SOURCE_DIR) + "/assets/";
  const std::string creature = " --creature " + assets + "creatures/darter-follow.creature.json";
  const std::string path = " --path " + assets + "paths/train-wave.path.json";
  const struct {
    std::string command, option;
  } cases[] = {
      {"swim" + creature, "--seconds"},
      {"swim" + creature, "--dt"},
      {"evolve --population 2 --generations 1 --steps 10 --out " + d.file("evolve"), "--max-cost-of-transport"},
      {"evolve --population 2 --generations 1 --steps 10 --out " + d.file("evolve"), "--steer-radius"},
      {"evolve --population 2 --generations 1 --steps 10 --out " + d.file("evolve"), "--steer-speed"},
      {"export" + creature + " --out " + d.file("x.glb"), "--seconds"},
      {"export" + creature + " --out " + d.file("x.glb"), "--fps"},
      // Small enough that a run let through by mistake ends in a moment.
      {"train" + creature + path + " --population 2 --generations 1 --steps 10 --out " + d.file("train"),
       "--heading-failure"},
      {"follow" + creature + path + " --report " + d.file("r.json"), "--seconds"},
  };
  for (const auto& c : cases)
    for (const char* value : {"nan", "NaN", "-nan", "inf"}) {
      const Result r = run(c.command + " " + c.option + " " + value);
      EXPECT_NE(r.code, 0) << c.command << " " << c.option << " " << value;
      EXPECT_EQ(r.out.find(c.option + ": Value " + value + " not in range"), 0u) << r.out;
    }
  EXPECT_EQ(d.entries(), 0);  // nothing written, not even in part
}

}  // namespace
