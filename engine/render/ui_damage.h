#pragma once
// What part of the panels changed between two drawings, so the panels' layer (ui_layer.h) is
// drawn again only there. Under Mesa's software renderer the panels cost 11-13 ms a frame
// to blend; a counter that ticks changes a few glyphs (docs/decisions.md, Where a frame goes).
//
// The rule that keeps the picture exact: within each draw command, the triangles common to
// the start of both drawings (the longest common prefix) and to their end (the longest
// common suffix) are the same triangles in the same order; only the ones between differ. A
// pixel outside every differing triangle is covered by the same triangles in the same order
// in both drawings, so it blends to the same colour. Redrawing every triangle, clipped to a
// rectangle that holds the differing ones, therefore gives the new drawing everywhere.
#include <cstdint>
#include <vector>

struct ImDrawData;

namespace evo {

// ImDrawVert's fields, copied: the position, the texture coordinate, the packed colour.
struct UiVertex {
  float x = 0, y = 0, u = 0, v = 0;
  uint32_t colour = 0;
  bool operator==(const UiVertex& o) const {
    return x == o.x && y == o.y && u == o.u && v == o.v && colour == o.colour;
  }
};

struct UiCommand {
  float clip[4] = {0, 0, 0, 0};  // x0, y0, x1, y1 in the panels' coordinates
  uint64_t texture = 0;
  uint32_t first_index = 0, index_count = 0, vertex_offset = 0;
  bool callback = false;  // a user callback draws what it likes: its whole clip changes
};

// One window's (or the foreground's) list: ImDrawList, copied.
struct UiList {
  uint64_t key = 0;  // which list (ImGui keeps one per window): a list that moves is a change
  std::vector<UiVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<UiCommand> commands;
};

struct UiPicture {
  float width = 0, height = 0;  // the panels' display size
  std::vector<UiList> lists;
};

// An integer rectangle in the panels' coordinates, [x0, x1) x [y0, y1); empty when x1 <= x0.
struct UiRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

// Copies what ImGui::Render() produced.
UiPicture ui_picture(const ImDrawData& data);

// The rectangles that must be drawn again to turn `before` into `after`, one per window
// that changed (overlapping ones merged): none when the drawings are the same, the whole
// display when their lists differ in number, order or size.
std::vector<UiRect> ui_damage(const UiPicture& before, const UiPicture& after);

}  // namespace evo
