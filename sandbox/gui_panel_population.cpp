// The Population panel: the current generation as a sortable table; a click puts a creature
// on stage. Keep (pin) or discard individuals: while evolution runs, as requests to the run;
// once it has stopped or ended, on the population shown, whose kept creatures can be saved.
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "genome/creature_file.h"
#include "gui_app.h"
#include "gui_script.h"

namespace evo::gui {

void select_population_row(App& app, const PopulationRow& r) {
  if (!app.snapshot) return;
  Creature c = snapshot_creature(
      *app.snapshot, r.slot, "gen" + std::to_string(app.snapshot->generation) + "_rank" + std::to_string(r.rank + 1));
  add_trained_brains(app, c);  // trained here: it comes back with its brains
  if (!c.brains.empty() && app.brain_index < 0) app.brain_index = 0;
  app.watch_best = false;
  set_creature(app, c, r.id,
               "rank " + std::to_string(r.rank + 1) + " of generation " + std::to_string(app.snapshot->generation));
  app.speed_meter->request(r.id, c.genome, c.physics, c.drag, true);
}

namespace {

// Keep, unkeep or discard the creature on stage: a request to the run while it runs (applied
// before the next generation), else an edit of the population shown.
void edit_selected(App& app, PopulationEdit edit, bool running) {
  bool done = false;
  if (running) {
    done = edit == PopulationEdit::Discard ? app.run->remove(app.creature_id)
                                           : app.run->keep(app.creature_id, edit == PopulationEdit::Keep);
  } else if (auto edited = edit_population(*app.snapshot, app.creature_id, edit)) {
    app.snapshot = edited;
    app.rows = population_rows(*edited);
    done = true;
  }
  if (!done) return;
  switch (edit) {
    case PopulationEdit::Keep:
      app.say("kept " + app.creature_label + (running ? "" : ": \"Save kept\" writes it to " + app.options.out_dir));
      break;
    case PopulationEdit::Unkeep: app.say("unkept " + app.creature_label); break;
    case PopulationEdit::Discard:
      app.say("discarded " + app.creature_label + (running ? ": replaced in the next generation" : ""));
      break;
  }
}

// Writes every kept creature of the population shown to <out-dir>/kept/, with the brains
// trained here for it.
void save_kept(App& app) {
  std::vector<Creature> kept = kept_creatures(*app.snapshot);
  for (Creature& c : kept) add_trained_brains(app, c);
  const std::filesystem::path dir = std::filesystem::path(app.options.out_dir) / "kept";
  try {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(input_message(dir.string(), "", "cannot create: " + ec.message()));
    for (const Creature& c : kept) save_creature((dir / (c.name + ".creature.json")).string(), c);
    app.say("saved " + std::to_string(kept.size()) + " kept creature" + (kept.size() == 1 ? "" : "s") + " to " +
            dir.string());
  } catch (const InputError& e) {
    app.say(e.what(), true);
  }
}

}  // namespace

void population_panel(App& app) {
  ImGui::SetNextWindowPos(ImVec2(10, 450), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 260), ImGuiCond_FirstUseEver);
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
    if (std::optional<SwimReport> s = app.speed_meter->get(r.id)) {
      r.speed_bl = s->speed_bl_per_s;
      if (s->has_work) r.cost_of_transport = s->cost_of_transport;
    }

  const int selected = find_row(app.rows, app.creature_id);
  const bool running = app.run && (app.run->status() == RunStatus::Running || app.run->status() == RunStatus::Paused);
  ImGui::BeginDisabled(selected < 0 || !app.snapshot);
  const bool pinned = selected >= 0 && app.rows[size_t(selected)].pinned;
  if (ImGui::Button(pinned ? "Unkeep" : "Keep", ImVec2(70, 0)) && selected >= 0)
    edit_selected(app, pinned ? PopulationEdit::Unkeep : PopulationEdit::Keep, running);
  probe("Population/Keep");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(running ? "Kept: an elite in every generation, never mutated."
                              : "Kept: marked *, for \"Save kept\".");
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(70, 0)) && selected >= 0) edit_selected(app, PopulationEdit::Discard, running);
  probe("Population/Discard");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(running ? "Replaced in the next generation." : "Off the table.");
  ImGui::EndDisabled();
  ImGui::SameLine();
  int kept = 0;
  for (const PopulationRow& r : app.rows) kept += r.pinned;
  ImGui::BeginDisabled(kept == 0);
  if (ImGui::Button("Save kept")) save_kept(app);
  probe("Population/Save kept");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Writes the kept creatures to %s/kept/.", app.options.out_dir.c_str());
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(app.watch_best);
  if (ImGui::Button("Watch the best")) app.watch_best = true;
  probe("Population/Watch best");
  ImGui::EndDisabled();

  // The run's cost budget, if it has one: CoT figures over it are drawn in orange.
  const double budget = app.run ? app.run_settings.trial.params.max_cost_of_transport : 0.0;
  if (budget > 0.0) {
    ImGui::TextDisabled("cost budget %.2f: fitness x min(1, %.2f / CoT)", budget, budget);
    probe("Population/cost budget");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "The run scores each creature's distance times min(1, budget / CoT), its cost of\n"
          "transport over the trial; orange CoT figures are over the budget. The column\n"
          "swims 10 s from rest, the trial its steps: the start-up from rest is dear, so\n"
          "the shorter swim of the two shows the higher cost.");
  }

  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp |
                                ImGuiTableFlags_Resizable;
  if (ImGui::BeginTable("population", 6, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("rank", ImGuiTableColumnFlags_DefaultSort, 0.8f);
    ImGui::TableSetupColumn("fitness", ImGuiTableColumnFlags_PreferSortDescending, 1.2f);
    ImGui::TableSetupColumn("links", ImGuiTableColumnFlags_PreferSortDescending, 0.8f);
    ImGui::TableSetupColumn("DOF", ImGuiTableColumnFlags_PreferSortDescending, 0.7f);
    ImGui::TableSetupColumn("BL/s", ImGuiTableColumnFlags_PreferSortDescending, 0.9f);
    ImGui::TableSetupColumn("CoT", 0, 0.8f);  // cost of transport: lower is more efficient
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
        select_population_row(app, r);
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
      ImGui::TableNextColumn();
      if (r.cost_of_transport && budget > 0.0 && *r.cost_of_transport > budget)
        ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "%.2f", *r.cost_of_transport);
      else if (r.cost_of_transport) ImGui::Text("%.2f", *r.cost_of_transport);
      else ImGui::TextDisabled(r.speed_bl ? "-" : "...");  // servo-era: no work reported
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace evo::gui
