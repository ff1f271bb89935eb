// The generation in the tank: the best of the generation shown swimming together in lanes
// (app/tank_generation.h steps them on a thread of its own), their tooltips, and a click
// that selects one as its Population row does.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gui_app.h"
#include "scene/picking.h"

namespace evo::gui {

namespace {

// The rows to swim, in rank order: the best tank_count, and the one on stage in the last
// lane if it is not among them (so the selection is always in the tank).
std::vector<const PopulationRow*> tank_rows(const App& app) {
  std::vector<const PopulationRow*> by_rank;
  for (const PopulationRow& r : app.rows) by_rank.push_back(&r);
  std::sort(by_rank.begin(), by_rank.end(),
            [](const PopulationRow* a, const PopulationRow* b) { return a->rank < b->rank; });
  const size_t n = size_t(std::clamp(app.tank_count, 1, std::max(1, int(by_rank.size()))));
  if (by_rank.size() > n) {
    const auto selected =
        std::find_if(by_rank.begin(), by_rank.end(), [&](const PopulationRow* r) { return r->id == app.creature_id; });
    if (selected != by_rank.end() && selected - by_rank.begin() >= long(n)) by_rank[n - 1] = *selected;
    by_rank.resize(n);
  }
  return by_rank;
}

void hand_entrants(App& app) {
  const std::vector<const PopulationRow*> rows = tank_rows(app);
  std::vector<uint64_t> ids;
  for (const PopulationRow* r : rows) ids.push_back(r->id);
  if (ids == app.tank_ids) return;
  app.tank_ids = ids;
  std::vector<TankEntrant> entrants;
  for (const PopulationRow* r : rows) {
    const Creature c = snapshot_creature(*app.snapshot, r->slot, "");
    TankEntrant e;
    e.id = r->id;
    e.rank = r->rank;
    e.fitness = r->fitness;
    e.genome = c.genome;
    e.sim = creature_sim(c);
    entrants.push_back(std::move(e));
  }
  if (!app.tank) {
    // Its thread yields to the render loop as evolution does (gui_app.h).
    start_in_background([&] { app.tank = std::make_unique<TankGeneration>(); }, kEvolutionNice);
  }
  app.tank->replace(std::move(entrants));
}

// The member on stage in the frame, or -1.
int selected_member(const App& app) {
  if (!app.tank_frame) return -1;
  for (size_t i = 0; i < app.tank_frame->members.size(); ++i)
    if (app.tank_frame->members[i].id == app.creature_id) return int(i);
  return -1;
}

}  // namespace

bool tank_shows_generation(const App& app) {
  const bool training =
      app.training && (app.training->status() == RunStatus::Running || app.training->status() == RunStatus::Paused);
  return app.snapshot && !app.rows.empty() && app.has_creature && app.creature_id != 0 && !app.follow_path &&
         !training && app.tank_count > 0;
}

int tank_member_of_rank(const App& app, int rank) {
  if (!app.tank_frame) return -1;
  for (size_t i = 0; i < app.tank_frame->members.size(); ++i)
    if (app.tank_frame->members[i].rank == rank) return int(i);
  return -1;
}

void update_tank_generation(App& app, float dt) {
  hand_entrants(app);
  app.tank->advance(double(dt) * std::max(app.sim_speed, 0.0f));
  app.tank_frame = app.tank->frame();
  RenderScene& s = app.scene;
  const bool entering = !app.tank_shown;
  app.tank_shown = true;
  if (entering) app.follow_camera = false;                         // the group first; F follows the one on stage
  if (!app.tank_frame || app.tank_frame->members.empty()) return;  // the first set being built
  const TankFrame& f = *app.tank_frame;
  const int first = int(s.creatures.size());
  for (SceneCapsule c : f.capsules) {
    c.creature += first;
    s.capsules.push_back(c);
  }
  s.creatures.insert(s.creatures.end(), f.creatures.begin(), f.creatures.end());
  const int selected = selected_member(app);
  if (selected >= 0) s.creatures[size_t(first + selected)].selected = true;

  const TankLayout& layout = f.layout;
  if (app.follow_camera && selected >= 0) {
    const SceneCreature& c = s.creatures[size_t(first + selected)];
    s.camera.focus = c.centre_of_mass;
    s.camera.radius = c.extent;
    // Turned on just now: close in on it, as the single creature is framed.
    if (!app.tank_following) app.camera.frame(c.centre_of_mass, std::max(2.2f * c.extent, 2.2f));
    app.camera.follow(c.centre_of_mass, dt);
  } else {
    s.camera.focus = layout.middle;
    s.camera.radius = layout.radius;
    // Framed on entering, when F is turned off, and when the group's size changes a lot.
    const bool resized = std::fabs(layout.radius - app.tank_framed_radius) > 0.25f * app.tank_framed_radius;
    if (entering || app.tank_following || resized) {
      // The lanes lie flat: seen from their side (+x, the way they swim, to the right) and
      // from above (43 degrees down), the whole group fills the view at 0.38 of its radius (a
      // distance of 1.26 radii at 50 degrees of view).
      if (app.tank_framed_radius <= 0.0f) {  // the first view of the group
        app.camera.yaw = 0.0f;
        app.camera.pitch = std::max(app.camera.pitch, 0.75f);
      }
      app.camera.frame(layout.middle, 0.38f * layout.radius);
      app.tank_framed_radius = layout.radius;
    }
    app.camera.follow(layout.middle, dt);
  }
  app.tank_following = app.follow_camera && selected >= 0;
}

void tank_generation_pointer(App& app, const Ray& ray, bool over_ui) {
  ImGuiIO& io = ImGui::GetIO();
  static bool pressed_on_water = false;
  if (ImGui::IsMouseClicked(0)) pressed_on_water = !over_ui;
  app.tank_hovered = -1;
  if (!app.tank_frame || over_ui || ImGui::IsMouseDragging(0) || ImGui::IsMouseDragging(1)) return;
  // The scene as drawn last frame: its creatures are the frame's members, in order.
  const int hit = pick_creature(ray, app.scene);
  if (hit < 0 || hit >= int(app.tank_frame->members.size())) return;
  app.tank_hovered = hit;
  const TankMember& m = app.tank_frame->members[size_t(hit)];
  const int row = find_row(app.rows, m.id);
  char speed[32] = "BL/s: measuring";
  if (std::optional<SwimReport> r = app.speed_meter->get(m.id))
    std::snprintf(speed, sizeof speed, "%.2f BL/s", r->speed_bl_per_s);
  ImGui::SetTooltip("rank %d of generation %d\nfitness %.3f\n%s%s", m.rank + 1,
                    app.snapshot ? app.snapshot->generation : 0, m.fitness, speed,
                    m.id == app.creature_id ? "\non stage" : "\nclick: on stage");
  // A click is a press and release on the water without a drag (a drag orbits).
  const float threshold = io.MouseDragThreshold;
  if (ImGui::IsMouseReleased(0) && pressed_on_water && row >= 0 &&
      io.MouseDragMaxDistanceSqr[0] < threshold * threshold) {
    pressed_on_water = false;
    select_population_row(app, app.rows[size_t(row)]);
  }
}

}  // namespace evo::gui
