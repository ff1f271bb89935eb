#include "gui_script.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "genome/expand.h"
#include "gui_app.h"
#include "render/screenshot.h"

namespace evo::gui {

namespace {

struct Rect {
  ImVec2 min, max;
  int frame = 0;
};
// Widgets probed this frame and the last; a script clicks what the user could see.
std::map<std::string, Rect>& probes() {
  static std::map<std::string, Rect> m;
  return m;
}
int probe_frame = 0;

bool compare(double a, const std::string& op, double b) {
  if (op == "<") return a < b;
  if (op == "<=") return a <= b;
  if (op == "==") return a == b;
  if (op == ">=") return a >= b;
  if (op == ">") return a > b;
  if (op == "!=") return a != b;
  throw std::invalid_argument("unknown comparison " + op);
}

double number(const std::string& s) {
  size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument("not a number: " + s);
  return v;
}

// A key a script can press: a letter, a digit or "space", as GLFW numbers them (the ImGui
// backend indexes io.KeysDown by GLFW's key codes).
int script_key(const std::string& name) {
  if (name == "space" || name == "SPACE") return GLFW_KEY_SPACE;
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0])))
    return GLFW_KEY_A + (std::toupper(static_cast<unsigned char>(name[0])) - 'A');
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) return GLFW_KEY_0 + (name[0] - '0');
  throw std::invalid_argument("unknown key " + name + " (a letter, a digit or space)");
}

}  // namespace

void probe(const std::string& name) {
  // Only what a user could click: scrolled out of its window, a widget is not there.
  if (ImGui::IsItemVisible()) probes()[name] = Rect{ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), probe_frame};
}

double script_quantity(const App& app, const std::string& name) {
  if (name == "frame") return app.frame;
  if (name == "render_scale") return app.renderer ? app.renderer->settings.render_scale : 0.0;
  if (name == "generations") return app.snapshot ? double(app.snapshot->history.size()) : 0.0;
  if (name == "rows") return double(app.rows.size());
  if (name == "path_points") return double(app.path.points().size());
  if (name == "path_length_bl")  // the path in the editor, in body lengths of the creature on stage
    return app.has_creature ? PathEditor::length(app.path.points()) / body_length(expand(app.creature.genome)) : 0.0;
  if (name == "path_in_body_lengths") return app.path_units == PathUnits::BodyLengths ? 1.0 : 0.0;
  if (name == "has_creature") return app.has_creature ? 1.0 : 0.0;
  if (name == "creature_id") return double(app.creature_id);
  if (name == "watch_best") return app.watch_best ? 1.0 : 0.0;
  if (name == "links") return double(app.live ? app.live->plan().parts.size() : 0);
  if (name == "following") return app.live && app.live->following() ? 1.0 : 0.0;
  if (name == "brains") return double(app.creature.brains.size());
  if (name == "paper_water") return app.creature.drag == DragModel::Paper ? 1.0 : 0.0;  // on stage
  if (name.rfind("train_recipe_", 0) == 0)  // 1 while the stage-2 recipe is the one named
    return !app.train_settings_of_run && name.substr(13) == recipe_name(app.train_recipe) ? 1.0 : 0.0;
  if (name == "train_settings_of_run") return app.train_settings_of_run ? 1.0 : 0.0;  // after Continue
  if (name.rfind("recipe_hint_", 0) == 0) {  // 1 while the Training panel points to the recipe named
    const std::optional<TrainRecipe> hint = suggested_train_recipe(app);
    return hint && name.substr(12) == recipe_name(*hint) ? 1.0 : 0.0;
  }
  if (name == "training_generations")
    return app.training_snapshot ? double(app.training_snapshot->history.size()) : 0.0;
  if (name == "kept" || name == "removed") {
    if (!app.snapshot) return 0.0;
    int n = 0;
    for (const Individual& i : app.snapshot->population) n += name == "kept" ? i.pinned : i.removed;
    return n;
  }
  if (name == "busy")  // jobs under way: a follower being placed, an export
    return (app.pending_live.active() ? 1.0 : 0.0) + (app.pending_export.active() ? 1.0 : 0.0);
  if (name == "exports") {
    int n = 0;
    for (const std::string& m : app.log) n += m.rfind("exported ", 0) == 0;
    return n;
  }
  if (name == "errors") return app.errors;  // messages said as errors
  // The generation in the tank: how many swim, the rank (1 = best) under the pointer and on
  // stage (0: none).
  if (name == "tank_creatures") return app.tank_shown && app.tank_frame ? double(app.tank_frame->members.size()) : 0.0;
  if (name == "tank_count") return app.tank_count;
  // The Evolution panel's stage-1 fields as it left them (its clamps: evolve/settings_fields.h).
  if (name == "population_setting") return app.settings.population;
  if (name == "generations_setting") return app.settings.generations;
  if (name == "steps_setting") return app.settings.trial.steps;
  if (name == "threads_setting") return app.threads;
  if (name == "tank_hovered_rank")
    return app.tank_frame && app.tank_hovered >= 0 && app.tank_hovered < int(app.tank_frame->members.size())
               ? app.tank_frame->members[size_t(app.tank_hovered)].rank + 1
               : 0.0;
  if (name == "selected_rank") {
    const int row = find_row(app.rows, app.creature_id);
    return row >= 0 ? app.rows[size_t(row)].rank + 1 : 0.0;
  }
  if (name == "recording") return app.recorder ? 1.0 : 0.0;
  if (name == "recorded_frames") return app.recorder ? app.recorder->frames() : 0.0;  // this recording's
  if (name == "tank_seconds") return app.tank_clock;         // the tank's clock (exact while recording)
  if (name == "ui_draws") return double(app.ui_draws);       // the panels' layer drawn anew
  if (name == "render_cpu") return cpu_layout().render_cpu;  // the render thread's core, -1 for none
  if (name == "background_threads") return cpu_layout().background;
  if (name == "background_on_render_cpu") return cpu_layout().background_on_render_cpu;
  if (name == "ui_checked") return double(app.ui_checked);               // partial updates checked
  if (name == "ui_mismatched_pixels") return double(app.ui_mismatched);  // where they differed
  if (name == "ui_drawn_share")  // the share of the layer's pixels drawn again, each time it was due
    return app.ui_draws > 0 ? app.ui_pixels_drawn / app.ui_pixels_offered : 0.0;
  // The pointer mode and the race (gui_pointer.cpp). NaN when there is none: every
  // comparison with it fails, so wait_until waits for it.
  if (name == "target_distance_bl")
    return app.follow_pointer && app.pointer_frame ? app.pointer_frame->distance_bl : std::nan("");
  if (name == "following_pointer") return app.follow_pointer && app.pointer_frame ? 1.0 : 0.0;
  if (name == "race_followers") return app.racing && app.race_frame ? double(app.race_frame->lanes.size()) : 0.0;
  if (name == "race_heats") return app.racing && app.race_frame ? double(app.race_frame->heats) : 0.0;
  if (name == "race_creatures") {  // the bodies racing (the one on stage and those beside it)
    if (!app.racing || !app.race_frame) return 0.0;
    std::set<int> bodies;
    for (const PathRace::Lane& l : app.race_frame->lanes) bodies.insert(l.body);
    return double(bodies.size());
  }
  if (name == "race_roster") return double(app.racers.size());  // creatures with brains kept to race
  // The camera and the creature on stage in the tank's generation (F): whether the camera
  // follows it, and how far its target is from it, in radii of the body (the sphere that
  // holds it); NaN when it is not in the tank.
  if (name == "camera_follows") return app.tank_shown && app.tank_following ? 1.0 : 0.0;
  if (name == "camera_off_selected") {
    if (!app.tank_shown) return std::nan("");
    for (const SceneCreature& c : app.scene.creatures)
      if (c.selected) return double(glm::length(app.camera.target - c.centre_of_mass) / c.extent);
    return std::nan("");
  }
  // The cost-of-transport budget: the Evolution panel's (0: off) and the run's.
  if (name == "cost_budget") return app.settings.trial.params.max_cost_of_transport;
  if (name == "cost_budget_possible") return cost_budget_possible(app.settings) ? 1.0 : 0.0;  // else greyed
  if (name == "run_cost_budget") return app.run ? app.run_settings.trial.params.max_cost_of_transport : 0.0;
  if (name == "steer_radius") return app.settings.trial.steer.radius_bl;
  if (name == "run_steer_radius") return app.run ? app.run_settings.trial.steer.radius_bl : 0.0;
  if (name == "run_steer_power") return app.run ? app.run_settings.trial.steer.power : 0.0;
  if (name == "running") return app.run && app.run->status() == RunStatus::Running ? 1.0 : 0.0;
  if (name == "paused") return app.run && app.run->status() == RunStatus::Paused ? 1.0 : 0.0;
  if (name == "training")  // a stage-2 run under way (running or paused)
    return app.training && (app.training->status() == RunStatus::Running || app.training->status() == RunStatus::Paused)
               ? 1.0
               : 0.0;
  throw std::invalid_argument("unknown quantity " + name);
}

Script::Script(const std::string& file) : file_(file) {
  std::istringstream in(read_file(file, 1u << 20));
  std::string line;
  int line_no = 0;
  static const std::map<std::string, std::pair<size_t, size_t>> arity = {
      {"frames", {1, 1}},       {"click", {1, 1}},      {"wait_for", {1, 2}},       {"wait_until", {3, 4}},
      {"drag_floor", {4, 400}}, {"expect", {3, 3}},     {"say", {0, 400}},          {"screenshot", {1, 1}},
      {"set", {2, 2}},          {"record", {1, 3}},     {"drop", {1, 400}},         {"point_floor", {2, 2}},
      {"hover_tank", {1, 1}},   {"click_tank", {1, 1}}, {"measure_frames", {1, 1}}, {"hover", {1, 1}},
      {"key", {1, 1}}};
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    Step s;
    s.line = line_no;
    if (!(words >> s.op)) continue;
    for (std::string w; words >> w;) s.args.push_back(w);
    // "click" names may contain spaces: everything after the command is the name.
    if ((s.op == "click" || s.op == "hover" || s.op == "wait_for") && s.args.size() > 1) {
      std::string joined;
      size_t n =
          s.op == "wait_for" && s.args.size() > 1 && std::isdigit(s.args.back()[0]) ? s.args.size() - 1 : s.args.size();
      for (size_t i = 0; i < n; ++i) joined += (i ? " " : "") + s.args[i];
      std::vector<std::string> rest(s.args.begin() + long(n), s.args.end());
      s.args = {joined};
      s.args.insert(s.args.end(), rest.begin(), rest.end());
    }
    auto it = arity.find(s.op);
    if (it == arity.end())
      throw InputError(input_message(file, "line " + std::to_string(line_no), "unknown step " + s.op));
    if (s.args.size() < it->second.first || s.args.size() > it->second.second ||
        (s.op == "drag_floor" && s.args.size() % 2 != 0))
      throw InputError(input_message(file, "line " + std::to_string(line_no), "wrong number of arguments for " + s.op));
    if (s.op == "key") try {
        script_key(s.args[0]);
      } catch (const std::invalid_argument& e) {
        throw InputError(input_message(file, "line " + std::to_string(line_no), e.what()));
      }
    steps_.push_back(std::move(s));
  }
}

void Script::fail(const Step& s, const std::string& why) {
  failed_ = true;
  error_ = input_message(file_, "line " + std::to_string(s.line), why);
}

void Script::next() {
  ++pc_;
  phase_ = 0;
  step_start_ = -1.0;
}

void Script::inject(App& app, ImGuiIO& io) {
  ++probe_frame;
  if (done()) return;
  const Step& s = steps_[pc_];
  // A hover holds the pointer until a step that moves it (the backend resets it every frame).
  static const char* const kPointerSteps[] = {"click",       "hover",      "drag_floor",
                                              "point_floor", "hover_tank", "click_tank"};
  if (std::find(std::begin(kPointerSteps), std::end(kPointerSteps), s.op) != std::end(kPointerSteps))
    hold_pointer_ = false;
  if (hold_pointer_) io.MousePos = held_pointer_;
  if (step_start_ < 0.0) step_start_ = app.clock;
  const double waited = app.clock - step_start_;
  try {
    if (s.op == "frames") {
      if (phase_++ >= int(number(s.args[0]))) next();
    } else if (s.op == "hover") {
      auto it = probes().find(s.args[0]);
      if (it == probes().end() || it->second.frame < probe_frame - 2) {
        if (waited > 5.0) fail(s, "no widget \"" + s.args[0] + "\" on screen");
        return;
      }
      held_pointer_ =
          ImVec2(0.5f * (it->second.min.x + it->second.max.x), 0.5f * (it->second.min.y + it->second.max.y));
      io.MousePos = held_pointer_;
      hold_pointer_ = true;
      next();
    } else if (s.op == "click") {
      auto it = probes().find(s.args[0]);
      if (it == probes().end() || it->second.frame < probe_frame - 2) {
        if (waited > 5.0) fail(s, "no widget \"" + s.args[0] + "\" on screen");
        return;
      }
      const ImVec2 c(0.5f * (it->second.min.x + it->second.max.x), 0.5f * (it->second.min.y + it->second.max.y));
      io.MousePos = c;
      // Three frames: hover, press, release (ImGui's Button fires on the release).
      io.MouseDown[0] = phase_ == 1;
      if (++phase_ > 2) next();
    } else if (s.op == "wait_for") {
      const double limit = s.args.size() > 1 ? number(s.args[1]) : 30.0;
      auto it = probes().find(s.args[0]);
      if (it != probes().end() && it->second.frame >= probe_frame - 2) next();
      else if (waited > limit) fail(s, "timed out waiting for widget \"" + s.args[0] + "\"");
    } else if (s.op == "wait_until") {
      const double limit = s.args.size() > 3 ? number(s.args[3]) : 60.0;
      if (compare(script_quantity(app, s.args[0]), s.args[1], number(s.args[2]))) next();
      else if (waited > limit)
        fail(s, "timed out: " + s.args[0] + " is " + std::to_string(script_quantity(app, s.args[0])));
    } else if (s.op == "drag_floor") {
      if (phase_ == 0) {
        // World points on the drawing plane -> pixels, 4 frames per segment.
        drag_points_.clear();
        std::vector<ImVec2> corners;
        for (size_t i = 0; i + 1 < s.args.size(); i += 2) {
          glm::vec2 px;
          // Relative to the point under the camera's target, so a script works wherever the
          // creature has swum to.
          const glm::vec3 w(app.camera.target.x + float(number(s.args[i])), app.path.height,
                            app.camera.target.z + float(number(s.args[i + 1])));
          if (!project_to_pixel(app.camera, w, io.DisplaySize.x, io.DisplaySize.y, &px)) {
            fail(s, "a drag point is behind the camera");
            return;
          }
          corners.emplace_back(px.x, px.y);
        }
        drag_points_.push_back(corners[0]);
        for (size_t i = 1; i < corners.size(); ++i)
          for (int k = 1; k <= 4; ++k) {
            const float t = float(k) / 4.0f;
            drag_points_.emplace_back(corners[i - 1].x + t * (corners[i].x - corners[i - 1].x),
                                      corners[i - 1].y + t * (corners[i].y - corners[i - 1].y));
          }
      }
      // Frame 0: hover at the start; 1..n: held down along the points; n+1: released.
      const int n = int(drag_points_.size());
      const int k = std::min(phase_, n - 1);
      io.MousePos = drag_points_[size_t(std::max(k, 0))];
      io.MouseDown[0] = phase_ >= 1 && phase_ <= n;
      if (++phase_ > n + 1) next();
    } else if (s.op == "point_floor") {
      // A click on the water, through the mouse like a user's: the world point X, Z (metres
      // from the camera's target) at the pointer's depth is projected to a pixel, hovered,
      // pressed and released; the tank picks it back (app/pointer_pick.h).
      if (phase_ == 0)
        point_ = glm::vec3(app.camera.target.x + float(number(s.args[0])), float(pointer_depth(app)),
                           app.camera.target.z + float(number(s.args[1])));
      glm::vec2 px;
      if (!project_to_pixel(app.camera, point_, io.DisplaySize.x, io.DisplaySize.y, &px)) {
        fail(s, "the point is behind the camera");
        return;
      }
      io.MousePos = ImVec2(px.x, px.y);
      io.MouseDown[0] = phase_ == 1;
      if (++phase_ > 2) next();
    } else if (s.op == "measure_frames") {
      const int n = int(number(s.args[0]));
      if (phase_ == 0) {
        measure_from_ = app.frame_times.count();
        phases_from_ = app.phases.frames();
      }
      if (phase_++ >= n) {
        const std::vector<double>& all = app.frame_times.samples();
        const std::vector<double> measured(all.begin() + long(std::min(measure_from_, all.size())), all.end());
        std::printf("measured %zu frames: median %.2f ms, p99 %.2f ms, render scale %.2f\n", measured.size(),
                    1e3 * quantile(measured, 0.5), 1e3 * quantile(measured, 0.99),
                    app.renderer ? app.renderer->settings.render_scale : 0.0f);
        std::printf("%s", app.phases.report(phases_from_).c_str());
        std::fflush(stdout);
        next();
      }
    } else if (s.op == "hover_tank" || s.op == "click_tank") {
      // Aimed at the creature's torso as drawn last frame, again every frame (it swims on).
      const int rank = int(number(s.args[0]));
      const int member = tank_member_of_rank(app, rank - 1);
      const SceneCapsule* aim = nullptr;
      for (const SceneCapsule& c : app.scene.capsules)
        if (member >= 0 && c.creature == member && (!aim || c.torso)) aim = &c;
      if (!aim) {
        if (waited > 5.0) fail(s, "no creature of rank " + s.args[0] + " swims in the tank");
        return;
      }
      glm::vec2 px;
      if (!project_to_pixel(app.camera, aim->centre, io.DisplaySize.x, io.DisplaySize.y, &px)) {
        fail(s, "the tank creature of rank " + s.args[0] + " is behind the camera");
        return;
      }
      io.MousePos = ImVec2(px.x, px.y);
      // Hover: two frames. Click: hover, press, release (the tank selects on the release).
      if (s.op == "click_tank") io.MouseDown[0] = phase_ == 1;
      if (++phase_ > (s.op == "click_tank" ? 2 : 1)) next();
    } else if (s.op == "expect") {
      const double v = script_quantity(app, s.args[0]);
      if (!compare(v, s.args[1], number(s.args[2])))
        fail(s, "expected " + s.args[0] + " " + s.args[1] + " " + s.args[2] + ", got " + std::to_string(v));
      else next();
    } else if (s.op == "key") {
      // Down for one frame, up the next: ImGui's IsKeyPressed is true in the first. The GLFW
      // backend sets io.KeysDown only from its key callback, so nothing undoes it between.
      const int key = script_key(s.args[0]);
      io.KeysDown[key] = phase_ == 0;
      if (++phase_ > 1) next();
    } else if (s.op == "set" && s.args[0] == "max_cost_of_transport") {  // the Evolution panel's budget
      app.settings.trial.params.max_cost_of_transport = number(s.args[1]);
      next();
    } else if (s.op == "set" && s.args[0].rfind("steer_", 0) == 0) {  // the steering popup's fields
      SteerTrial& t = app.settings.trial.steer;
      const std::string& k = s.args[0];
      if (k == "steer_radius") t.radius_bl = number(s.args[1]);
      else if (k == "steer_speed") t.speed_bl = number(s.args[1]);
      else if (k == "steer_samples") t.samples = int(number(s.args[1]));
      else if (k == "steer_power") t.power = number(s.args[1]);
      else
        throw std::invalid_argument("unknown setting " + k +
                                    " (steer_radius, steer_speed, steer_samples, steer_power)");
      next();
    } else if (s.op == "set" && s.args[0] == "water") {  // a name of kWaters: reactive or paper
      DragModel water = app.settings.trial.sim.drag_model;
      if (!parse_drag_model(s.args[1], &water) ||
          std::find(std::begin(kWaters), std::end(kWaters), water) == std::end(kWaters))
        throw std::invalid_argument("unknown water " + s.args[1] + " (" + water_choices() + ")");
      app.settings.trial.sim.drag_model = water;
      next();
    } else if (s.op == "set" && s.args[0] == "train_recipe") {  // as the stage-2 recipe combo
      TrainRecipe recipe = TrainRecipe::Paths;
      if (!recipe_from_name(s.args[1], &recipe))
        throw std::invalid_argument("unknown recipe " + s.args[1] + " (" + recipe_choices() + ")");
      choose_train_recipe(app, recipe);
      next();
    } else if (s.op == "set" && s.args[0] == "run_dir") {  // the folder Continue reads
      std::snprintf(app.run_dir, sizeof app.run_dir, "%s", s.args[1].c_str());
      next();
    } else if (s.op == "set" && s.args[0] == "train_dir") {  // stage 2's
      std::snprintf(app.train_dir, sizeof app.train_dir, "%s", s.args[1].c_str());
      next();
    } else if (s.op == "set") {
      const int v = int(number(s.args[1]));
      const std::string& k = s.args[0];
      if (k == "population") app.settings.population = v;
      else if (k == "generations") app.settings.generations = v;
      else if (k == "steps") app.settings.trial.steps = v;
      else if (k == "seed") app.settings.seed = uint64_t(v);
      else if (k == "threads") app.threads = v;
      else if (k == "train_population") app.train_settings.population = v;
      else if (k == "train_generations") app.train_settings.generations = v;
      else if (k == "train_steps") app.train_settings.steps = v;
      else if (k == "tank_count") app.tank_count = v;
      else if (k == "hide_ui") app.hide_ui = v != 0;                                 // as the H key
      else if (k == "camera_yaw") app.camera.yaw = float(v) * 3.14159265f / 180.0f;  // degrees, as a drag
      else if (k == "camera_pitch")
        app.camera.pitch = std::clamp(float(v) * 3.14159265f / 180.0f, OrbitCamera::kMinPitch, OrbitCamera::kMaxPitch);
      else if (k == "ui_refresh_ms") app.ui_refresh_ms = std::max(v, 0);
      else if (k == "adaptive_resolution") adapt_resolution(app, v != 0);
      else if (k == "ui_check") app.ui_check = v != 0;  // every partial update against a whole drawing
      else if (k == "breed_on") app.breed_on = v != 0;  // the Evolution panel's "from the stage"
      else throw std::invalid_argument("unknown setting " + k);
      next();
    } else if (s.op == "say") {
      std::string text;
      for (const std::string& a : s.args) text += (text.empty() ? "" : " ") + a;
      std::printf("script: %s\n", text.c_str());
      next();
    } else if (s.op == "record") {
      const bool start = s.args[0] == "start" && s.args.size() >= 2 && (s.args.size() == 2 || s.args[2] == "ui");
      if (start) {
        if (start_recording(app, s.args[1], s.args.size() == 3)) next();
        else fail(s, "cannot record: " + app.message);
      } else if (s.args[0] == "stop" && s.args.size() == 1) {
        stop_recording(app);
        next();
      } else {
        throw std::invalid_argument("record takes: start FILE [ui], or stop");
      }
    } else if (s.op == "drop") {  // as if dropped on the window (gui_open.cpp)
      app.dropped.insert(app.dropped.end(), s.args.begin(), s.args.end());
      next();
    } else if (s.op == "screenshot") {
      pending_screenshot_ = s.args[0];
      next();
    }
  } catch (const std::invalid_argument& e) {
    fail(s, e.what());
  }
}

void Script::after_frame() {
  if (pending_screenshot_.empty()) return;
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 fb = io.DisplayFramebufferScale;
  save_png(pending_screenshot_, read_framebuffer(int(io.DisplaySize.x * fb.x), int(io.DisplaySize.y * fb.y)));
  std::printf("screenshot: %s\n", pending_screenshot_.c_str());
  pending_screenshot_.clear();
}

}  // namespace evo::gui
