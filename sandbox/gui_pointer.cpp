// Two behaviours of the Stages panel that simulate on their own threads (app/sim_thread.h):
// follow the pointer (the creature on stage chases where the pointer touches the water) and
// the race (every brain of the creature on stage, and of the creatures with brains opened
// before it, follows the path, each in its own lane).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "app/pointer_pick.h"
#include "brain/target_follower.h"
#include "brain/train_files.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"
#include "gui_app.h"

namespace evo::gui {

namespace {

// Joining a worker can take as long as its probe swim: the render loop hands it to a job.
template <class T>
void retire(std::shared_ptr<T>& sim) {
  if (!sim) return;
  start_job([old = std::move(sim)]() mutable {
    old.reset();
    return 0;
  });
  sim.reset();
}

// Appends `part` to `scene`, renumbering its creatures after those already there.
void append_part(RenderScene& scene, const RenderScene& part) {
  const int base = int(scene.creatures.size());
  for (SceneCapsule c : part.capsules) {
    if (c.creature >= 0) c.creature += base;
    scene.capsules.push_back(c);
  }
  scene.creatures.insert(scene.creatures.end(), part.creatures.begin(), part.creatures.end());
  if (part.has_target) {
    scene.has_target = true;
    scene.target = part.target;
  }
}

ImU32 colour_u32(const glm::vec3& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, alpha));
}

}  // namespace

bool can_follow_pointer(const App& app) { return app.has_creature && !app.creature.brains.empty(); }

std::string body_key(const Creature& c) {
  Creature b;
  b.genome = c.genome;
  b.physics = c.physics;
  b.drag = c.drag;
  return creature_to_json_text(b);
}

void remember_racer(App& app, const Creature& c) {
  if (c.brains.empty()) return;
  const std::string body = body_key(c);
  size_t at = app.racers.size();  // where it goes: in place of the same body, or last
  for (size_t i = 0; i < app.racers.size(); ++i)
    if (app.racers[i].body == body) at = i;
  auto taken = [&](const std::string& name) {
    for (size_t i = 0; i < app.racers.size(); ++i)
      if (i != at && app.racers[i].creature.name == name) return true;
    return false;
  };
  App::Racer r{c, body, true};
  for (int n = 2; taken(r.creature.name); ++n) r.creature.name = c.name + " (" + std::to_string(n) + ")";
  if (at < app.racers.size()) {
    r.races = app.racers[at].races;
    app.racers[at] = std::move(r);
  } else {
    app.racers.push_back(std::move(r));
  }
}

void add_trained_brains(const App& app, Creature& c) {
  if (!c.brains.empty()) return;
  const std::string mine = body_key(c);
  for (const App::Racer& r : app.racers)
    if (r.body == mine) {
      c.brains = r.creature.brains;
      c.name = r.creature.name;
      return;
    }
}

bool racer_on_stage(const App& app, const App::Racer& r) { return app.has_creature && r.body == app.stage_body; }

std::vector<const Creature*> other_racers(const App& app) {
  std::vector<const Creature*> others;
  for (const App::Racer& r : app.racers)
    if (r.races && !racer_on_stage(app, r)) others.push_back(&r.creature);
  return others;
}

bool can_race(const App& app) {
  return app.has_creature && (!app.creature.brains.empty() || !other_racers(app).empty()) &&
         current_path(app).has_value();
}

void leave_tank_modes(App& app) {
  app.follow_pointer = false;
  app.racing = false;
  stop_tank_sims(app);
}

bool start_pointer_mode(App& app) {
  if (!can_follow_pointer(app)) {
    app.say((app.has_creature ? app.creature_label : std::string("no creature on stage")) +
                " has no brain to follow the pointer with: train one (Stage 2) or open a creature with brains",
            true);
    return false;
  }
  app.follow_pointer = true;
  app.racing = false;
  app.follow_path = false;
  // Its brain for points if it has one (brain/target_follower.h), else the one chosen.
  if (const int target = find_brain(app.creature, kTargetBrainName); target >= 0) app.brain_index = target;
  if (app.brain_index < 0) app.brain_index = 0;
  restart_live(app);
  app.say("follow the pointer: click or hold on the water and " + app.creature_label + " swims there with brain \"" +
          app.creature.brains[size_t(app.brain_index)].name + "\"");
  return true;
}

bool start_race(App& app) {
  if (!can_race(app)) {
    app.say("a race needs a path and a creature with brains", true);
    return false;
  }
  app.racing = true;
  app.follow_pointer = false;
  app.follow_path = true;  // so a new or edited path restarts the race
  app.framed = false;      // the camera takes in every lane once
  restart_live(app);
  size_t brains = app.creature.brains.size();
  const std::vector<const Creature*> others = other_racers(app);
  for (const Creature* c : others) brains += c->brains.size();
  app.say("race: " + std::to_string(brains) + " brain(s) of " + std::to_string(others.size() + 1) +
          " creature(s) and the stage-1 gait of " + app.creature.name + " on path \"" + app.path_name +
          "\", side by side");
  return true;
}

void stop_tank_sims(App& app) {
  retire(app.pointer);
  retire(app.race);
  app.pointer_frame.reset();
  app.race_frame.reset();
}

void restart_tank_sim(App& app) {
  stop_tank_sims(app);
  // Another creature came on stage (or the path went): one without a brain cannot chase.
  if ((app.follow_pointer && !can_follow_pointer(app)) || (app.racing && !can_race(app))) {
    app.say(std::string(app.follow_pointer ? "follow the pointer" : "the race") + " needs a brain" +
            (app.racing ? " and a path" : "") + ": " + app.creature_label + " swims straight");
    leave_tank_modes(app);
    restart_live(app);
    return;
  }
  const BodyPlan plan = expand(app.creature.genome);
  FollowParams params;
  params.sim = creature_sim(app.creature);  // the water it was evolved in
  const uint64_t colour = app.creature_id;
  try {
    if (app.follow_pointer) {
      const int index = std::clamp(app.brain_index, 0, int(app.creature.brains.size()) - 1);
      const Network brain =
          network_from_record(app.creature.brains[size_t(index)], plan.dof(), app.creature.name, index);
      // It starts where the creature on stage was (the tank's middle when none swam yet).
      glm::dvec3 start(app.camera.target.x, app.path.height, app.camera.target.z);
      if (app.live) start = app.live->centre_of_mass();
      app.pointer = std::make_shared<SimThread<PointerSwim>>([plan, brain, colour, params, start] {
        leave_render_cpu();  // on the worker, as it starts
        return std::make_unique<PointerSwim>(plan, brain, colour, params, start);
      });
      app.pending_mode = "placing the creature for the pointer";
    } else if (app.racing) {
      const std::optional<Path> path = current_path(app);
      if (!path) return;
      // The one on stage first (the path itself is its lane), its gait as the baseline, then
      // the others, each on the path as it follows it (one in body lengths scaled to it).
      std::vector<RaceBody> bodies;
      auto add_body = [&](const Creature& c, const BodyPlan& body, Path lane, bool gait) {
        RaceBody b{body, std::move(lane), FollowParams{}, {}};
        b.params.sim = creature_sim(c);  // the water it was evolved in
        for (int i = 0; i < int(c.brains.size()); ++i)
          b.entrants.push_back({c.name + ": " + c.brains[size_t(i)].name,
                                network_from_record(c.brains[size_t(i)], body.dof(), c.name, i)});
        if (gait) b.entrants.push_back({c.name + ": no brain (stage-1 gait)", std::nullopt});
        bodies.push_back(std::move(b));
      };
      add_body(app.creature, plan, *path, true);
      for (const Creature* c : other_racers(app)) {
        const BodyPlan body = expand(c->genome);
        add_body(*c, body, scale_to_body(*path, body_length(body), app.path_name), false);
      }
      app.race = std::make_shared<SimThread<PathRace>>([bodies = std::move(bodies)] {
        leave_render_cpu();
        return std::make_unique<PathRace>(bodies);
      });
      app.pending_mode = "placing the racers on the path";
    }
  } catch (const InputError& e) {
    leave_tank_modes(app);
    app.say(e.what(), true);
  }
  app.live.reset();
}

double pointer_depth(const App& app) {
  if (app.pointer_frame) return app.pointer_frame->centre_of_mass.y;
  if (app.live) return app.live->centre_of_mass().y;
  return app.path.height;
}

void set_pointer_target(App& app, const glm::dvec3& target) {
  if (!app.pointer) return;
  app.pointer->post([target](PointerSwim& p) { p.set_target(target); });
}

bool pointer_mouse(App& app, bool over_ui) {
  if (!app.follow_pointer) return false;
  ImGuiIO& io = ImGui::GetIO();
  // Held or clicked on the water: the target follows the pointer while the button is down.
  if (!over_ui && ImGui::IsMouseDown(0)) {
    if (const std::optional<glm::vec3> hit = pointer_on_water(
            app.camera, io.MousePos.x, io.MousePos.y, io.DisplaySize.x, io.DisplaySize.y, float(pointer_depth(app))))
      set_pointer_target(app, glm::dvec3(*hit));
  }
  return true;
}

namespace {

// One tank mode's simulation thread, polled for a frame: its newest frame kept and drawn, its
// error ending every mode (false: the tank went back to the creature on stage).
template <class Model>
bool poll_tank_mode(App& app, RenderScene& scene, SimThread<Model>& sim,
                    std::shared_ptr<const typename Model::Frame>& frame, const char* doing) {
  sim.set_speed(app.sim_speed);
  if (auto f = sim.frame()) frame = f;
  if (const std::string problem = sim.error(); !problem.empty()) {
    app.say(std::string("cannot ").append(doing).append(": ").append(problem), true);
    leave_tank_modes(app);
    stop_tank_sims(app);
    restart_live(app);
    return false;
  }
  if (frame) {
    app.pending_mode.clear();
    append_part(scene, frame->scene);
  }
  return true;
}

}  // namespace

void fill_tank_modes(App& app, RenderScene& scene) {
  if (app.pointer && !poll_tank_mode(app, scene, *app.pointer, app.pointer_frame, "follow the pointer")) return;
  if (app.race) poll_tank_mode(app, scene, *app.race, app.race_frame, "race");
}

void frame_race(RenderScene& scene) {
  glm::vec3 mid(0.0f);
  for (const SceneCreature& c : scene.creatures) mid += c.centre_of_mass;
  mid /= float(scene.creatures.size());
  float radius = 0.0f;
  for (const SceneCreature& c : scene.creatures)
    radius = std::max(radius, glm::distance(c.centre_of_mass, mid) + c.extent);
  scene.camera.focus = mid;
  scene.camera.radius = radius;
}

void race_labels(const App& app) {
  if (!app.race_frame || app.hide_ui) return;
  const PathRace::Frame& f = *app.race_frame;
  ImGuiIO& io = ImGui::GetIO();
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  // Lanes side by side seen from the side put their labels on top of each other: a label that
  // would overlap one already drawn goes up above it.
  std::vector<ImVec4> placed;  // x0, y0, x1, y1
  for (const PathRace::Lane& l : f.lanes) {
    glm::vec2 px;
    if (!project_to_pixel(app.camera, glm::vec3(l.centre_of_mass), io.DisplaySize.x, io.DisplaySize.y, &px)) continue;
    char text[160];
    if (l.blew_up) std::snprintf(text, sizeof text, "%s: blew up", l.label.c_str());
    else if (l.finish_seconds >= 0.0)
      std::snprintf(text, sizeof text, "%s: done in %.1f s", l.label.c_str(), l.finish_seconds);
    else
      std::snprintf(text, sizeof text, "%s: %.0f%%, %.2f BL off", l.label.c_str(), 100.0 * l.progress, l.distance_bl);
    const ImVec2 size = ImGui::CalcTextSize(text);
    ImVec2 at(px.x - 0.5f * size.x, px.y - 46.0f);
    for (bool moved = true; moved;) {
      moved = false;
      for (const ImVec4& r : placed)
        if (at.x - 4 < r.z && at.x + size.x + 4 > r.x && at.y - 2 < r.w && at.y + size.y + 2 > r.y) {
          at.y = r.y - size.y - 3;
          moved = true;
        }
    }
    placed.emplace_back(at.x - 4, at.y - 2, at.x + size.x + 4, at.y + size.y + 2);
    draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                        IM_COL32(0, 20, 40, 140), 4.0f);
    draw->AddText(at, colour_u32(l.colour), text);
  }
}

void tank_modes_panel(App& app) {
  if (app.follow_pointer && app.pointer_frame) {
    const PointerSwim::Frame& f = *app.pointer_frame;
    ImGui::TextDisabled("%.2f BL from the target (click or hold on the water)", f.distance_bl);
    if (f.restarts > 0) ImGui::TextDisabled("started again %d time(s) after blowing up", f.restarts);
  }
  if (app.racing && app.race_frame) {
    const PathRace::Frame& f = *app.race_frame;
    ImGui::TextDisabled("heat %d: %.0f s of %.0f", f.heats + 1, f.seconds, f.limit_seconds);
    for (const PathRace::Lane& l : f.lanes) {
      const ImVec4 c(l.colour.x, l.colour.y, l.colour.z, 1.0f);
      if (l.blew_up) ImGui::TextColored(c, "%s: blew up", l.label.c_str());
      else if (l.finish_seconds >= 0.0) ImGui::TextColored(c, "%s: done in %.1f s", l.label.c_str(), l.finish_seconds);
      else
        ImGui::TextColored(c, "%s: %.0f%%, %.2f BL off its lane", l.label.c_str(), 100.0 * l.progress, l.distance_bl);
    }
  }
  if (!app.pending_mode.empty() && (app.follow_pointer || app.racing))
    ImGui::TextDisabled("%s...", app.pending_mode.c_str());
}

}  // namespace evo::gui
