#include "render/ui_damage.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace evo {

UiPicture ui_picture(const ImDrawData& data) {
  UiPicture p;
  p.width = data.DisplaySize.x;
  p.height = data.DisplaySize.y;
  const float ox = data.DisplayPos.x, oy = data.DisplayPos.y;
  p.lists.resize(size_t(std::max(data.CmdListsCount, 0)));
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList& in = *data.CmdLists[l];
    UiList& out = p.lists[size_t(l)];
    out.key = uint64_t(reinterpret_cast<uintptr_t>(&in));
    out.vertices.resize(size_t(in.VtxBuffer.Size));
    for (int i = 0; i < in.VtxBuffer.Size; ++i) {
      const ImDrawVert& v = in.VtxBuffer[i];
      out.vertices[size_t(i)] = UiVertex{v.pos.x - ox, v.pos.y - oy, v.uv.x, v.uv.y, v.col};
    }
    out.indices.assign(in.IdxBuffer.begin(), in.IdxBuffer.end());
    out.commands.resize(size_t(in.CmdBuffer.Size));
    for (int c = 0; c < in.CmdBuffer.Size; ++c) {
      const ImDrawCmd& d = in.CmdBuffer[c];
      UiCommand& k = out.commands[size_t(c)];
      k.clip[0] = d.ClipRect.x - ox;
      k.clip[1] = d.ClipRect.y - oy;
      k.clip[2] = d.ClipRect.z - ox;
      k.clip[3] = d.ClipRect.w - oy;
      k.texture = uint64_t(reinterpret_cast<uintptr_t>(d.GetTexID()));
      k.first_index = d.IdxOffset;
      k.index_count = d.ElemCount;
      k.vertex_offset = d.VtxOffset;
      k.callback = d.UserCallback != nullptr;
    }
  }
  return p;
}

namespace {

// A box in float coordinates that grows to hold what is added.
struct Box {
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(float ax0, float ay0, float ax1, float ay1) {
    x0 = std::min(x0, ax0);
    y0 = std::min(y0, ay0);
    x1 = std::max(x1, ax1);
    y1 = std::max(y1, ay1);
  }
};

// One triangle of a list: the command it belongs to and its three vertices.
struct Triangle {
  const UiList* list;
  const UiCommand* command;
  uint32_t first;  // index into list->indices

  const UiVertex& vertex(int k) const {
    const size_t i = size_t(list->indices[first + uint32_t(k)]) + command->vertex_offset;
    static const UiVertex kNone{};
    return i < list->vertices.size() ? list->vertices[i] : kNone;
  }
};

bool same_state(const UiCommand& a, const UiCommand& b) {
  return std::memcmp(a.clip, b.clip, sizeof a.clip) == 0 && a.texture == b.texture && !a.callback && !b.callback;
}

bool same(const Triangle& a, const Triangle& b, bool compare_state) {
  if (compare_state && !same_state(*a.command, *b.command)) return false;
  for (int k = 0; k < 3; ++k)
    if (!(a.vertex(k) == b.vertex(k))) return false;
  return true;
}

// Where a triangle can put pixels: its bounds inside its command's clip.
void add_triangle(const Triangle& t, Box* box) {
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int k = 0; k < 3; ++k) {
    const UiVertex& v = t.vertex(k);
    x0 = std::min(x0, v.x);
    y0 = std::min(y0, v.y);
    x1 = std::max(x1, v.x);
    y1 = std::max(y1, v.y);
  }
  const float* c = t.command->clip;
  x0 = std::max(x0, c[0]);
  y0 = std::max(y0, c[1]);
  x1 = std::min(x1, c[2]);
  y1 = std::min(y1, c[3]);
  if (x1 > x0 && y1 > y0) box->add(x0, y0, x1, y1);
}

void add_triangles(const UiList& list, const UiCommand& command, std::vector<Triangle>* out) {
  const uint32_t end = std::min<uint32_t>(command.first_index + command.index_count, uint32_t(list.indices.size()));
  for (uint32_t i = command.first_index; i + 3 <= end; i += 3) out->push_back(Triangle{&list, &command, i});
}

// The differing middle of two triangle sequences (after their common prefix and suffix).
void add_middle(const std::vector<Triangle>& a, const std::vector<Triangle>& b, bool compare_state, Box* box) {
  size_t head = 0;
  while (head < a.size() && head < b.size() && same(a[head], b[head], compare_state)) ++head;
  size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head &&
         same(a[a.size() - 1 - tail], b[b.size() - 1 - tail], compare_state))
    ++tail;
  for (size_t i = head; i < a.size() - tail; ++i) add_triangle(a[i], box);
  for (size_t i = head; i < b.size() - tail; ++i) add_triangle(b[i], box);
}

void add_list(const UiList& a, const UiList& b, Box* box) {
  bool per_command = a.commands.size() == b.commands.size();
  for (size_t c = 0; per_command && c < a.commands.size(); ++c) per_command = same_state(a.commands[c], b.commands[c]);
  std::vector<Triangle> ta, tb;
  if (per_command) {
    // The usual case: the same commands with the same clips, some glyphs or shapes changed.
    for (size_t c = 0; c < a.commands.size(); ++c) {
      ta.clear();
      tb.clear();
      add_triangles(a, a.commands[c], &ta);
      add_triangles(b, b.commands[c], &tb);
      add_middle(ta, tb, false, box);
    }
    return;
  }
  // Commands came, went or changed their clip: compare the whole list, clip and texture too.
  // A callback draws what it likes, so its whole clip counts as changed.
  for (int side = 0; side < 2; ++side) {
    const UiList& l = side == 0 ? a : b;
    for (const UiCommand& c : l.commands) {
      if (c.callback) box->add(c.clip[0], c.clip[1], c.clip[2], c.clip[3]);
      else add_triangles(l, c, side == 0 ? &ta : &tb);
    }
  }
  add_middle(ta, tb, true, box);
}

}  // namespace

std::vector<UiRect> ui_damage(const UiPicture& before, const UiPicture& after) {
  const int w = int(std::ceil(after.width)), h = int(std::ceil(after.height));
  const std::vector<UiRect> all{UiRect{0, 0, w, h}};
  if (before.width != after.width || before.height != after.height || before.lists.size() != after.lists.size())
    return all;
  for (size_t l = 0; l < before.lists.size(); ++l)
    if (before.lists[l].key != after.lists[l].key) return all;  // a window opened, closed or came to the front
  std::vector<UiRect> rects;
  for (size_t l = 0; l < before.lists.size(); ++l) {
    Box box;
    add_list(before.lists[l], after.lists[l], &box);
    if (!(box.x1 > box.x0 && box.y1 > box.y0)) continue;
    // Whole pixels, one more on each side: a pixel is drawn when its centre is covered.
    UiRect r{std::clamp(int(std::floor(box.x0)) - 1, 0, w), std::clamp(int(std::floor(box.y0)) - 1, 0, h),
             std::clamp(int(std::ceil(box.x1)) + 1, 0, w), std::clamp(int(std::ceil(box.y1)) + 1, 0, h)};
    if (!r.empty()) rects.push_back(r);
  }
  // Overlapping rectangles merged (until none overlap), so no pixel is drawn twice.
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < rects.size() && !merged; ++i)
      for (size_t j = i + 1; j < rects.size() && !merged; ++j) {
        UiRect& a = rects[i];
        const UiRect& b = rects[j];
        if (a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) {
          a = UiRect{std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
          rects.erase(rects.begin() + std::ptrdiff_t(j));
          merged = true;
        }
      }
  }
  return rects;
}

}  // namespace evo
