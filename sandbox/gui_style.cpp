// The sandbox's look for ImGui: deep-sea glass panels with coral and teal accents.
#include <imgui.h>

#include "gui_app.h"

namespace evo::gui {

void apply_style(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 8.0f;
  s.ChildRounding = 6.0f;
  s.FrameRounding = 5.0f;
  s.PopupRounding = 6.0f;
  s.GrabRounding = 5.0f;
  s.TabRounding = 5.0f;
  s.ScrollbarRounding = 6.0f;
  s.WindowBorderSize = 1.0f;
  s.FrameBorderSize = 0.0f;
  s.WindowPadding = ImVec2(10, 9);
  s.FramePadding = ImVec2(7, 4);
  s.ItemSpacing = ImVec2(8, 6);
  s.WindowTitleAlign = ImVec2(0.02f, 0.5f);

  auto rgba = [](int r, int g, int b, float a = 1.0f) {
    return ImVec4(float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f, a);
  };
  ImVec4* c = s.Colors;
  c[ImGuiCol_Text] = rgba(226, 240, 243);
  c[ImGuiCol_TextDisabled] = rgba(120, 150, 160);
  c[ImGuiCol_WindowBg] = rgba(6, 24, 38, 0.80f);
  c[ImGuiCol_PopupBg] = rgba(8, 30, 46, 0.96f);
  c[ImGuiCol_Border] = rgba(90, 190, 210, 0.22f);
  c[ImGuiCol_FrameBg] = rgba(18, 58, 78, 0.75f);
  c[ImGuiCol_FrameBgHovered] = rgba(28, 86, 110, 0.85f);
  c[ImGuiCol_FrameBgActive] = rgba(36, 108, 134, 0.95f);
  c[ImGuiCol_TitleBg] = rgba(6, 34, 52, 0.90f);
  c[ImGuiCol_TitleBgActive] = rgba(10, 58, 80, 0.95f);
  c[ImGuiCol_TitleBgCollapsed] = rgba(6, 34, 52, 0.70f);
  c[ImGuiCol_CheckMark] = rgba(255, 150, 100);
  c[ImGuiCol_SliderGrab] = rgba(255, 140, 90);
  c[ImGuiCol_SliderGrabActive] = rgba(255, 175, 120);
  c[ImGuiCol_Button] = rgba(22, 96, 118, 0.85f);
  c[ImGuiCol_ButtonHovered] = rgba(34, 132, 156, 0.95f);
  c[ImGuiCol_ButtonActive] = rgba(255, 128, 88, 1.0f);
  c[ImGuiCol_Header] = rgba(28, 110, 132, 0.55f);
  c[ImGuiCol_HeaderHovered] = rgba(38, 140, 165, 0.70f);
  c[ImGuiCol_HeaderActive] = rgba(255, 128, 88, 0.75f);
  c[ImGuiCol_Separator] = rgba(90, 190, 210, 0.25f);
  c[ImGuiCol_PlotLines] = rgba(255, 150, 100);
  c[ImGuiCol_PlotHistogram] = rgba(255, 150, 100);
  c[ImGuiCol_TableHeaderBg] = rgba(12, 52, 70, 0.9f);
  c[ImGuiCol_TableRowBgAlt] = rgba(255, 255, 255, 0.03f);
  c[ImGuiCol_TableBorderStrong] = rgba(90, 190, 210, 0.25f);
  c[ImGuiCol_TableBorderLight] = rgba(90, 190, 210, 0.12f);
  c[ImGuiCol_Tab] = rgba(16, 70, 90, 0.85f);
  c[ImGuiCol_TabHovered] = rgba(34, 132, 156, 0.95f);
  c[ImGuiCol_TabActive] = rgba(26, 110, 132, 1.0f);
  c[ImGuiCol_ResizeGrip] = rgba(90, 190, 210, 0.20f);
  c[ImGuiCol_ResizeGripHovered] = rgba(90, 190, 210, 0.50f);
  s.ScaleAllSizes(scale);
}

}  // namespace evo::gui
