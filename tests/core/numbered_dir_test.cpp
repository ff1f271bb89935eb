#include "core/numbered_dir.h"

#include <gtest/gtest.h>
#include <filesystem>

#include "core/error.h"
#include "scratch_dir.h"

namespace evo {
namespace {

TEST(NumberedDir, EachCallMakesTheNextFolderAndNeverReusesOne) {
  const test::ScratchDir d("numbered");
  const std::string parent = d.file("runs");  // made on the way
  EXPECT_EQ(make_numbered_dir(parent, "evolution"), parent + "/evolution-001");
  EXPECT_EQ(make_numbered_dir(parent, "evolution"), parent + "/evolution-002");
  std::filesystem::create_directory(parent + "/evolution-003");  // taken by someone else
  EXPECT_EQ(make_numbered_dir(parent, "evolution"), parent + "/evolution-004");
  std::filesystem::remove(parent + "/evolution-001");  // a gap is filled
  EXPECT_EQ(make_numbered_dir(parent, "evolution"), parent + "/evolution-001");
  EXPECT_TRUE(std::filesystem::is_directory(parent + "/evolution-004"));
}

TEST(NumberedDir, AParentThatCannotBeMadeIsNamedInTheError) {
  const test::ScratchDir d("numbered");
  const std::string file = d.file("a-file");
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_TRUE(f);
  std::fclose(f);
  try {
    make_numbered_dir(file + "/runs", "evolution");
    FAIL() << "made a folder under a file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a-file/runs: cannot create directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evo
