// `evoquarium targets` as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "assets.h"
#include "core/atomic_file.h"
#include "scratch_dir.h"
#include "subcommand.h"

namespace evo {
namespace {

using evo::test::asset;

int targets(const test::ScratchDir& dir, const std::string& args, std::string* out, std::string* err) {
  const test::Outcome r = test::run_subcommand(dir, "targets", args);
  *out = r.out;
  *err = r.err;
  return r.code;
}

TEST(TargetsCommand, CountsTheTargetsReachedAndRefusesACreatureWithoutABrain) {
  const test::ScratchDir dir("targets_cmd");
  std::string out, err;
  // Targets half a body length away are within a body length at once.
  ASSERT_EQ(targets(dir,
                    "--creature '" + asset("creatures/darter-follow.creature.json") +
                        "' --jumps 3 --interval 2 --distance 0.5",
                    &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("reached 3 of 3"), std::string::npos) << out;
  EXPECT_NE(out.find("target 3: within 1 BL after 0.0 s"), std::string::npos) << out;
  EXPECT_EQ(targets(dir, "--creature '" + asset("creatures/darter.creature.json") + "'", &out, &err), 2);
  EXPECT_NE(err.find("darter.creature.json: brains: the creature has no brain"), std::string::npos) << err;
  EXPECT_NE(
      targets(dir, "--creature '" + asset("creatures/darter-follow.creature.json") + "' --interval nan", &out, &err),
      0);
}

}  // namespace
}  // namespace evo
