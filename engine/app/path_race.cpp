#include "app/path_race.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "brain/torso.h"
#include "scene/decorations.h"
#include "scene/palette.h"

namespace evo {

namespace {

// Most segments a lane's path is drawn with: a long sketch has hundreds of points.
constexpr int kLaneSegments = 80;

// Horizontal and perpendicular to the path's first segment: its right, with +Y up (for a path
// along +Z, -X); +X when the path starts vertically.
glm::dvec3 sideways(const Path& path) {
  const glm::dvec3 d = path.direction(0);
  glm::dvec3 side = glm::cross(d, glm::dvec3(0.0, 1.0, 0.0));
  const double len = glm::length(side);
  return len > 1e-6 ? side / len : glm::dvec3(1.0, 0.0, 0.0);
}

}  // namespace

struct PathRace::Runner {
  std::string label;
  glm::vec3 colour{1.0f};
  int body = 0;
  double offset_bl = 0.0;
  FollowParams params;
  FollowCourse course;
  std::optional<Network> brain;
  std::unique_ptr<PathFollower> follower;
  std::vector<SceneCapsule> lane_marks;  // its path, drawn thin (none for the path itself)
  double finish = -1.0;
  bool blew_up = false;
  bool done() const { return blew_up || finish >= 0.0; }
};

PathRace::PathRace(std::vector<RaceBody> bodies, double spacing_bl) {
  size_t entrants = 0;
  for (const RaceBody& b : bodies) entrants += b.entrants.size();
  if (entrants == 0) throw std::invalid_argument("a race needs at least one entrant");
  dt_ = bodies.front().params.sim.dt;
  for (const RaceBody& b : bodies)
    if (b.params.sim.dt != dt_) throw std::invalid_argument("the racing bodies have different time steps");
  std::vector<FollowCourse> bases;
  double longest = 0.0;
  limit_ = 10.0;
  for (const RaceBody& b : bodies) {
    const CreatureProbe probe = probe_creature(b.plan, b.params.sim);
    // Moved to start where the first body's path does, so the lanes start side by side.
    std::vector<glm::dvec3> pts = b.path.points;
    const glm::dvec3 shift = bodies.front().path.points.front() - pts.front();
    for (glm::dvec3& p : pts) p += shift;
    Path moved = b.path;
    if (shift != glm::dvec3(0.0)) {
      moved = make_path(pts, "race lane", b.path.name);
      moved.units = b.path.units;
      moved.unit_m = b.path.unit_m;
    }
    bases.push_back(make_course(b.plan, probe, moved));
    longest = std::max(longest, bases.back().body_length);
    // As `evoquarium follow`: three times what the gait needs, within reason; the slowest
    // body's sets the heat's.
    limit_ = std::max(limit_, std::clamp(3.0 * moved.length() / std::max(probe.speed, 0.05), 10.0, 600.0));
  }
  const glm::dvec3 side = sideways(bases.front().path);
  int lane = 0;
  for (size_t k = 0; k < bodies.size(); ++k) {
    const FollowCourse& base = bases[k];
    for (RaceEntrant& e : bodies[k].entrants) {
      auto r = std::make_unique<Runner>();
      r->label = e.label;
      r->brain = std::move(e.brain);
      r->params = bodies[k].params;
      r->body = int(k);
      r->colour = creature_colour(size_t(lane) + 1);
      const int slot = lane_slot(lane);
      const double offset_m = slot * spacing_bl * longest;
      // Exact in the longest body's own lengths (the one-body race's 0, +2.5, -2.5, ...).
      r->offset_bl = base.body_length == longest ? slot * spacing_bl : offset_m / base.body_length;
      std::vector<glm::dvec3> pts = base.path.points;
      for (glm::dvec3& p : pts) p += side * offset_m;
      Path path = slot == 0 ? base.path : make_path(pts, "race lane", base.path.name);
      r->course = course_on_path(base, path);
      if (slot != 0 || k != 0) {
        const int stride = std::max(1, int(path.points.size()) / kLaneSegments);
        for (size_t i = 0; i + 1 < path.points.size(); i += size_t(stride)) {
          const size_t j = std::min(i + size_t(stride), path.points.size() - 1);
          r->lane_marks.push_back(segment_capsule(glm::vec3(path.points[i]), glm::vec3(path.points[j]),
                                                  0.6f * kPathRadius, r->colour, 0.6f));
        }
      }
      lanes_.push_back(std::move(r));
      ++lane;
    }
  }
  start_heat();
}

PathRace::PathRace(const BodyPlan& plan, const Path& path, std::vector<RaceEntrant> entrants,
                   const FollowParams& params, double spacing_bl)
    : PathRace(std::vector<RaceBody>{RaceBody{plan, path, params, std::move(entrants)}}, spacing_bl) {}

PathRace::~PathRace() = default;

void PathRace::start_heat() {
  time_ = 0.0;
  heat_limit_ = limit_;
  for (auto& r : lanes_) {
    r->follower = std::make_unique<PathFollower>(r->course, r->brain ? &*r->brain : nullptr, r->params);
    r->finish = -1.0;
    r->blew_up = false;
  }
}

int PathRace::advance(double seconds, int max_steps) {
  const double dt = dt_;
  clock_.add(seconds);
  while (clock_.take(dt, max_steps)) {
    time_ += dt;
    bool all_done = true;
    for (auto& r : lanes_) {
      if (r->done()) continue;
      if (!r->follower->step()) r->blew_up = true;
      else if (r->follower->reached_end()) {
        r->finish = time_;
        heat_limit_ = std::min(heat_limit_, kRaceCloseFactor * time_);
      }
      all_done = all_done && r->done();
    }
    if (all_done || time_ >= heat_limit_) {
      ++heats_;
      start_heat();
      break;
    }
  }
  return clock_.finish(dt, max_steps);
}

PathRace::Frame PathRace::frame() const {
  Frame f;
  f.seconds = time_;
  f.limit_seconds = heat_limit_;
  f.heats = heats_;
  for (const auto& r : lanes_) {
    CreatureLook look;
    look.base_colour = r->colour;
    look.torso_part = r->course.torso;
    add_swimmer(f.scene, r->follower->swimmer(), look);
    f.scene.capsules.insert(f.scene.capsules.end(), r->lane_marks.begin(), r->lane_marks.end());
    Lane l;
    l.label = r->label;
    l.colour = r->colour;
    l.centre_of_mass = r->follower->swimmer().centre_of_mass();
    l.body = r->body;
    l.offset_bl = r->offset_bl;
    l.progress = r->follower->progress();
    l.distance_bl = r->follower->closest().distance / r->course.body_length;
    l.finish_seconds = r->finish;
    l.blew_up = r->blew_up;
    f.lanes.push_back(l);
  }
  return f;
}

}  // namespace evo
