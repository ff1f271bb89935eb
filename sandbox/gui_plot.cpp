#include "gui_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace evo::gui {

namespace {
// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` ticks.
float nice_step(float range, int count) {
  const float raw = range / float(std::max(count, 1));
  const float mag = std::pow(10.0f, std::floor(std::log10(std::max(raw, 1e-9f))));
  const float r = raw / mag;
  return (r < 1.5f ? 1.0f : r < 3.5f ? 2.0f : r < 7.5f ? 5.0f : 10.0f) * mag;
}
}  // namespace

void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(1.0f, 0.66f, 0.45f, 1.0f), "%s", title);
  ImGui::Separator();
}

void plot_lines(const char* id, const std::vector<PlotSeries>& series, float height, const char* x_label) {
  ImGui::PushID(id);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
  ImGui::InvisibleButton("plot", ImVec2(width, height));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 a = origin, b(origin.x + width, origin.y + height);
  dl->AddRectFilled(a, b, IM_COL32(4, 18, 30, 200), 5.0f);

  size_t n = 0;
  float lo = 1e30f, hi = -1e30f;
  for (const PlotSeries& s : series) {
    n = std::max(n, s.values.size());
    for (float v : s.values)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  }
  const float pad_l = 44.0f, pad_r = 8.0f, pad_t = 20.0f, pad_b = 18.0f;
  const ImVec2 pa(a.x + pad_l, a.y + pad_t), pb(b.x - pad_r, b.y - pad_b);
  if (n == 0 || lo > hi) {
    const char* t = "no generations yet";
    const ImVec2 ts = ImGui::CalcTextSize(t);
    dl->AddText(ImVec2(0.5f * (a.x + b.x - ts.x), 0.5f * (a.y + b.y - ts.y)), IM_COL32(140, 170, 180, 255), t);
    ImGui::PopID();
    return;
  }
  if (hi - lo < 1e-6f) {
    hi += 0.5f;
    lo -= 0.5f;
  }
  const float margin = 0.06f * (hi - lo);
  lo -= margin;
  hi += margin;
  const float x_span = float(std::max<size_t>(n - 1, 1));
  auto to_screen = [&](float x, float y) {
    return ImVec2(pa.x + (pb.x - pa.x) * x / x_span, pb.y - (pb.y - pa.y) * (y - lo) / (hi - lo));
  };

  // Horizontal grid with labels.
  // About one label per 1.6 text heights, at most 4: a short plot keeps its labels apart.
  const int ticks = std::clamp(int((pb.y - pa.y) / (1.6f * ImGui::GetTextLineHeight())), 2, 4);
  const float step = nice_step(hi - lo, ticks);
  char buf[64];
  for (float y = std::ceil(lo / step) * step; y <= hi; y += step) {
    const ImVec2 p = to_screen(0, y);
    dl->AddLine(ImVec2(pa.x, p.y), ImVec2(pb.x, p.y), IM_COL32(90, 190, 210, 40));
    std::snprintf(buf, sizeof buf, "%.4g", std::abs(y) < 1e-3f * step ? 0.0 : double(y));
    const ImVec2 ts = ImGui::CalcTextSize(buf);
    dl->AddText(ImVec2(pa.x - ts.x - 5.0f, p.y - 0.5f * ts.y), IM_COL32(140, 175, 185, 255), buf);
  }
  std::snprintf(buf, sizeof buf, "%s %zu", x_label, n - 1);
  const ImVec2 xs = ImGui::CalcTextSize(buf);
  dl->AddText(ImVec2(pb.x - xs.x, pb.y + 2.0f), IM_COL32(140, 175, 185, 255), buf);
  dl->AddText(ImVec2(pa.x, pb.y + 2.0f), IM_COL32(140, 175, 185, 255), "0");

  for (const PlotSeries& s : series) {
    if (s.values.size() == 1) {
      dl->AddCircleFilled(to_screen(0, s.values[0]), 3.0f, s.colour);
      continue;
    }
    std::vector<ImVec2> pts;
    for (size_t i = 0; i < s.values.size(); ++i) pts.push_back(to_screen(float(i), s.values[i]));
    dl->AddPolyline(pts.data(), int(pts.size()), s.colour, 0, 2.0f);
  }

  // Legend along the top.
  float lx = pa.x;
  for (const PlotSeries& s : series) {
    dl->AddLine(ImVec2(lx, a.y + 10.0f), ImVec2(lx + 14.0f, a.y + 10.0f), s.colour, 3.0f);
    dl->AddText(ImVec2(lx + 18.0f, a.y + 3.0f), IM_COL32(210, 230, 235, 255), s.name);
    lx += 26.0f + ImGui::CalcTextSize(s.name).x;
  }

  if (hovered) {
    const float mx = ImGui::GetIO().MousePos.x;
    const int gi = std::clamp(int(std::lround((mx - pa.x) / (pb.x - pa.x) * x_span)), 0, int(n) - 1);
    const ImVec2 p = to_screen(float(gi), lo);
    dl->AddLine(ImVec2(p.x, pa.y), ImVec2(p.x, pb.y), IM_COL32(255, 255, 255, 60));
    ImGui::BeginTooltip();
    ImGui::Text("%s %d", x_label, gi);
    for (const PlotSeries& s : series)
      if (gi < int(s.values.size()))
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(s.colour), "%s  %.4g", s.name, double(s.values[size_t(gi)]));
    ImGui::EndTooltip();
  }
  ImGui::PopID();
}

}  // namespace evo::gui
