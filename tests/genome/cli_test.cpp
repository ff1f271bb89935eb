// The command line as a user runs it: `evoquarium random` and `evoquarium check`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/atomic_file.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "scratch_dir.h"

namespace evo {
namespace {

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// Each test writes into its own scratch directory, removed when the test ends.
class Cli : public testing::Test {
 protected:
  std::string temp(const std::string& name) const { return dir_.file(name); }

  // Runs the built binary with `args` (already shell-quoted where needed).
  Outcome run(const std::string& args) const {
    const std::string out = temp("stdout.txt"), err = temp("stderr.txt");
    const std::string cmd = std::string("'") + EVQ_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(cmd.c_str());
    Outcome r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
  }

 private:
  test::ScratchDir dir_{"genome_cli"};
};

TEST_F(Cli, RandomIsDeterministicAndCheckDescribesIt) {
  const std::string a = temp("a.creature.json"), b = temp("b.creature.json"), c = temp("c.creature.json");
  ASSERT_EQ(run("random --seed 42 --out '" + a + "'").exit_code, 0);
  ASSERT_EQ(run("random --seed 42 --out '" + b + "'").exit_code, 0);
  ASSERT_EQ(run("random --seed 43 --out '" + c + "' --phase-offsets").exit_code, 0);
  EXPECT_EQ(read_file(a), read_file(b));  // same seed, same bytes
  EXPECT_NE(read_file(a), read_file(c));
  EXPECT_TRUE(load_creature(c).genome.phase_offsets);
  EXPECT_FALSE(load_creature(a).genome.phase_offsets);

  const Outcome check = run("check --json '" + a + "'");
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const auto j = nlohmann::json::parse(check.out);
  const Creature creature = load_creature(a);
  const BodyPlan plan = expand(creature.genome);
  EXPECT_EQ(j.at("links").get<int>(), int(plan.parts.size()));
  EXPECT_EQ(j.at("dof").get<int>(), plan.dof());
  EXPECT_DOUBLE_EQ(j.at("body_length_m").get<double>(), body_length(plan));
  EXPECT_EQ(j.at("nodes").get<int>(), int(creature.genome.nodes.size()));
  EXPECT_EQ(j.at("edges").get<int>(), int(creature.genome.edges.size()));
  EXPECT_EQ(j.at("brains").get<int>(), 0);
  EXPECT_DOUBLE_EQ(j.at("period_s").get<double>(), creature.genome.period);

  const Outcome text = run("check '" + a + "'");
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("links: " + std::to_string(plan.parts.size())), std::string::npos) << text.out;
}

TEST_F(Cli, CheckTheFish) {
  const Outcome r = run(std::string("check --json '") + EVQ_SOURCE_DIR + "/assets/creatures/fish.creature.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("links").get<int>(), 3);
  EXPECT_EQ(j.at("dof").get<int>(), 2);
  EXPECT_EQ(j.at("drag").get<std::string>(), "crossflow");  // a file without the field
}

TEST_F(Cli, BadFileGivesOneLineNamingTheFieldAndANonZeroExit) {
  const std::string good = temp("good.creature.json"), bad = temp("bad.creature.json");
  ASSERT_EQ(run("random --seed 7 --out '" + good + "'").exit_code, 0);
  auto doc = nlohmann::ordered_json::parse(read_file(good));
  doc["genome"]["nodes"][0]["radius"] = 0.9;
  write_file_atomic(bad, doc.dump(2));
  const Outcome r = run("check '" + bad + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
  EXPECT_NE(r.err.find(bad + ": genome.nodes[0].radius: 0.9 is outside [0.1, 0.4]"), std::string::npos) << r.err;

  write_file_atomic(bad, std::string("\0\x01\xff garbage", 11));
  const Outcome g = run("check --json '" + bad + "'");
  EXPECT_NE(g.exit_code, 0);
  EXPECT_EQ(g.err.find('\n'), g.err.size() - 1) << g.err;

  const Outcome missing = run("check '" + temp("does-not-exist.json") + "'");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("does-not-exist.json"), std::string::npos);
}

TEST_F(Cli, RandomRefusesAnUnwritablePathAndNeedsItsOptions) {
  const Outcome r = run("random --seed 1 --out /nonexistent-dir/x.creature.json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/nonexistent-dir/x.creature.json"), std::string::npos) << r.err;
  EXPECT_NE(run("random --out '" + temp("x.json") + "'").exit_code, 0);  // --seed is required
  const Outcome help = run("random --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--phase-offsets"), std::string::npos);
  EXPECT_EQ(run("check --help").exit_code, 0);
}

}  // namespace
}  // namespace evo
