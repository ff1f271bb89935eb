// The panels' layer drawn again only where the panels changed (render/ui_damage.h): a counter
// that ticks costs its glyphs, not the 11-13 ms of blending every panel under llvmpipe.
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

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
  const bool fits = app.ui_layer->fits(width, height);
  const std::vector<UiRect> damage = fits && !whole ? ui_damage(app.ui_picture, now) : std::vector<UiRect>{};
  app.ui_picture = std::move(now);
  app.ui_pixels_offered += double(width) * double(height);
  if (!fits || whole) {
    draw_whole(*app.ui_layer, data, width, height);
    app.ui_pixels_drawn += double(width) * double(height);
    ++app.ui_draws;
    return;
  }
  if (damage.empty()) {  // the panels look as they did
    if (app.ui_check) check(app, data, width, height);
    return;
  }

  // Each rectangle is cleared, then every command drawn clipped to it. The clips are in the
  // panels' coordinates (from DisplayPos); the backend scales them by FramebufferScale and
  // truncates, and the clear is rounded the same way, so it covers exactly what is drawn.
  const ImVec2 off = data->DisplayPos, scale = data->FramebufferScale;
  std::vector<ImVec4> clips;
  for (int l = 0; l < data->CmdListsCount; ++l)
    for (const ImDrawCmd& c : data->CmdLists[l]->CmdBuffer) clips.push_back(c.ClipRect);
  app.ui_layer->begin_update();
  for (const UiRect& r : damage) {
    const int x0 = int(float(r.x0) * scale.x), x1 = int(float(r.x1) * scale.x);
    const int y0 = int(float(r.y0) * scale.y), y1 = int(float(r.y1) * scale.y);
    UiLayer::clear_rect(x0, height - y1, x1 - x0, y1 - y0);
    size_t k = 0;
    for (int l = 0; l < data->CmdListsCount; ++l)
      for (ImDrawCmd& c : data->CmdLists[l]->CmdBuffer) {
        const ImVec4& o = clips[k++];
        c.ClipRect = ImVec4(std::max(o.x, off.x + float(r.x0)), std::max(o.y, off.y + float(r.y0)),
                            std::min(o.z, off.x + float(r.x1)), std::min(o.w, off.y + float(r.y1)));
      }
    ImGui_ImplOpenGL3_RenderDrawData(data);
    app.ui_pixels_drawn += double(x1 - x0) * double(y1 - y0);
  }
  size_t k = 0;
  for (int l = 0; l < data->CmdListsCount; ++l)
    for (ImDrawCmd& c : data->CmdLists[l]->CmdBuffer) c.ClipRect = clips[k++];
  app.ui_layer->end();
  ++app.ui_draws;
  if (app.ui_check) check(app, data, width, height);
}

}  // namespace evo::gui
