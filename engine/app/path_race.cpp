#include "app/path_race.h"

#include <algorithm>
#include <cmath>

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
  double offset_bl = 0.0;
  FollowCourse course;
  std::optional<Network> brain;
  std::unique_ptr<PathFollower> follower;
  std::vector<SceneCapsule> lane_marks;  // its path, drawn thin (none for the path itself)
  double finish = -1.0;
  bool blew_up = false;
  bool done() const { return blew_up || finish >= 0.0; }
};

PathRace::PathRace(const BodyPlan& plan, const Path& path, std::vector<RaceEntrant> entrants,
                   const FollowParams& params, double spacing_bl)
    : params_(params) {
  const CreatureProbe probe = probe_creature(plan, params.sim);
  const FollowCourse base = make_course(plan, probe, path);
  // As `evoquarium follow`: three times what the gait needs, within reason.
  limit_ = std::clamp(3.0 * path.length() / std::max(probe.speed, 0.05), 10.0, 600.0);
  const glm::dvec3 side = sideways(path);
  for (size_t i = 0; i < entrants.size(); ++i) {
    auto r = std::make_unique<Runner>();
    r->label = entrants[i].label;
    r->brain = std::move(entrants[i].brain);
    r->colour = creature_colour(i + 1);
    const int slot = lane_slot(int(i));
    r->offset_bl = slot * spacing_bl;
    std::vector<glm::dvec3> pts = path.points;
    for (glm::dvec3& p : pts) p += side * (r->offset_bl * base.body_length);
    Path lane = slot == 0 ? path : make_path(pts, "race lane", path.name);
    r->course = course_on_path(base, lane);
    if (slot != 0) {
      const int stride = std::max(1, int(lane.points.size()) / kLaneSegments);
      for (size_t k = 0; k + 1 < lane.points.size(); k += size_t(stride)) {
        const size_t e = std::min(k + size_t(stride), lane.points.size() - 1);
        r->lane_marks.push_back(
            segment_capsule(glm::vec3(lane.points[k]), glm::vec3(lane.points[e]), 0.6f * kPathRadius, r->colour, 0.6f));
      }
    }
    lanes_.push_back(std::move(r));
  }
  start_heat();
}

PathRace::~PathRace() = default;

void PathRace::start_heat() {
  time_ = 0.0;
  for (auto& r : lanes_) {
    r->follower = std::make_unique<PathFollower>(r->course, r->brain ? &*r->brain : nullptr, params_);
    r->finish = -1.0;
    r->blew_up = false;
  }
}

int PathRace::advance(double seconds, int max_steps) {
  const double dt = params_.sim.dt;
  clock_.add(seconds);
  while (clock_.take(dt, max_steps)) {
    time_ += dt;
    bool all_done = true;
    for (auto& r : lanes_) {
      if (r->done()) continue;
      if (!r->follower->step()) r->blew_up = true;
      else if (r->follower->reached_end()) r->finish = time_;
      all_done = all_done && r->done();
    }
    if (all_done || time_ >= limit_) {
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
  f.limit_seconds = limit_;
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
