// The panels' layer drawn again only where the panels changed (render/ui_damage.h): a counter
// that ticks costs its glyphs, not the 11-13 ms of blending every panel under llvmpipe.
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "gui_app.h"

namespace evo::gui {
namespace {

// Draws the panels over the whole layer, cleared.
void draw_whole(UiLayer& layer, ImDrawData* data, int width, int height) {
  layer.begin(width, height);
  ImGui_ImplOpenGL3_RenderDrawData(data);
  layer.end();
}

// Compares the partial update with a whole drawing (scripts, `set ui_check 1`).
void check(App& app, ImDrawData* data, int width, int height) {
  if (!app.ui_check_layer) app.ui_check_layer = std::make_unique<UiLayer>();
  draw_whole(*app.ui_check_layer, data, width, height);
  const std::vector<unsigned char> a = app.ui_layer->read(), b = app.ui_check_layer->read();
  long differ = 0;
  for (size_t i = 0; i + 4 <= a.size() && i + 4 <= b.size(); i += 4)
    differ += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2] || a[i + 3] != b[i + 3];
  app.ui_mismatched += differ;
  ++app.ui_checked;
}

}  // namespace

void draw_ui_layer(App& app, int width, int height, bool whole) {
  ImDrawData* data = ImGui::GetDrawData();
  UiPicture now = ui_picture(*data);
  const ImVec2 off = data->DisplayPos, scale = data->FramebufferScale;
  // Parts are drawn pixel-exact only where panel units are pixels (see below); a HiDPI
  // window draws the whole layer, as before parts existed.
  const bool exact = scale.x == 1.0f && scale.y == 1.0f && off.x == std::floor(off.x) && off.y == std::floor(off.y);
  const bool fits = app.ui_layer->fits(width, height);
  whole = whole || !fits || !exact;
  const std::vector<UiRect> damage = whole ? std::vector<UiRect>{} : ui_damage(app.ui_picture, now);
  app.ui_picture = std::move(now);
  app.ui_pixels_offered += double(width) * double(height);
  if (whole) {
    draw_whole(*app.ui_layer, data, width, height);
    app.ui_pixels_drawn += double(width) * double(height);
    ++app.ui_draws;
    return;
  }
  if (damage.empty()) {  // the panels look as they did
    if (app.ui_check) check(app, data, width, height);
    return;
  }

  // Each rectangle is cleared, then every command drawn with its scissor cut to it. The
  // backend turns a clip into a scissor by truncating its corner and its size; a command's
  // pixels here must be exactly its pixels in a whole drawing that fall in the rectangle, so
  // its scissor is computed as the backend would, cut, and handed back as a clip of whole
  // pixels, which the backend then passes through unchanged.
  std::vector<ImVec4> clips;
  for (int l = 0; l < data->CmdListsCount; ++l)
    for (const ImDrawCmd& c : data->CmdLists[l]->CmdBuffer) clips.push_back(c.ClipRect);
  app.ui_layer->begin_update();
  for (const UiRect& r : damage) {
    UiLayer::clear_rect(r.x0, height - r.y1, r.x1 - r.x0, r.y1 - r.y0);
    size_t k = 0;
    for (int l = 0; l < data->CmdListsCount; ++l)
      for (ImDrawCmd& c : data->CmdLists[l]->CmdBuffer) {
        const ImVec4& o = clips[k++];
        const float cx0 = o.x - off.x, cy0 = o.y - off.y, cx1 = o.z - off.x, cy1 = o.w - off.y;
        if (cx1 <= cx0 || cy1 <= cy0) continue;  // skipped by the backend anyway
        const int sx0 = int(cx0), sx1 = sx0 + int(cx1 - cx0);
        const int gy0 = int(float(height) - cy1), gy1 = gy0 + int(cy1 - cy0);  // GL rows, from the bottom
        const int qx0 = std::max(sx0, r.x0), qx1 = std::min(sx1, r.x1);
        const int qy0 = std::max(height - gy1, r.y0), qy1 = std::min(height - gy0, r.y1);
        c.ClipRect = qx1 > qx0 && qy1 > qy0
                         ? ImVec4(off.x + float(qx0), off.y + float(qy0), off.x + float(qx1), off.y + float(qy1))
                         : ImVec4(off.x, off.y, off.x, off.y);  // nothing of it in the rectangle
      }
    ImGui_ImplOpenGL3_RenderDrawData(data);
    app.ui_pixels_drawn += double(r.x1 - r.x0) * double(r.y1 - r.y0);
  }
  size_t k = 0;
  for (int l = 0; l < data->CmdListsCount; ++l)
    for (ImDrawCmd& c : data->CmdLists[l]->CmdBuffer) c.ClipRect = clips[k++];
  app.ui_layer->end();
  ++app.ui_draws;
  if (app.ui_check) check(app, data, width, height);
}

}  // namespace evo::gui
