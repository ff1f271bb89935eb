// The build identity ranks compare before any work: stable in a process, and a difference
// names the field.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "dist/build_identity.h"
#include "scratch_dir.h"

namespace {

using namespace evo::dist;

TEST(BuildIdentity, IsTheSameEachTimeAndNamesTheExecutableAndLibraries) {
  const BuildIdentity a = this_build(), b = this_build();
  EXPECT_EQ(a.encode(), b.encode());
  EXPECT_EQ(identity_difference(a, b), "");
  std::vector<std::string> names;
  for (const auto& [name, value] : a.fields) {
    names.push_back(name);
    EXPECT_FALSE(value.empty()) << name;
    EXPECT_NE(value, "unreadable") << name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"machine", "compiler", "executable", "ODE library", "maths library"}));
  EXPECT_EQ(BuildIdentity::decode(a.encode()).encode(), a.encode());
}

TEST(BuildIdentity, ADifferenceNamesTheFirstFieldThatDiffers) {
  BuildIdentity a = this_build();
  BuildIdentity b = a;
  b.fields[3].second = "0123456789abcdef";
  const std::string d = identity_difference(a, b);
  EXPECT_EQ(d.rfind("ODE library " + a.fields[3].second + " here, 0123456789abcdef there", 0), 0u) << d;
  b.fields.pop_back();
  b.fields[3] = a.fields[3];
  EXPECT_EQ(identity_difference(a, b).rfind("maths library", 0), 0u);
}

TEST(BuildIdentity, HashesAFileAsFnv1a) {
  const evo::test::ScratchDir d("identity");
  std::FILE* f = std::fopen(d.file("a").c_str(), "wb");
  std::fputs("a", f);
  std::fclose(f);
  EXPECT_EQ(file_hash(d.file("a")), "af63dc4c8601ec8c");  // FNV-1a 64 of "a" (published test vector)
  EXPECT_EQ(file_hash(d.file("missing")), "unreadable");
}

}  // namespace
