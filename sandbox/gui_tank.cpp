// The tank: the creature on stage swimming live, the camera that follows it, and the mouse on
// the water (orbit, zoom, path sketching).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "brain/network.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "gui_app.h"
#include "scene/tank_decor.h"

namespace evo::gui {

std::optional<Path> current_path(const App& app) {
  const std::vector<glm::vec3>& pts = app.path.points();
  if (pts.size() < 2) return std::nullopt;
  std::vector<glm::dvec3> d;
  for (const glm::vec3& p : pts) d.emplace_back(p);
  try {
    Path path = make_path(d, "sketch", app.path_name);
    path.units = app.path_units;
    path.unit_m = app.path_unit_m;
    return path;
  } catch (const InputError&) {
    return std::nullopt;  // e.g. every point on top of each other
  }
}

void restart_live(App& app) {
  if (!app.has_creature) return;
  if (app.follow_pointer || app.racing) {  // on their own threads (gui_pointer.cpp)
    app.pending_live = {};
    restart_tank_sim(app);
    return;
  }
  stop_tank_sims(app);
  const BodyPlan plan = expand(app.creature.genome);
  const uint64_t colour = app.creature_id;
  std::optional<Path> path = app.follow_path ? current_path(app) : std::nullopt;
  if (!path) {
    // Stage 1 is cheap to set up: build it here, at once.
    app.pending_live = {};
    app.live = std::make_shared<LiveCreature>(plan, colour, creature_sim(app.creature));
    return;
  }
  std::optional<Network> brain;
  if (app.brain_index >= 0 && app.brain_index < int(app.creature.brains.size())) {
    try {
      brain = network_from_record(app.creature.brains[size_t(app.brain_index)], plan.dof(), app.creature.name,
                                  app.brain_index);
    } catch (const InputError& e) {
      app.say(e.what(), true);
    }
  }
  // Following needs a probe swim of the body first: off the render thread.
  app.pending_live.what = "placing the creature on the path";
  FollowParams params;
  params.sim = creature_sim(app.creature);  // the water it was evolved in
  app.pending_live.future = start_job([plan, p = *path, brain, colour, params] {
    return std::make_shared<LiveCreature>(plan, p, brain, colour, params);
  });
}

// A path in body lengths takes the size of the body now on stage.
void fit_path_to_creature(App& app) {
  if (app.path_units != PathUnits::BodyLengths || !app.has_creature) return;
  const std::optional<Path> path = current_path(app);
  if (!path) return;
  try {
    const Path scaled = scale_to_body(*path, body_length(expand(app.creature.genome)), app.path_name);
    std::vector<glm::vec3> pts;
    for (const glm::dvec3& q : scaled.points) pts.emplace_back(q);
    app.path.set_points(pts);
    app.path_unit_m = scaled.unit_m;
  } catch (const InputError& e) {
    app.say(e.what(), true);
  }
}

void set_creature(App& app, const Creature& c, uint64_t id, const std::string& label) {
  const bool same_body = app.has_creature && id != 0 && id == app.creature_id;
  app.creature = c;
  app.stage_body = body_key(c);
  app.has_creature = true;
  app.creature_id = id;
  app.creature_label = label;
  app.stage_speed_key = id != 0 ? id : (uint64_t(1) << 63) | (std::hash<std::string>{}(app.stage_body) >> 1);
  if (app.brain_index >= int(c.brains.size())) app.brain_index = c.brains.empty() ? -1 : 0;
  if (!same_body) fit_path_to_creature(app);
  if (!same_body || !app.live) restart_live(app);
}

bool load_path_file(App& app, const std::string& file) {
  try {
    Path p = load_path(file);
    if (app.has_creature) p = scale_to_body(p, body_length(expand(app.creature.genome)), file);
    std::vector<glm::vec3> pts;
    for (const glm::dvec3& q : p.points) pts.emplace_back(q);
    app.path.set_points(pts);
    app.path_units = p.units;
    app.path_unit_m = p.unit_m;
    app.path_name = p.name.empty() ? std::filesystem::path(file).stem().stem().string() : p.name;
    app.say("path \"" + app.path_name + "\": " + std::to_string(pts.size()) + " points" +
            (p.units == PathUnits::BodyLengths ? ", in body lengths" : ""));
    if (app.follow_path) restart_live(app);
    return true;
  } catch (const InputError& e) {
    app.say(e.what(), true);
    return false;
  }
}

void open_creature_file(App& app, const std::string& file) {
  try {
    Creature c = load_creature(file);
    app.watch_best = false;
    if (!c.brains.empty()) {
      app.brain_index = 0;
      if (current_path(app)) app.follow_path = true;
    } else {
      app.brain_index = -1;
    }
    remember_racer(app, c);  // before it comes on stage: a race under way takes it in
    set_creature(app, c, 0, c.name);
    app.say("opened " + file);
  } catch (const InputError& e) {
    app.say(e.what(), true);
  }
}

void update_tank(App& app) {
  if (app.pending_live.ready()) {
    try {
      app.live = app.pending_live.future.get();
    } catch (const std::exception& e) {
      app.say(std::string("cannot follow the path: ") + e.what(), true);
    }
  }
  const double dt = tank_step(app);  // exactly 1 / fps while recording
  app.tank_clock += dt;
  // The generation swims in the tank instead of the one on stage (gui_tank_generation.cpp).
  const bool generation = tank_shows_generation(app);
  if (app.live && !generation) app.live->advance(dt, app.sim_speed);

  RenderScene& s = app.scene;
  s.capsules.clear();
  s.creatures.clear();
  s.path = {};
  s.has_target = false;
  s.time = float(app.tank_clock);
  if (generation) {
    update_tank_generation(app, float(dt));
  } else {
    if (app.tank_shown) {  // back to the one on stage: the camera follows it again
      app.tank_shown = false;
      app.tank_frame.reset();
      app.tank_ids.clear();
      app.tank_framed_radius = 0.0f;
      if (app.tank) app.tank->replace({});
      app.follow_camera = true;
      app.framed = false;
    }
    if (app.live) app.live->fill(s, true);
    fill_tank_modes(app, s);
    race_labels(app);
  }
  // The path being edited (or shown for following) replaces the follower's own copy, which
  // is the same points once placed.
  const std::vector<glm::vec3>& pts = app.path.visible();
  if (!pts.empty() && (app.editing_path || !app.live || !app.live->following()) && !app.follow_pointer) {
    s.path.points = pts;
  }
  s.path.editing = app.editing_path;
  s.path.highlighted = app.path.dragged() >= 0 ? app.path.dragged() : app.path.hovered();

  // The sand stays a couple of metres below whatever is on show.
  float low = app.path.height;
  for (const SceneCapsule& c : s.capsules) low = std::min(low, c.centre.y - c.radius);
  for (const glm::vec3& p : s.path.points) low = std::min(low, p.y);
  const float wanted = low - 2.2f;
  s.floor_y += (wanted - s.floor_y) * float(1.0 - std::exp(-dt / 1.5));
  if (app.frame == 0) s.floor_y = wanted;

  {
    std::vector<glm::vec3> clear = s.path.points;
    for (const SceneCreature& c : s.creatures) clear.push_back(c.centre_of_mass);
    if (generation && app.tank_frame) {  // the lanes, end to end, stay clear of weed
      const TankLayout& t = app.tank_frame->layout;
      for (size_t i = 0; i < t.centres.size(); ++i)
        for (float x : {-0.5f, 0.0f, 0.5f}) clear.push_back(t.centres[i] + glm::vec3(x * t.lane_length(i), 0.0f, 0.0f));
    }
    append_decor(app.camera.target, s.floor_y, s.time, clear, DecorSettings{}, &s.capsules);
  }
  if (generation) return;  // update_tank_generation framed the camera
  if (!s.creatures.empty()) {
    s.camera.focus = s.creatures.front().centre_of_mass;
    s.camera.radius = s.creatures.front().extent;
  }
  if (app.racing && s.creatures.size() > 1) frame_race(s);  // every lane in view
  if (app.follow_camera && !s.creatures.empty() && !app.path.busy()) {
    // The first creature on show sets the framing: the body plus a few body lengths of water
    // around it, so its motion reads against the sand. Later ones keep the user's zoom.
    if (!app.framed) {
      // A race's hint already takes in every lane: a margin, not the water around one body.
      const float around = app.racing && s.creatures.size() > 1 ? 1.15f : 2.2f;
      app.camera.frame(s.camera.focus, std::max(around * s.camera.radius, 1.2f));
      app.framed = true;
    }
    app.camera.follow(s.camera.focus, float(dt));
  }
}

void handle_tank_mouse(App& app) {
  ImGuiIO& io = ImGui::GetIO();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  static bool orbiting = false;  // a drag that began on the water (not on a panel)
  const bool over_ui = io.WantCaptureMouse && !orbiting && !app.path.busy();

  if (!over_ui && io.MouseWheel != 0.0f) app.camera.zoom(io.MouseWheel);

  glm::vec3 hit;
  const Ray ray = app.camera.pixel_ray(io.MousePos.x, io.MousePos.y, w, h);
  const bool on_plane = intersect_plane_y(ray, app.path.height, &hit);

  if (app.editing_path) {
    if (on_plane) app.path.hover(hit);
    if (!over_ui && on_plane && (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1))) {
      const bool erase = ImGui::IsMouseClicked(1) || io.KeyCtrl;
      app.path.press(hit, erase);
    }
    if (app.path.busy() && ImGui::IsMouseDown(0) && on_plane) app.path.drag(hit);
    if (app.path.busy() && !ImGui::IsMouseDown(0)) {
      const bool was_sketch = app.path.sketching();
      app.path.release();
      if (was_sketch) {
        app.path_name = "sketch";
        app.path_units = PathUnits::Metres;  // drawn on the water, in metres
        app.path_unit_m = 1.0;
      }
      if (app.follow_path) restart_live(app);
    }
    // Editing uses the left button; the right button still orbits by dragging.
    if (!over_ui && ImGui::IsMouseDragging(1)) {
      app.camera.orbit(io.MouseDelta.x, io.MouseDelta.y, h);
      orbiting = true;
    }
  } else if (pointer_mouse(app, over_ui)) {
    // The left button moves the pointer's target; the right button still orbits by dragging.
    if (!over_ui && ImGui::IsMouseDragging(1)) {
      app.camera.orbit(io.MouseDelta.x, io.MouseDelta.y, h);
      orbiting = true;
    }
  } else {
    if (!over_ui && (ImGui::IsMouseDragging(0) || ImGui::IsMouseDragging(1))) {
      app.camera.orbit(io.MouseDelta.x, io.MouseDelta.y, h);
      orbiting = true;
    }
    if (app.tank_shown) tank_generation_pointer(app, ray, over_ui || orbiting);
  }
  if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1)) orbiting = false;
}

}  // namespace evo::gui
