// The overlay over the tank: what is on stage, the frame rate, the last message, and the
// keyboard shortcuts (F follow camera, H hide panels, R reload shaders, Space pause the tank).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "gui_app.h"
#include "gui_script.h"

namespace evo::gui {

void status_overlay(App& app) {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(GLFW_KEY_F)) app.follow_camera = !app.follow_camera;
    if (ImGui::IsKeyPressed(GLFW_KEY_H)) app.hide_ui = !app.hide_ui;
    if (ImGui::IsKeyPressed(GLFW_KEY_R)) {
      const std::string err = app.renderer->reload();
      app.say(err.empty() ? "shaders reloaded" : err, !err.empty());
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) app.sim_speed = app.sim_speed > 0.0f ? 0.0f : 1.0f;
  }

  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoBackground;
  // Title and what is on stage, top centre.
  ImGui::SetNextWindowPos(ImVec2(0.5f * w, 12.0f), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  if (ImGui::Begin("##title", nullptr, flags)) {
    ImGui::SetWindowFontScale(1.35f);
    ImGui::TextColored(ImVec4(0.85f, 0.97f, 1.0f, 0.95f), "E V O Q U A R I U M");
    ImGui::SetWindowFontScale(1.0f);
    if (app.has_creature) {
      const char* mode = app.follow_pointer ? "following the pointer"
                         : app.racing       ? "racing brains on the path"
                         : app.live && app.live->following()
                             ? (app.brain_index >= 0 ? "following the path" : "on the path, no brain")
                             : "swimming";
      ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.55f, 0.95f), "%s  -  %s", app.creature_label.c_str(), mode);
    }
  }
  ImGui::End();

  // Frame rate, message and keys, bottom centre.
  ImGui::SetNextWindowPos(ImVec2(0.5f * w, h - 10.0f), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  if (ImGui::Begin("##status", nullptr, flags)) {
    const double age = app.clock - app.message_time;
    if (!app.message.empty() && age < 8.0) {
      const float a = float(std::clamp(8.0 - age, 0.0, 1.0));
      // A long message wraps inside the gap between the side panels instead of running under them.
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + std::max(360.0f, w - 820.0f));
      ImGui::TextColored(app.message_error ? ImVec4(1.0f, 0.55f, 0.45f, a) : ImVec4(0.80f, 0.95f, 1.0f, a), "%s",
                         app.message.c_str());
      ImGui::PopTextWrapPos();
    }
    const double mean = app.frame_times.recent_mean(60);
    // The scene's resolution beside the frame rate: the governor trades one for the other.
    ImGui::TextColored(ImVec4(0.6f, 0.78f, 0.85f, 0.8f),
                       "%.0f fps (scene at %.0f%%)   drag: orbit   wheel: zoom   F: follow %s   space: %s",
                       mean > 0 ? 1.0 / mean : 0.0, 100.0 * app.renderer->settings.render_scale,
                       app.follow_camera ? "on" : "off", app.sim_speed > 0 ? "pause" : "play");
  }
  ImGui::End();
}

}  // namespace evo::gui
