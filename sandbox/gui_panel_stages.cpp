// The Stages panel: the creature on stage, its brains (several behaviours on one body), and
// stage 2: train a new brain for it on the current path, then watch it follow.
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "brain/train_files.h"
#include "core/error.h"
#include "core/progress.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "gui_app.h"
#include "gui_plot.h"
#include "gui_script.h"

namespace evo::gui {

namespace fs = std::filesystem;

namespace {

// The run's brain (the record best.creature.json holds) joins the body it was trained on, in
// place of a brain of the same name, as `evoquarium train` does (docs/stage2.md, Training
// files); if that body is on stage, it follows the path with it.
void collect_brain(App& app) {
  if (app.training_collected || !app.training_snapshot) return;
  const TrainingSnapshot& t = *app.training_snapshot;
  if (t.brain.weights.empty()) return;
  app.training_collected = true;
  const BrainRecord& b = t.brain;
  app.training_creature = creature_with_brain(app.training_creature, b);
  remember_racer(app, app.training_creature);  // it can race the next creature on stage
  const bool on_stage = app.has_creature && app.creature_id == app.training_creature_id &&
                        app.creature.name == app.training_creature.name;
  const bool continued = app.training->job().course_hash.has_value();
  if (on_stage || continued) {
    // A continued run's body comes from its folder: it comes on stage with its brain.
    if (continued) set_creature(app, app.training_creature, 0, app.training_creature.name);
    else app.creature.brains = app.training_creature.brains;
    app.brain_index = find_brain(app.creature, b.name);
    app.follow_path = true;
    restart_live(app);
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "brain \"%s\" trained on %s: fitness %.2f, %.0f%% of the path", b.name.c_str(),
                b.trained_on.c_str(), b.fitness, 100.0 * t.best_result.progress);
  // The run saved its files after every generation, as `evoquarium train --out`.
  const std::string& dir = app.training->job().out_dir;
  if (dir.empty()) app.say(buf);
  else app.say(std::string(buf) + ", saved to " + (fs::path(dir) / "best.creature.json").string());
}

// Replaces the stage-2 run with `job`, started in the background.
void launch_training(App& app, TrainingJob job) {
  app.training.reset();
  app.training_creature = job.creature;
  app.training_snapshot.reset();
  app.training_collected = false;
  if (!job.out_dir.empty()) std::snprintf(app.train_dir, sizeof app.train_dir, "%s", job.out_dir.c_str());
  job.threads = app.threads;
  app.training = std::make_unique<TrainingRun>(std::move(job));
  start_in_background([&] { app.training->start(); }, kEvolutionNice);
  app.stage = 2;
}

// Whether a creature with brains other than the one on stage was kept for the race (ticked
// or not).
bool has_other_racers(const App& app) {
  for (const App::Racer& r : app.racers)
    if (!racer_on_stage(app, r)) return true;
  return false;
}

// The race's button, and a checkbox for each creature with brains opened before (or
// trained here) that may race beside the one on stage.
void race_fields(App& app, bool brains, bool has_path) {
  const bool others = has_other_racers(app);
  if (!brains && !others) return;
  ImGui::BeginDisabled(!has_path || !can_race(app));
  if (ImGui::RadioButton("Race the brains", app.racing) && !app.racing) start_race(app);
  probe("Stages/Race");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Every brain of the creature and of those ticked below, and its stage-1 gait,\n"
        "follow the path side by side, each in its own lane 2.5 body lengths (of the\n"
        "longest) apart; a path in body lengths is scaled to each body%s.",
        has_path ? "" : " (draw a path first)");
  if (!others) return;
  bool changed = false;
  ImGui::Indent();
  ImGui::TextDisabled("with");
  for (App::Racer& r : app.racers) {
    if (racer_on_stage(app, r)) continue;  // on stage: it races anyway
    // Side by side while they fit the panel's width.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float w = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(r.creature.name.c_str()).x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + w <= right) ImGui::SameLine();
    changed = ImGui::Checkbox(r.creature.name.c_str(), &r.races) || changed;
    probe("Stages/racer " + r.creature.name);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Opened earlier: %zu brain(s). Ticked, each races in a lane of its own.",
                        r.creature.brains.size());
  }
  ImGui::Unindent();
  if (changed && app.racing) restart_live(app);
}

}  // namespace

void choose_train_recipe(App& app, TrainRecipe recipe) {
  const uint64_t seed = app.train_settings.seed;
  app.train_recipe = recipe;
  app.train_settings_of_run = false;
  app.train_settings = recipe_settings(recipe);
  app.train_settings.seed = seed;  // the seed is the user's, not the recipe's
}

std::optional<TrainRecipe> suggested_train_recipe(const App& app) {
  if (app.train_settings_of_run || !app.has_creature || !app.speed_meter) return std::nullopt;
  const std::optional<SwimReport> measured = app.speed_meter->get(app.stage_speed_key);
  if (!measured) return std::nullopt;
  return better_recipe(app.train_recipe, measured->speed_bl_per_s);
}

bool training_needs_path(const App& app) { return !app.train_settings.curriculum.active(); }

void start_training_run(App& app) {
  std::optional<Path> path = current_path(app);
  if (!app.has_creature || (!path && training_needs_path(app))) return;
  TrainingJob job = new_training_job(app.train_settings, app.creature, path ? *path : Path{});
  job.brain_name = app.training_brain_name;
  std::string not_saved;
  job.out_dir = new_run_folder(app, "training", &not_saved);
  if (!job.out_dir.empty() && training_needs_path(app)) {
    // The path goes with the run, so Continue trains on it whatever the editor holds then; in
    // metres, so it reads back bit for bit. (A curriculum makes its own paths.)
    Path saved = *path;
    saved.units = PathUnits::Metres;
    saved.unit_m = 1.0;
    try {
      save_path((fs::path(job.out_dir) / kTrainingPathFile).string(), saved);
    } catch (const InputError& e) {
      not_saved = e.what();
      job.out_dir.clear();
    }
  }
  launch_training(app, std::move(job));
  app.training_creature_id = app.creature_id;
  const std::string what =
      "training a brain for " + app.creature_label +
      (training_needs_path(app) ? " on path \"" + app.path_name + "\""
                                : std::string(" on generated paths (recipe ") + recipe_name(app.train_recipe) + ")");
  if (not_saved.empty()) app.say(what);
  else app.say(what + "; its result will not be saved: " + not_saved, true);
}

void continue_training_run(App& app) {
  const std::string dir = app.train_dir;
  TrainingJob job;
  try {
    job = continue_training_job(dir, app.train_settings.generations, current_path(app));
  } catch (const InputError& e) {
    app.say(e.what(), true);
    return;
  }
  const int done = job.state.generation + 1;
  app.train_settings = job.state.settings;  // the panel shows the run's own settings
  app.train_settings_of_run = true;
  launch_training(app, std::move(job));
  app.training_creature_id = 0;
  app.say("training continued after generation " + std::to_string(done - 1) + " of " + dir + ", up to " +
          std::to_string(app.train_settings.generations));
}

void poll_stages(App& app) {
  if (!app.training) return;
  if (auto snap = app.training->snapshot()) app.training_snapshot = snap;
  const RunStatus s = app.training->status();
  if (s == RunStatus::Finished || s == RunStatus::Stopped) collect_brain(app);
  if (s == RunStatus::Failed && !app.training_collected) {
    app.training_collected = true;
    app.say("training failed: " + app.training->progress().error, true);
  }
}

void stages_panel(App& app) {
  ImGui::SetNextWindowPos(ImVec2(920, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(350, 330), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Stages")) {
    ImGui::End();
    return;
  }
  if (!app.has_creature) {
    ImGui::TextWrapped("No creature on stage: pick one in Population.");
    ImGui::End();
    return;
  }
  const BodyPlan plan = expand(app.creature.genome);
  ImGui::Text("On stage: %s", app.creature_label.c_str());
  // One line: its size, and how fast and how efficiently it swims straight, as `evoquarium
  // swim` measures it (the stage-1 fitness in the tooltip).
  std::optional<SwimReport> measured;
  if (app.speed_meter) {
    app.speed_meter->request(app.stage_speed_key, app.creature.genome, app.creature.physics, app.creature.drag, true);
    measured = app.speed_meter->get(app.stage_speed_key);
  }
  if (!measured) ImGui::TextDisabled("%zu links, %d DOF, measuring its speed...", plan.parts.size(), plan.dof());
  else if (measured->has_work)
    ImGui::TextDisabled("%zu links, %d DOF, %.2f BL/s, CoT %.2f", plan.parts.size(), plan.dof(),
                        measured->speed_bl_per_s, measured->cost_of_transport);
  else ImGui::TextDisabled("%zu links, %d DOF, %.2f BL/s", plan.parts.size(), plan.dof(), measured->speed_bl_per_s);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Stage-1 fitness %.3f. Body lengths per second and cost of transport (muscle\n"
        "work / (weight x distance); lower is more efficient) over 10 s from rest.",
        app.creature.fitness);
  if (app.creature.physics == Physics::Servo)  // it swims here in the physics it was bred in
    ImGui::TextDisabled("servo-era creature, evolved in %s water", drag_model_name(app.creature.drag));
  else if (app.creature.drag != SimConfig{}.drag_model)
    ImGui::TextDisabled("evolved in %s water", drag_model_name(app.creature.drag));

  section("Creature");
  static char file[256] = "";
  if (!file[0])
    std::snprintf(file, sizeof file, "%s", (fs::path(app.options.out_dir) / "kept.creature.json").string().c_str());
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##creature_file", file, sizeof file);
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    try {
      Creature c = app.creature;
      save_creature(file, c);
      app.say(std::string("saved ") + file);
    } catch (const InputError& e) {
      app.say(e.what(), true);
    }
  }
  probe("Stages/Save");
  if (ImGui::Button("Open")) open_creature_file(app, file);
  probe("Stages/Open");
  // The bundled creatures in a drop-down: a row of buttons ran past the panel's edge once there
  // were more than four.
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  const bool open = ImGui::BeginCombo("##bundled", "Bundled");
  probe("Stages/Bundled");
  if (open) {
    for (const std::string& f : app.bundled) {
      const std::string stem = fs::path(f).stem().stem().string();
      if (ImGui::Selectable(stem.c_str())) open_creature_file(app, f);
      probe("Stages/bundled " + stem);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Bundled: %s", f.c_str());
    }
    ImGui::EndCombo();
  }
  section("Behaviour");
  bool changed = false;
  const bool mode = app.follow_pointer || app.racing;
  // Two behaviours a row, so the panel's first-use height still shows the Train button.
  if (ImGui::RadioButton("Swim straight", !app.follow_path && !mode)) {
    app.follow_path = false;
    leave_tank_modes(app);
    changed = true;
  }
  probe("Stages/Straight");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Stage 1: its own motor programs, from rest.");
  ImGui::SameLine();
  const bool has_path = current_path(app).has_value();
  ImGui::BeginDisabled(!has_path);
  if (ImGui::RadioButton("Follow the path", app.follow_path && !mode)) {
    app.follow_path = true;
    leave_tank_modes(app);
    changed = true;
  }
  probe("Stages/Follow");
  ImGui::EndDisabled();
  if (!has_path && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("No path yet: draw one in the Path editor or load a preset.");
  // Both need a brain: without one the pointer option is there, greyed, and says why.
  const bool brains = can_follow_pointer(app);
  ImGui::BeginDisabled(!brains);
  if (ImGui::RadioButton("Follow the pointer", app.follow_pointer) && !app.follow_pointer) start_pointer_mode(app);
  probe("Stages/Pointer");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (!brains && !has_other_racers(app)) {
    ImGui::TextDisabled("(needs a brain)");
    probe("Stages/Pointer needs a brain");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "This creature has no brain to steer with, to the pointer or in a race.\n"
          "Train one below (Stage 2), or open a creature with brains (the bundled *-follow).");
  }
  race_fields(app, brains, has_path);
  if ((app.follow_path && !app.racing) || app.follow_pointer) {
    ImGui::Indent();
    if (!app.follow_pointer && ImGui::RadioButton("no brain: the stage-1 gait", app.brain_index < 0)) {
      app.brain_index = -1;
      changed = true;
    }
    for (int i = 0; i < int(app.creature.brains.size()); ++i) {
      const BrainRecord& b = app.creature.brains[size_t(i)];
      char label[160];
      std::snprintf(label, sizeof label, "%s  (trained on %s, %.1f)##brain%d", b.name.c_str(),
                    b.trained_on.empty() ? "?" : b.trained_on.c_str(), b.fitness, i);
      if (ImGui::RadioButton(label, app.brain_index == i)) {
        app.brain_index = i;
        changed = true;
      }
      probe("Stages/brain" + std::to_string(i));
    }
    ImGui::Unindent();
  }
  if (changed) restart_live(app);
  if (app.pending_live.active()) ImGui::TextDisabled("%s...", app.pending_live.what.c_str());
  if (app.live && app.live->following())
    ImGui::TextDisabled("%.2f m from the path, %.0f%% along", app.live->path_distance(),
                        100.0 * app.live->path_progress());
  tank_modes_panel(app);

  section("Stage 2: a new brain");
  static char name[64] = "follow";
  ImGui::SetNextItemWidth(120);
  ImGui::InputText("name", name, sizeof name);
  app.training_brain_name = name[0] ? name : "follow";
  ImGui::SameLine();
  const bool training =
      app.training && (app.training->status() == RunStatus::Running || app.training->status() == RunStatus::Paused);
  const bool on_path = training_needs_path(app);
  ImGui::BeginDisabled(training || (on_path && !has_path));
  if (ImGui::Button(on_path ? "Train on this path###train" : "Train###train")) start_training_run(app);
  probe("Stages/Train");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    if (on_path) ImGui::SetTooltip("Shim & Kim's form: trains on the path drawn.");
    else
      ImGui::SetTooltip(
          "Recipe %s: trains on new generated paths every generation (turns, corners,\n"
          "hairpins, climbs), so the brain follows paths it never saw, this one too.\n"
          "The recipe is in the Evolution panel, stage 2.",
          recipe_name(app.train_recipe));
  }
  if (training) {
    const RunProgress p = app.training->progress();
    ImGui::TextDisabled("training: generation %d / %d, ETA %s", p.generation, app.train_settings.generations,
                        format_duration(remaining_seconds(p, app.train_settings.generations)).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Its progress and plot are in the Evolution panel, stage 2.");
  }

  ImGui::End();
}

}  // namespace evo::gui
