// The panels' damage: what must be drawn again between two drawings, and nothing more.
#include "render/ui_damage.h"

#include <gtest/gtest.h>

namespace evo {
namespace {

// A quad of two triangles (as ImGui draws a glyph or a filled rectangle) appended to a list.
void add_quad(UiList* list, float x0, float y0, float x1, float y1, uint32_t colour) {
  const uint32_t base = uint32_t(list->vertices.size());
  list->vertices.push_back({x0, y0, 0, 0, colour});
  list->vertices.push_back({x1, y0, 1, 0, colour});
  list->vertices.push_back({x1, y1, 1, 1, colour});
  list->vertices.push_back({x0, y1, 0, 1, colour});
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) list->indices.push_back(base + i);
}

// A window: a background and a row of ten glyphs, 8 px apart, one draw command.
UiList window(uint64_t key, float x, float y, int changed_glyph = -1, bool extra_glyph = false) {
  UiList l;
  l.key = key;
  add_quad(&l, x, y, x + 200, y + 100, 0xff202020u);
  for (int g = 0; g < 10; ++g) {
    const float gx = x + 10 + 8 * g;
    add_quad(&l, gx, y + 10, gx + 7, y + 22, g == changed_glyph ? 0xff0000ffu : 0xffffffffu);
    if (extra_glyph && g == 4) add_quad(&l, gx + 3, y + 30, gx + 10, y + 42, 0xffffffffu);
  }
  UiCommand c;
  c.clip[0] = x;
  c.clip[1] = y;
  c.clip[2] = x + 200;
  c.clip[3] = y + 100;
  c.texture = 1;
  c.index_count = uint32_t(l.indices.size());
  l.commands.push_back(c);
  return l;
}

// The rectangle as x0, y0, x1, y1, for one comparison with what a test expects.
std::vector<int> corners(const UiRect& r) { return {r.x0, r.y0, r.x1, r.y1}; }

UiPicture picture(std::vector<UiList> lists) {
  UiPicture p;
  p.width = 1280;
  p.height = 720;
  p.lists = std::move(lists);
  return p;
}

TEST(UiDamage, TheSameDrawingNeedsNothingDrawnAgain) {
  const UiPicture a = picture({window(1, 0, 0), window(2, 400, 300)});
  EXPECT_TRUE(ui_damage(a, a).empty());
}

TEST(UiDamage, OneGlyphThatChangedIsTheOnlyPartDrawnAgain) {
  const UiPicture a = picture({window(1, 0, 0), window(2, 400, 300)});
  const UiPicture b = picture({window(1, 0, 0), window(2, 400, 300, 3)});
  const std::vector<UiRect> d = ui_damage(a, b);
  ASSERT_EQ(d.size(), 1u);
  // Glyph 3 of the second window: x 434..441, y 310..322, one pixel more on each side.
  EXPECT_EQ(corners(d[0]), (std::vector<int>{433, 309, 442, 323}));
}

TEST(UiDamage, AGlyphInsertedShiftsTheOthersInTheBuffersButOnlyItIsDrawnAgain) {
  const UiPicture a = picture({window(1, 100, 100)});
  const UiPicture b = picture({window(1, 100, 100, -1, true)});
  const std::vector<UiRect> d = ui_damage(a, b);
  ASSERT_EQ(d.size(), 1u);
  // The extra glyph after glyph 4: x 145..152, y 130..142.
  EXPECT_EQ(corners(d[0]), (std::vector<int>{144, 129, 153, 143}));
  // And taken away again.
  EXPECT_EQ(ui_damage(b, a).size(), 1u);
  EXPECT_EQ(ui_damage(b, a)[0].x0, 144);
}

TEST(UiDamage, TwoWindowsThatChangedAreTwoRectanglesAndOverlappingOnesAreMerged) {
  const UiPicture a = picture({window(1, 0, 0), window(2, 400, 300)});
  const UiPicture b = picture({window(1, 0, 0, 0), window(2, 400, 300, 9)});
  EXPECT_EQ(ui_damage(a, b).size(), 2u);
  // Windows 5 px apart whose changed glyphs' rectangles (padded by a pixel) overlap.
  const UiPicture c = picture({window(1, 0, 0), window(2, 5, 0)});
  const UiPicture e = picture({window(1, 0, 0, 0), window(2, 5, 0, 0)});
  const std::vector<UiRect> d = ui_damage(c, e);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x0, 9);
  EXPECT_EQ(d[0].x1, 23);
}

TEST(UiDamage, WindowsOpenedClosedOrReorderedRedrawTheWholeDisplay) {
  const UiPicture a = picture({window(1, 0, 0), window(2, 400, 300)});
  for (const UiPicture& b : {picture({window(2, 400, 300), window(1, 0, 0)}), picture({window(1, 0, 0)})}) {
    const std::vector<UiRect> d = ui_damage(a, b);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(corners(d[0]), (std::vector<int>{0, 0, 1280, 720}));
  }
  UiPicture resized = a;
  resized.width = 1000;
  EXPECT_EQ(ui_damage(a, resized)[0].x1, 1000);
}

TEST(UiDamage, AChangedClipComparesTheWholeListAndDamageStaysInsideTheClips) {
  const UiPicture a = picture({window(1, 0, 0)});
  UiPicture b = a;
  // The command is split in two with the same triangles, the second half clipped narrower:
  // only the glyphs the narrower clip cuts can look different.
  UiList& l = b.lists[0];
  UiCommand second = l.commands[0];
  l.commands[0].index_count = 6 * 6;  // background and glyphs 0-4
  second.first_index = 6 * 6;
  second.index_count = uint32_t(l.indices.size()) - 6 * 6;
  second.clip[2] = 70;  // glyphs 5-9 start at x 50, 58, 66, 74, 82
  l.commands.push_back(second);
  const std::vector<UiRect> d = ui_damage(a, b);
  ASSERT_EQ(d.size(), 1u);
  // From glyph 5's left edge, less a pixel, to glyph 9's right edge (old clip), plus a pixel.
  EXPECT_EQ(corners(d[0]), (std::vector<int>{49, 9, 90, 23}));
}

TEST(UiDamage, ACallbackCountsAsChangedOverItsClip) {
  UiPicture a = picture({window(1, 0, 0)});
  UiCommand cb;
  cb.callback = true;
  cb.clip[0] = 300;
  cb.clip[1] = 200;
  cb.clip[2] = 340;
  cb.clip[3] = 260;
  a.lists[0].commands.push_back(cb);
  const std::vector<UiRect> d = ui_damage(a, a);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x0, 299);
  EXPECT_EQ(d[0].x1, 341);
}

}  // namespace
}  // namespace evo
