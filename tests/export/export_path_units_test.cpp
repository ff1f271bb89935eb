// export_creature with a path in body lengths: the "follow" clip is swum on the path scaled to
// the exported body, as `follow` would swim it.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "export/export_creature.h"
#include "export_fixtures.h"
#include "genome/expand.h"
#include "scratch_dir.h"

namespace evo::exporter {
namespace {

TEST(ExportCreature, ScalesAPathInBodyLengthsToTheBody) {
  const Creature creature = test::finned_with_brain();
  const double bl = body_length(expand(creature.genome));
  const test::ScratchDir dir("export_units");
  const std::string file = dir.file("bl.path.json");
  write_file_atomic(file, R"({"units": "body_lengths", "points": [[0, 0, 0], [2, 0, 0], [3, 0, 1]]})");
  CreatureExportOptions by_file;
  by_file.path_file = file;
  by_file.follow_seconds = 2.0;
  const CreatureExportReport a = export_creature(creature, dir.file("a.glb"), by_file);
  CreatureExportOptions in_metres;
  in_metres.path = make_path({{0, 0, 0}, {2 * bl, 0, 0}, {3 * bl, 0, bl}});
  in_metres.follow_seconds = 2.0;
  const CreatureExportReport b = export_creature(creature, dir.file("b.glb"), in_metres);
  EXPECT_GT(a.follow_progress, 0.0);
  EXPECT_DOUBLE_EQ(a.follow_progress, b.follow_progress);
  EXPECT_EQ(a.follow_keys, b.follow_keys);
  EXPECT_EQ(read_file(dir.file("a.glb")), read_file(dir.file("b.glb")));  // the same swim, the same file
}

}  // namespace
}  // namespace evo::exporter
