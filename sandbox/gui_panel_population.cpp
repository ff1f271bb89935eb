// The Population panel: the current generation as a sortable table; a click puts a creature
// on stage; keep (pin) or discard individuals while evolution runs.
#include <imgui.h>

#include <cstdio>

#include "gui_app.h"
#include "gui_script.h"

namespace evo::gui {

namespace {

void select_row(App& app, const PopulationRow& r) {
  if (!app.snapshot) return;
  Creature c;
  c.name = "gen" + std::to_string(app.snapshot->generation) + "_rank" + std::to_string(r.rank + 1);
  c.genome = app.snapshot->population[size_t(r.slot)].genome;
  c.fitness = r.fitness;
  app.watch_best = false;
  set_creature(app, c, r.id, "rank " + std::to_string(r.rank + 1) + " of generation " +
                                 std::to_string(app.snapshot->generation));
  app.speed_meter->request(r.id, c.genome, true);
}

}  // namespace

void population_panel(App& app) {
  ImGui::SetNextWindowPos(ImVec2(10, 420), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 290), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Population")) {
    ImGui::End();
    return;
  }
  if (app.rows.empty()) {
    ImGui::TextWrapped("Start evolution: each generation's creatures appear here, best first.");
    ImGui::End();
    return;
  }
  for (PopulationRow& r : app.rows)
    if (std::optional<SpeedResult> s = app.speed_meter->get(r.id)) r.speed_bl = s->bl_per_s();

  const int selected = find_row(app.rows, app.creature_id);
  const bool running = app.run && (app.run->status() == RunStatus::Running ||
                                   app.run->status() == RunStatus::Paused);
  ImGui::BeginDisabled(selected < 0 || !running);
  const bool pinned = selected >= 0 && app.rows[size_t(selected)].pinned;
  if (ImGui::Button(pinned ? "Unkeep" : "Keep", ImVec2(70, 0)) && selected >= 0) {
    if (app.run->keep(app.creature_id, !pinned))
      app.say(std::string(pinned ? "unkept " : "kept ") + app.creature_label);
  }
  probe("Population/Keep");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Kept: an elite in every generation, never mutated.");
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(70, 0)) && selected >= 0) {
    if (app.run->remove(app.creature_id))
      app.say("discarded " + app.creature_label + ": replaced in the next generation");
  }
  probe("Population/Discard");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(app.watch_best);
  if (ImGui::Button("Watch the best")) app.watch_best = true;
  probe("Population/Watch best");
  ImGui::EndDisabled();

  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_Resizable;
  if (ImGui::BeginTable("population", 5, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("rank", ImGuiTableColumnFlags_DefaultSort, 0.8f);
    ImGui::TableSetupColumn("fitness", ImGuiTableColumnFlags_PreferSortDescending, 1.2f);
    ImGui::TableSetupColumn("links", ImGuiTableColumnFlags_PreferSortDescending, 0.8f);
    ImGui::TableSetupColumn("DOF", ImGuiTableColumnFlags_PreferSortDescending, 0.7f);
    ImGui::TableSetupColumn("BL/s", ImGuiTableColumnFlags_PreferSortDescending, 0.9f);
    ImGui::TableHeadersRow();
    if (ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs()) {
      if (specs->SpecsCount > 0) {
        app.sort_column = specs->Specs[0].ColumnIndex;
        app.sort_ascending = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
      }
      specs->SpecsDirty = false;
    }
    // Re-sorted every frame: speeds arrive while the table is open.
    sort_rows(app.rows, PopulationColumn(app.sort_column), app.sort_ascending);
    for (size_t i = 0; i < app.rows.size(); ++i) {
      const PopulationRow& r = app.rows[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char label[48];
      std::snprintf(label, sizeof label, "%d%s##%llu", r.rank + 1, r.pinned ? " *" : "",
                    static_cast<unsigned long long>(r.id));
      if (ImGui::Selectable(label, r.id == app.creature_id, ImGuiSelectableFlags_SpanAllColumns))
        select_row(app, r);
      probe("Population/row" + std::to_string(i));
      ImGui::TableNextColumn();
      if (r.blew_up) ImGui::TextDisabled("blew up");
      else ImGui::Text("%.3f", r.fitness);
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.links);
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.dof);
      ImGui::TableNextColumn();
      if (r.speed_bl) ImGui::Text("%.2f", *r.speed_bl);
      else ImGui::TextDisabled("...");
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace evo::gui
