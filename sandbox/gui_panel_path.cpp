// The Path editor: sketch a path on the water plane with the mouse, move and delete points,
// load presets, save and load path files.
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "gui_app.h"
#include "gui_plot.h"
#include "gui_script.h"

namespace evo::gui {

namespace fs = std::filesystem;

void path_panel(App& app) {
  ImGui::SetNextWindowPos(ImVec2(920, 350), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(350, 215), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Path editor")) {
    ImGui::End();
    return;
  }
  ImGui::Checkbox("Draw on the water", &app.editing_path);
  probe("Path/Edit");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Left-drag on empty water: sketch a new path.\n"
        "Drag a point: move it.  Right-click (or Ctrl-click) a point: delete it.\n"
        "Right-drag: orbit the camera.");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  float depth = app.path.height;  // Ctrl-click lets the user type any text here
  if (ImGui::DragFloat("depth", &depth, 0.05f, PathEditor::kMinHeight, PathEditor::kMaxHeight, "%.2f m"))
    app.path.set_height(depth);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Height of the plane new points are drawn on.");

  if (ImGui::Button("Clear")) app.path.clear();
  probe("Path/Clear");
  ImGui::SameLine();
  if (ImGui::Button("Reverse")) {
    app.path.reverse();
    if (app.follow_path) restart_live(app);
  }
  ImGui::SameLine();
  ImGui::TextDisabled("%zu points, %.1f m%s", app.path.points().size(), double(PathEditor::length(app.path.points())),
                      app.path_units == PathUnits::BodyLengths ? " (in body lengths)" : "");

  section("Presets");
  for (size_t i = 0; i < app.path_presets.size(); ++i) {
    const std::string stem = fs::path(app.path_presets[i]).stem().stem().string();
    if (i % 3 != 0) ImGui::SameLine();
    if (ImGui::Button(stem.c_str(), ImVec2(100, 0))) load_path_file(app, app.path_presets[i]);
    probe("Path/preset " + stem);
  }
  if (app.path_presets.empty()) ImGui::TextDisabled("none in assets/paths/");

  section("File");
  static char file[256] = "";
  if (!file[0])
    std::snprintf(file, sizeof file, "%s", (fs::path(app.options.out_dir) / "sketch.path.json").string().c_str());
  ImGui::SetNextItemWidth(-110);
  ImGui::InputText("##path_file", file, sizeof file);
  ImGui::SameLine();
  if (ImGui::Button("Load")) load_path_file(app, file);
  probe("Path/Load");
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    if (std::optional<Path> p = current_path(app)) {
      try {
        save_path(file, *p);
        app.say(std::string("saved path ") + file);
      } catch (const InputError& e) {
        app.say(e.what(), true);
      }
    } else {
      app.say("the path needs at least 2 distinct points", true);
    }
  }
  probe("Path/Save");
  ImGui::End();
}

}  // namespace evo::gui
