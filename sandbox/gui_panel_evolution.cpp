// The Evolution panel: settings, start / pause / stop, progress and the live fitness plot
// (best, mean, min per generation, as the paper's Fig. 10) for stage 1 or stage 2.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "brain/train_settings_fields.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/thread_pool.h"
#include "evolve/checkpoint.h"
#include "evolve/evolution.h"
#include "evolve/settings_fields.h"
#include "gui_app.h"
#include "gui_plot.h"
#include "gui_script.h"

namespace evo::gui {

namespace {

constexpr float kColumn = 206.0f;  // x of the second column of settings
// The plot fills the panel down to the summary line under it; in the default layout at 720 p
// that leaves it about 95 px for stage 1, so a larger minimum would push the summary out.
constexpr float kMinPlotHeight = 80.0f;

bool active(RunStatus s) { return s == RunStatus::Running || s == RunStatus::Paused; }

void run_buttons(RunStatus status, bool can_start, const char* start_label, const std::function<void()>& start,
                 const std::function<void()>& pause, const std::function<void()>& resume,
                 const std::function<void()>& stop) {
  ImGui::BeginDisabled(active(status) || !can_start);
  if (ImGui::Button(start_label, ImVec2(96, 0))) start();
  probe("Evolution/Start");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!active(status));
  if (status == RunStatus::Paused) {
    if (ImGui::Button("Resume", ImVec2(80, 0))) resume();
  } else if (ImGui::Button("Pause", ImVec2(80, 0))) {
    pause();
  }
  probe("Evolution/Pause");
  ImGui::SameLine();
  if (ImGui::Button("Stop", ImVec2(80, 0))) stop();
  probe("Evolution/Stop");
  ImGui::EndDisabled();
}

// The settings both stages share, in two columns; the caller adds one more field after.
void run_fields(int* population, int* threads, int* generations, uint64_t* seed, int* steps) {
  ImGui::InputInt("population", population, 10);
  ImGui::SameLine(kColumn);
  ImGui::InputInt("threads", threads, 1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Evaluation threads; 0 = every core.");
  ImGui::InputInt("generations", generations, 5);
  ImGui::SameLine(kColumn);
  ImGui::InputScalar("seed", ImGuiDataType_U64, seed);  // every seed the engine takes
  ImGui::InputInt("steps", steps, 100);
  ImGui::SameLine(kColumn);
}

// The water a run evolves in (sim/sim_config.h kWaters); its creatures keep it.
void water_combo(DragModel* water) {
  ImGui::SetNextItemWidth(118);
  if (ImGui::BeginCombo("water", drag_model_name(*water))) {
    for (DragModel d : kWaters)
      if (ImGui::Selectable(drag_model_name(d), d == *water)) *water = d;
    ImGui::EndCombo();
  }
  probe("Evolution/water");
  if (ImGui::IsItemHovered()) {  // each water's description (sim/water.h)
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
    for (DragModel d : kWaters)
      ImGui::Text("%s%s: %s", drag_model_name(d), d == SimConfig{}.drag_model ? " (the default)" : "",
                  drag_model_description(d));
    ImGui::TextUnformatted("Both with muscles: torque falls with joint speed, power is limited.");
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

// The cost-of-transport budget C (docs/stage1.md, Cost budget; `evolve --max-cost-of-transport`):
// off by default, and disabled for servo physics, whose motors report no work (the engine
// refuses a budget there).
void cost_budget_field(EvolutionSettings& s) {
  double* budget = &s.trial.params.max_cost_of_transport;
  const bool servo = !cost_budget_possible(s);
  ImGui::BeginDisabled(servo);
  // Typed, without step buttons: with them the field and its label ran past the panel's edge.
  ImGui::InputDouble("max CoT", budget, 0.0, 0.0, "%.2f");
  probe("Evolution/max CoT");
  ImGui::EndDisabled();
  evolution_field("max_cost_of_transport").clamp(s);
  if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
  if (servo) {
    ImGui::SetTooltip(
        "A cost-of-transport budget needs muscle physics: servo motors (the paper's)\n"
        "report no work. This run's creatures are servo-era.");
    return;
  }
  ImGui::SetTooltip(
      "Cost-of-transport budget C (0: off, the paper's fitness). The fitness is\n"
      "multiplied by min(1, C / CoT), CoT = muscle work / (weight x distance), so\n"
      "the fastest gait within the budget wins. Measured: at the first run's\n"
      "60 x 40 x 600, C = 0.3 bred 0.87 / 0.52 / 2.21 BL/s with seeds 1-3, against\n"
      "2.36 / 2.04 / 1.95 without, so the first run keeps none; at the paper's\n"
      "300 x 100 x 1500, C = 0.26 bred the bundled clapper (1.89 BL/s at CoT 0.27).");
}

// The steering term (docs/stage1.md, Steering; `evolve --steer-radius --steer-speed
// --steer-samples --steer-power`): off by default. Its four fields open from a button beside
// Stop, in a popup, because the panel has no line left above the plot.
void steering_button(EvolutionSettings& s) {
  SteerTrial& t = s.trial.steer;
  if (ImGui::Button(t.radius_bl > 0.0 ? "steer*" : "steer")) ImGui::OpenPopup("steering term");
  probe("Evolution/steer");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The steering term (off: the paper's fitness). Each creature that swims the whole\n"
        "trial also swims under a few held commands, as a stage-2 brain would drive it, and\n"
        "its fitness is multiplied by how tightly and quickly it turns its worse way. Costs\n"
        "commands x 6 s more simulation per creature. Measured: sculler (2 BL, 1 BL/s, 8\n"
        "commands, C 0.26) turns 2.0 BL at 16-18 deg/s; power 1 breeds 41-43 deg/s turners.");
  if (!ImGui::BeginPopup("steering term")) return;
  ImGui::PushItemWidth(90);
  ImGui::InputDouble("aim radius R, BL (0: off)", &t.radius_bl, 0.0, 0.0, "%.2f");
  probe("Evolution/steer radius");
  ImGui::InputDouble("aim speed V, BL/s", &t.speed_bl, 0.0, 0.0, "%.2f");
  ImGui::InputInt("held commands", &t.samples, 2);
  ImGui::InputDouble("power (0.5: sqrt)", &t.power, 0.0, 0.0, "%.2f");
  ImGui::PopItemWidth();
  ImGui::TextDisabled(
      "a turn scores min(1, R / radius) x min(1, speed / V);\nthe factor is the worse side's best, to the power");
  ImGui::EndPopup();
  // The engine's bounds (evolve/settings_fields.h).
  for (const char* field : {"steer.radius_bl", "steer.speed_bl", "steer.samples", "steer.power"})
    evolution_field(field).clamp(s);
}

void progress_line(const RunProgress& p, int generations) {
  const bool done = p.status == RunStatus::Finished;
  const int generation = done ? generations : p.generation;
  const float within = !done && p.to_evaluate > 0 ? float(p.evaluated) / float(p.to_evaluate) : 0.0f;
  const float overall = generations > 0 ? (float(generation) + within) / float(generations) : 0.0f;
  // The time left, at this run's pace so far, while there is work to wait for.
  const double eta = remaining_seconds(p, generations);
  const std::string left = active(p.status) && eta >= 0.0 ? "  ETA " + format_duration(eta) : "";
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s  generation %d / %d  (%zu / %zu)%s", run_status_name(p.status),
                std::min(generation, generations), generations, p.evaluated, p.to_evaluate, left.c_str());
  ImGui::ProgressBar(std::clamp(overall, 0.0f, 1.0f), ImVec2(-1, 0), buf);
}

// Replaces the stage-1 run with one from `st` (new or loaded) saving to `dir` (none if empty),
// started in the background; each new champion swims on stage.
void launch_run(App& app, EvolutionState st, const std::string& dir) {
  app.run.reset();
  app.speed_meter->forget();  // the new run's ids are the old run's, for other creatures
  app.run_settings = st.settings;
  app.run = std::make_unique<EvolutionRun>(std::move(st), app.threads, dir);
  start_in_background([&] { app.run->start(); }, kEvolutionNice);
  app.watch_best = true;
}

// Carries on a saved run (its folder's checkpoint.json, from a Start here or from `evoquarium
// evolve --out`) up to the generations field or the run's own target, whichever is more, and
// keeps saving into the same folder.
void continue_saved_run(App& app) {
  const std::string dir = app.run_dir;
  EvolutionState st;
  try {
    st = load_checkpoint((std::filesystem::path(dir) / "checkpoint.json").string());
  } catch (const InputError& e) {
    app.say(e.what(), true);
    return;
  }
  const int done = st.generation + 1;
  st.settings.generations = std::max(st.settings.generations, app.settings.generations);
  if (done >= st.settings.generations) {
    app.say(dir + ": " + std::to_string(done) + " generations already done; raise generations to go on", true);
    return;
  }
  app.settings = st.settings;  // the panel shows the run's own settings
  launch_run(app, std::move(st), dir);
  app.say("evolution continued after generation " + std::to_string(done - 1) + " of " + dir + ", up to " +
          std::to_string(app.settings.generations));
}

// The folder a run saves to, and Continue, which carries on the run saved there (either stage).
void saved_run_fields(char* dir, size_t size, RunStatus status, const std::function<void()>& carry_on) {
  ImGui::BeginDisabled(active(status));
  ImGui::SetNextItemWidth(-92);
  ImGui::InputText("##run_dir", dir, size);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The folder this run saves to after every generation (checkpoint.json,\n"
        "generations.csv, best.creature.json). Continue carries on the run saved there.");
  ImGui::SameLine();
  ImGui::BeginDisabled(!dir[0]);
  if (ImGui::Button("Continue", ImVec2(84, 0))) carry_on();
  probe("Evolution/Continue");
  ImGui::EndDisabled();
  ImGui::EndDisabled();
}

// How many of the generation swim in the tank at once (changeable while the run goes on).
void tank_count_field(App& app) {
  ImGui::SetNextItemWidth(96);
  ImGui::InputInt("in the tank", &app.tank_count, 4);
  probe("Evolution/in the tank");
  const int population = app.snapshot && !app.snapshot->population.empty() ? int(app.snapshot->population.size())
                                                                           : app.settings.population;
  app.tank_count = std::clamp(app.tank_count, 1, std::max(1, population));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The best this many of the generation shown swim together in the tank,\n"
        "each in its own lane. Hover one for its rank, click it to put it on stage.");
}

void stage1(App& app) {
  const RunStatus status = app.run ? app.run->status() : RunStatus::Idle;
  EvolutionSettings& s = app.settings;
  ImGui::BeginDisabled(active(status));
  ImGui::PushItemWidth(96);
  run_fields(&s.population, &app.threads, &s.generations, &s.seed, &s.trial.steps);
  ImGui::Checkbox("phase genes", &s.phase_offsets);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Per-motor phase offsets (paper section 9) and a wave gene that delays each\n"
        "further copy of a recursive node, so tails can carry a travelling wave.\n"
        "Off is paper-faithful: every joint in step. On by default: a first run\n"
        "(60 x 40 x 600, 4-8 s) breeds a median 2.0 BL/s with both boxes ticked, 1.1 with\n"
        "neither, in the reactive water.");
  water_combo(&s.trial.sim.drag_model);
  ImGui::SameLine();
  ImGui::Checkbox("per body length", &s.trial.params.in_body_lengths);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Fitness in body lengths instead of metres: rewards speed for the size\n"
        "(the BL/s shown), not big bodies. Off is the paper's fitness.\n"
        "On by default (see phase genes).");
  ImGui::Checkbox("from the stage", &app.breed_on);
  probe("Evolution/from the stage");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Breed on from the creature on stage (evoquarium evolve --from): generation 0\n"
        "holds it and mutants of it instead of random genomes, so evolution starts\n"
        "where that creature is. It must share the run's water and phase genes.\n"
        "skipper was bred on this way from clapper with a rudder (docs/stage1.md).");
  ImGui::PopItemWidth();
  ImGui::EndDisabled();
  // The engine's bounds (evolve/settings_fields.h): nothing it accepts is rewritten here.
  for (const char* field : {"population", "generations", "steps"}) evolution_field(field).clamp(s);
  app.threads = std::clamp(app.threads, 0, kMaxThreads);

  const std::string problem = validate_settings(s);
  run_buttons(
      status, problem.empty(), "Start",
      [&] {
        EvolutionState st = start_evolution(s);
        std::string from;
        if (app.breed_on) {
          const std::string refusal = app.has_creature ? founder_mismatch(app.creature, s) : "no creature on stage";
          if (!refusal.empty()) {
            app.say("cannot breed on from " + (app.has_creature ? app.creature.name : std::string("the stage")) + ": " +
                        refusal,
                    true);
            return;
          }
          st.founders = {app.creature.genome};
          from = ", bred on from " + app.creature.name;
        }
        std::string not_saved;
        const std::string dir = new_run_folder(app, "evolution", &not_saved);
        if (!dir.empty()) std::snprintf(app.run_dir, sizeof app.run_dir, "%s", dir.c_str());
        launch_run(app, std::move(st), dir);
        const std::string what = "evolution started: population " + std::to_string(s.population) + ", " +
                                 std::to_string(s.generations) + " generations, seed " + std::to_string(s.seed) + ", " +
                                 drag_model_name(s.trial.sim.drag_model) + " water" + fitness_terms_text(s.trial) +
                                 from;
        if (not_saved.empty()) app.say(what + ", saved to " + dir);
        else app.say(what + "; not saved: " + not_saved, true);
      },
      [&] { app.run->pause(); }, [&] { app.run->resume(); },
      [&] {
        app.run->stop();
        app.say("evolution stopped");
      });
  ImGui::SameLine();  // after Stop, the one free place on the panel's lines
  ImGui::BeginDisabled(active(status));
  steering_button(s);
  ImGui::EndDisabled();
  if (!problem.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", problem.c_str());
  saved_run_fields(app.run_dir, sizeof app.run_dir, status, [&] { continue_saved_run(app); });
  tank_count_field(app);
  // Beside it, where the settings above have no room left (the plot below needs its height).
  ImGui::SameLine(kColumn);
  ImGui::BeginDisabled(active(status));
  ImGui::SetNextItemWidth(64);
  cost_budget_field(s);
  ImGui::EndDisabled();

  if (app.run) progress_line(app.run->progress(), s.generations);
  std::vector<PlotSeries> series = {{"best", IM_COL32(255, 140, 90, 255), {}},
                                    {"mean", IM_COL32(255, 215, 110, 255), {}},
                                    {"min", IM_COL32(90, 200, 220, 255), {}}};
  if (app.snapshot)
    for (const GenerationStats& g : app.snapshot->history) {
      series[0].values.push_back(float(g.best));
      series[1].values.push_back(float(g.mean));
      series[2].values.push_back(float(g.min));
    }
  plot_lines("fitness1", series, std::max(kMinPlotHeight, ImGui::GetContentRegionAvail().y - 26.0f), "generation");
  if (app.snapshot && !app.snapshot->history.empty()) {
    const GenerationStats& g = app.snapshot->history.back();
    ImGui::TextDisabled("best %.2f (%.2f BL/s)  mean %.2f  %.0f evals/s", g.best, g.best_bl_per_s, g.mean,
                        g.evals_per_s);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "The best swims %.3f body lengths/s (10 s from rest, as evoquarium swim).\n"
          "%d blew up, %d cut off at a quarter of the trial.\n"
          "%d simulated, %d reused: offspring that grew a body already simulated\n"
          "last generation take its score (the same bits) instead of swimming again.",
          g.best_bl_per_s, g.blowups, g.cutoffs, g.evaluations, g.reused);
  } else {
    ImGui::TextDisabled(app.settings.trial.params.in_body_lengths
                            ? "fitness: distance swum in body lengths (higher is better)"
                            : "fitness: distance swum in metres (higher is better)");
  }
}

void stage2(App& app) {
  const RunStatus status = app.training ? app.training->status() : RunStatus::Idle;
  TrainSettings& s = app.train_settings;
  ImGui::BeginDisabled(active(status));
  // Where the settings start, as `train --recipe` (brain/train_recipe.h).
  ImGui::SetNextItemWidth(96);
  if (ImGui::BeginCombo("recipe", app.train_settings_of_run ? "the run's" : recipe_name(app.train_recipe))) {
    for (TrainRecipe r : kTrainRecipes) {
      if (ImGui::Selectable(recipe_name(r), r == app.train_recipe)) choose_train_recipe(app, r);
      probe(std::string("Evolution/recipe ") + recipe_name(r));
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", recipe_summary(r));
    }
    ImGui::EndCombo();
  }
  probe("Evolution/recipe");
  if (ImGui::IsItemHovered()) {
    if (app.train_settings_of_run)
      ImGui::SetTooltip(
          "The settings of the run Continue carried on.\nChoosing a recipe sets every field below but the seed.");
    else
      ImGui::SetTooltip("%s: %s.\nChoosing one sets every field below but the seed, as `train --recipe`.",
                        recipe_name(app.train_recipe), recipe_summary(app.train_recipe));
  }
  // A fast body on the paths recipe: say which suits it, as `train` does (brain/train_recipe.h).
  if (const std::optional<TrainRecipe> better = suggested_train_recipe(app)) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s suits this body", recipe_name(*better));
    probe("Evolution/recipe hint");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "The body on stage swims %.3g BL/s or more: the %s recipe trains such bodies\n"
          "into better followers than %s (docs/training.md, Fast bodies).",
          kFastRecipeBlPerS, recipe_name(*better), recipe_name(app.train_recipe));
  }
  ImGui::PushItemWidth(96);
  run_fields(&s.population, &app.threads, &s.generations, &s.seed, &s.steps);
  ImGui::InputInt("hidden", &s.hidden, 1);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Hidden units; 0 = one per motor in the paper's form, two with the bend outputs.");
  ImGui::PopItemWidth();
  ImGui::EndDisabled();
  // The engine's bounds (brain/train_settings_fields.h), as in stage 1.
  for (const char* field : {"population", "generations", "steps", "hidden"}) train_field(field).clamp(s);
  app.threads = std::clamp(app.threads, 0, kMaxThreads);

  const bool has_path = current_path(app).has_value() || !training_needs_path(app);
  run_buttons(
      status, app.has_creature && has_path && validate_train_settings(s).empty(), "Train",
      [&] { start_training_run(app); }, [&] { app.training->pause(); }, [&] { app.training->resume(); },
      [&] {
        app.training->stop();
        app.say("training stopped: the best brain so far is kept");
      });
  if (!app.has_creature || !has_path)
    ImGui::TextColored(ImVec4(1, 0.7f, 0.4f, 1), training_needs_path(app) ? "Needs a creature on stage and a path."
                                                                          : "Needs a creature on stage.");
  saved_run_fields(app.train_dir, sizeof app.train_dir, status, [&] { continue_training_run(app); });
  if (app.training) progress_line(app.training->progress(), s.generations);

  std::vector<PlotSeries> series = {{"best", IM_COL32(255, 140, 90, 255), {}},
                                    {"mean", IM_COL32(255, 215, 110, 255), {}},
                                    {"median", IM_COL32(90, 200, 220, 255), {}}};
  if (app.training_snapshot)
    for (const TrainGenerationStats& g : app.training_snapshot->history) {
      // Failures score 1e4 or more: the mean would flatten the plot, so it is clipped there.
      series[0].values.push_back(float(g.best));
      series[1].values.push_back(float(std::min(g.mean, 1e4)));
      series[2].values.push_back(float(std::min(g.median, 1e4)));
    }
  plot_lines("fitness2", series, std::max(kMinPlotHeight, ImGui::GetContentRegionAvail().y - 26.0f), "generation");
  if (app.training_snapshot && !app.training_snapshot->history.empty()) {
    const TrainGenerationStats& g = app.training_snapshot->history.back();
    // Short enough for the panel; the failures are in the tooltip, as in stage 1.
    ImGui::TextDisabled("best %.2f  %.2f BL off the path  %.0f%% along", g.best, g.best_mean_distance_bl,
                        100.0 * g.best_progress);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "The best brain kept %.2f body lengths from the path on average and covered\n"
          "%.0f%% of it. This generation %d lost the path (heading failure), %d blew up.",
          g.best_mean_distance_bl, 100.0 * g.best_progress, g.heading_failures, g.blowups);
  } else {
    ImGui::TextDisabled("fitness: distance to the path, minus speed along it (lower is better)");
  }
}

}  // namespace

void evolution_panel(App& app) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 430), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Evolution")) {
    ImGui::End();
    return;
  }
  ImGui::RadioButton("Stage 1: bodies", &app.stage, 1);
  probe("Evolution/Stage 1");
  ImGui::SameLine();
  ImGui::RadioButton("Stage 2: path brain", &app.stage, 2);
  probe("Evolution/Stage 2");
  ImGui::Separator();
  if (app.stage == 1) stage1(app);
  else stage2(app);
  ImGui::End();
}

void poll_evolution(App& app) {
  if (!app.run) return;
  std::shared_ptr<const EvolutionSnapshot> snap = app.run->snapshot();
  // Only a change on the run's side replaces what is shown: edits made after it ended stay.
  if (!snap || snap == app.run_snapshot) return;
  app.run_snapshot = snap;
  app.snapshot = snap;
  // Keep/discard requests publish a new snapshot of the same generation: new rows at once.
  app.rows = population_rows(*snap);
  if (snap->generation == app.snapshot_generation) return;
  app.snapshot_generation = snap->generation;
  app.speed_meter->drop_waiting();  // the last generation's rows are not shown any more
  for (const PopulationRow& r : app.rows)
    app.speed_meter->request(r.id, snap->population[size_t(r.slot)].genome, snap->physics, snap->drag);
  if (app.watch_best && !app.rows.empty()) {
    const PopulationRow& best = app.rows.front();
    const Creature c = snapshot_creature(*snap, best.slot, "gen" + std::to_string(snap->generation) + "_best");
    set_creature(app, c, best.id, "best of generation " + std::to_string(snap->generation));
  }
}

}  // namespace evo::gui
