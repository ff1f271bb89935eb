#include "app/tank_generation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "app/step_clock.h"
#include "genome/expand.h"
#include "scene/fill.h"
#include "sim/ode_context.h"
#include "sim/swimmer.h"

namespace evo {

namespace {
// The bounding sphere measured at rest, widened for the bends of a stroke.
constexpr float kExtentMargin = 1.15f;
constexpr double kTickSeconds = 1.0 / 60.0;  // how often the thread steps and publishes
}  // namespace

struct TankSwimmers::Member {
  uint64_t id = 0;
  int rank = 0;
  double fitness = 0.0;
  int lane = 0;
  BodyPlan plan;
  SimConfig sim;
  CreatureLook look;
  float extent = 0.0f;
  std::unique_ptr<Swimmer> swimmer;
  glm::dmat3 turn{1.0};
  glm::dvec3 shift{0.0};  // display position = turn * simulated position + shift
  StepClock clock;
  int restarts = 0;

  glm::dvec3 shown_centre() const { return turn * swimmer->centre_of_mass() + shift; }
  bool step() {
    swimmer->drive_controllers();
    return swimmer->step();
  }
};

TankSwimmers::TankSwimmers(double warmup_seconds) : warmup_seconds_(warmup_seconds) {}
TankSwimmers::~TankSwimmers() = default;
TankSwimmers::TankSwimmers(TankSwimmers&&) noexcept = default;
TankSwimmers& TankSwimmers::operator=(TankSwimmers&&) noexcept = default;

size_t TankSwimmers::size() const { return members_.size(); }

void TankSwimmers::replace(const std::vector<TankEntrant>& entrants) {
  std::unordered_map<uint64_t, std::unique_ptr<Member>> old;
  std::vector<glm::vec3> old_centres = layout_.centres;
  for (std::unique_ptr<Member>& m : members_) old[m->id] = std::move(m);
  members_.clear();
  std::vector<bool> kept;
  for (const TankEntrant& e : entrants) {
    if (auto it = old.find(e.id); it != old.end() && it->second) {
      std::unique_ptr<Member> m = std::move(it->second);
      m->rank = e.rank;
      m->fitness = e.fitness;
      members_.push_back(std::move(m));
      kept.push_back(true);
      continue;
    }
    auto m = std::make_unique<Member>();
    m->id = e.id;
    m->rank = e.rank;
    m->fitness = e.fitness;
    m->plan = expand(e.genome);
    m->sim = e.sim;
    m->look = look_for(m->plan, e.id);
    {
      RenderScene rest;
      add_body_plan(rest, m->plan, m->look);
      m->extent = kExtentMargin * (rest.creatures.empty() ? 0.1f : rest.creatures.front().extent);
    }
    // The warm-up: which way does it swim?
    m->swimmer = std::make_unique<Swimmer>(m->plan, m->sim);
    const glm::dvec3 start = m->swimmer->centre_of_mass();
    const int steps = int(std::lround(warmup_seconds_ / m->sim.dt));
    bool alive = true;
    for (int i = 0; i < steps && alive; ++i) alive = m->step();
    if (alive) {
      const glm::dvec3 d = m->swimmer->centre_of_mass() - start;
      if (std::hypot(d.x, d.z) > 1e-6) m->look.yaw = float(std::atan2(d.z, d.x));
    } else {
      m->swimmer = std::make_unique<Swimmer>(m->plan, m->sim);
      ++m->restarts;
    }
    m->turn = yaw_rotation(m->look.yaw);
    members_.push_back(std::move(m));
    kept.push_back(false);
  }
  // Lanes: a kept creature keeps its place within its lane; a new one starts at its lane's back.
  std::vector<float> extents;
  for (const auto& m : members_) extents.push_back(m->extent);
  layout_ = lay_out_tank(extents);
  for (size_t i = 0; i < members_.size(); ++i) {
    Member& m = *members_[i];
    const glm::dvec3 centre(layout_.centres[i]);
    if (kept[i] && m.lane < int(old_centres.size())) {
      m.shift += centre - glm::dvec3(old_centres[size_t(m.lane)]);
      m.shift += glm::dvec3(wrap_into_lane(glm::vec3(m.shown_centre() - centre), layout_, i));
    } else {
      const glm::dvec3 com = m.turn * m.swimmer->centre_of_mass();
      m.shift = centre + glm::dvec3(-double(lane_reach(layout_, i).x), 0.0, 0.0) - com;
    }
    m.lane = int(i);
  }
}

void TankSwimmers::advance(double seconds, int max_steps) {
  for (const std::unique_ptr<Member>& mp : members_) {
    Member& m = *mp;
    const double dt = m.sim.dt;
    m.clock.add(seconds);
    while (m.clock.take(dt, max_steps)) {
      if (!m.step()) {
        // Blown up: from rest again, at the back of its lane.
        m.swimmer = std::make_unique<Swimmer>(m.plan, m.sim);
        ++m.restarts;
        const glm::dvec3 centre(layout_.centres[size_t(m.lane)]);
        m.shift = centre + glm::dvec3(-double(lane_reach(layout_, size_t(m.lane)).x), 0.0, 0.0) -
                  m.turn * m.swimmer->centre_of_mass();
        m.clock.reset();
        break;
      }
    }
    m.clock.finish(dt, max_steps);
    const glm::vec3 from_centre(m.shown_centre() - glm::dvec3(layout_.centres[size_t(m.lane)]));
    m.shift += glm::dvec3(wrap_into_lane(from_centre, layout_, size_t(m.lane)));
  }
}

void TankSwimmers::fill(TankFrame* frame) const {
  RenderScene scene;
  frame->members.clear();
  for (const std::unique_ptr<Member>& mp : members_) {
    const Member& m = *mp;
    CreatureLook look = m.look;
    look.offset = glm::vec3(m.shift);
    add_swimmer(scene, *m.swimmer, look);
    TankMember t;
    t.id = m.id;
    t.rank = m.rank;
    t.fitness = m.fitness;
    t.lane = m.lane;
    t.sim_time = m.swimmer->time();
    t.restarts = m.restarts;
    frame->members.push_back(t);
  }
  frame->capsules = std::move(scene.capsules);
  frame->creatures = std::move(scene.creatures);
  frame->layout = layout_;
}

TankGeneration::TankGeneration() : thread_([this] { worker(); }) {}

TankGeneration::~TankGeneration() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void TankGeneration::replace(std::vector<TankEntrant> entrants) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    incoming_ = std::move(entrants);
  }
  wake_.notify_all();
}

void TankGeneration::advance(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  owed_ = std::min(owed_ + std::max(seconds, 0.0), 0.1);
}

std::shared_ptr<const TankFrame> TankGeneration::frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frame_;
}

void TankGeneration::worker() {
  ensure_ode_thread();
  using clock = std::chrono::steady_clock;
  TankSwimmers swimmers;
  auto next = clock::now();
  for (;;) {
    std::optional<std::vector<TankEntrant>> entrants;
    double seconds = 0.0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      next += std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(kTickSeconds));
      // Behind by more than a tick (a slow build, a busy machine): tick from now on.
      if (next < clock::now()) next = clock::now();
      const auto woken = [&] { return quit_ || incoming_.has_value(); };
      // With nobody swimming there is nothing to tick for: sleep until told.
      if (swimmers.size() == 0) wake_.wait(lock, woken);
      else wake_.wait_until(lock, next, woken);
      if (quit_) return;
      entrants.swap(incoming_);
      seconds = owed_;
      owed_ = 0.0;
    }
    if (entrants) {
      swimmers.replace(*entrants);
      seconds = 0.0;  // the newcomers start from their warm-up
    }
    swimmers.advance(seconds);
    auto frame = std::make_shared<TankFrame>();
    swimmers.fill(frame.get());
    std::lock_guard<std::mutex> lock(mutex_);
    frame_ = std::move(frame);
  }
}

}  // namespace evo
