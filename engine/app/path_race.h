#pragma once
// Several brains, of one body or of several, following the same path side by side, for the
// sandbox's race (Stages panel): each entrant swims its own lane, a copy of its body's path
// moved sideways (a translation, so every lane of a body has the same shape and length; a
// parallel curve would be shorter inside a turn), so a user compares brains by eye. Run by a
// SimThread off the render thread.
//
// Each body brings the path as it follows it (a path in body lengths scaled to it, so bodies
// of other sizes race paths of other sizes); every body's path is moved to start where the
// first body's does, so the lanes start side by side. Lanes are spaced in body lengths of the
// longest body, so a big body never swims into its neighbour's lane.
//
// A heat ends when every lane has reached its path's end or blown up, or at the time limit
// (three times what the stage-1 gait needs for the path's length, as `evoquarium follow`
// runs), which the first lane home brings forward to kRaceCloseFactor times its own time: a
// slow racer (the darter, 506 s on the hairpin) no longer holds every heat for minutes after
// the race is decided. Then all start again together. A lane that is done waits where it
// stopped.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "app/step_clock.h"
#include "brain/follow.h"
#include "brain/network.h"
#include "brain/path.h"
#include "scene/fill.h"
#include "scene/scene.h"

namespace evo {

inline constexpr double kRaceCloseFactor = 1.5;  // the heat closes at this times the winner's time

struct RaceEntrant {
  std::string label;             // e.g. the brain's name
  std::optional<Network> brain;  // nullopt: the stage-1 gait unmodulated
};

// One body in the race and the brains it races with, each in a lane of its own.
struct RaceBody {
  BodyPlan plan;
  Path path;            // the path as this body follows it
  FollowParams params;  // its physics and water; every body's time step must be the same
  std::vector<RaceEntrant> entrants;
};

class PathRace {
 public:
  struct Lane {
    std::string label;
    glm::vec3 colour{1.0f};
    glm::dvec3 centre_of_mass{0.0};
    int body = 0;                  // which RaceBody it is, in the order given
    double offset_bl = 0.0;        // sideways from the path, in its own body lengths
    double progress = 0.0;         // share of the path done, 0-1
    double distance_bl = 0.0;      // from its lane's path now
    double finish_seconds = -1.0;  // when it reached the end (-1: not yet)
    bool blew_up = false;
  };
  struct Frame {
    RenderScene scene;  // the lanes' creatures and their lanes' paths (thin, in their colours)
    std::vector<Lane> lanes;
    double seconds = 0.0;        // into the heat
    double limit_seconds = 0.0;  // the heat's time limit (brought forward once a lane is home)
    int heats = 0;               // heats finished
  };

  // Probes each body once (a few thousand steps each: make it off the render thread). The
  // entrants take the lanes in order, body after body: lane 0 is the first body's path itself,
  // then alternately to its right and left, `spacing_bl` body lengths of the longest body
  // apart. Throws std::invalid_argument for no entrant or bodies with different time steps.
  explicit PathRace(std::vector<RaceBody> bodies, double spacing_bl = 2.5);
  // One body's brains.
  PathRace(const BodyPlan& plan, const Path& path, std::vector<RaceEntrant> entrants, const FollowParams& params,
           double spacing_bl = 2.5);
  ~PathRace();
  PathRace(const PathRace&) = delete;
  PathRace& operator=(const PathRace&) = delete;

  int advance(double seconds, int max_steps = 40);
  Frame frame() const;
  int lanes() const { return int(lanes_.size()); }
  int heats() const { return heats_; }

  // Sideways offset of lane i in units of the spacing: 0, +1, -1, +2, -2, ...
  static int lane_slot(int i) { return i % 2 == 1 ? (i + 1) / 2 : -(i / 2); }

 private:
  struct Runner;
  void start_heat();

  double dt_ = 0.01;
  double limit_ = 60.0;       // every heat's, from the paths and the bodies' speeds
  double heat_limit_ = 60.0;  // this heat's: limit_, or kRaceCloseFactor x the winner's time
  double time_ = 0.0;
  StepClock clock_;
  int heats_ = 0;
  std::vector<std::unique_ptr<Runner>> lanes_;
};

}  // namespace evo
