// The Export panel: the creature on stage as glTF 2.0 (.glb or .gltf) with its "swim" clip
// and, when it follows the path with a brain, the "follow" clip; and the Record button, the
// tank as a video (gui_record.cpp).
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "export/export_creature.h"
#include "gui_app.h"
#include "gui_script.h"

namespace evo::gui {

namespace fs = std::filesystem;

void export_panel(App& app) {
  ImGui::SetNextWindowPos(ImVec2(920, 570), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(350, 140), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Export")) {
    ImGui::End();
    return;
  }
  static char file[256] = "";
  if (!file[0]) std::snprintf(file, sizeof file, "%s", app.export_file.c_str());
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##export_file", file, sizeof file);
  app.export_file = file;
  ImGui::Checkbox("skinned mesh", &app.export_skinned);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("One smooth mesh skinned to the joints, instead of rigid capsules.");
  const bool brain = app.brain_index >= 0 && app.brain_index < int(app.creature.brains.size());
  const std::optional<Path> path = current_path(app);
  const bool follow_clip = app.follow_path && brain && path;
  ImGui::SameLine();
  ImGui::TextDisabled(follow_clip ? "clips: swim, follow" : "clip: swim");

  ImGui::BeginDisabled(!app.has_creature || app.pending_export.active());
  if (ImGui::Button("Export glTF", ImVec2(-1, 0))) {
    exporter::CreatureExportOptions o;
    o.skinned = app.export_skinned;
    Creature c = app.creature;
    std::string out = app.export_file;
    try {
      if (follow_clip) {
        // The exporter reads the path from a file: the one being edited goes beside the model.
        const fs::path side = fs::path(out).replace_extension(".path.json");
        save_path(side.string(), *path);
        o.path_file = side.string();
        o.brain = c.brains[size_t(app.brain_index)].name;
      }
      app.pending_export.what = "exporting " + out;
      app.pending_export.future = start_job([c, out, o] {
        const exporter::CreatureExportReport r = exporter::export_creature(c, out, o);
        char buf[200];
        std::snprintf(buf, sizeof buf, "exported %s: %d parts, swim %d keys%s, %zu bytes", out.c_str(), r.parts,
                      r.swim_keys, r.follow_keys ? (", follow " + std::to_string(r.follow_keys) + " keys").c_str() : "",
                      r.bytes);
        return std::string(buf);
      });
    } catch (const InputError& e) {
      app.say(e.what(), true);
    }
  }
  probe("Export/Export");
  ImGui::EndDisabled();
  if (app.pending_export.active()) ImGui::TextDisabled("%s...", app.pending_export.what.c_str());
  record_controls(app);
  ImGui::End();
}

void poll_export(App& app) {
  if (!app.pending_export.ready()) return;
  try {
    app.say(app.pending_export.future.get());
  } catch (const std::exception& e) {
    app.say(e.what(), true);
  }
}

}  // namespace evo::gui
