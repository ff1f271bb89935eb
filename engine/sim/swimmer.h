#pragma once
// One creature in its own ODE world in still water: the changing state of a simulation, built
// from a shared read-only BodyPlan. A Swimmer is used by one thread at a time; separate
// Swimmers may step on separate threads at once.
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "sim/body_plan.h"
#include "sim/drag.h"

namespace evo {

enum class Stepper : uint8_t {
  Step,       // dWorldStep: direct (Dantzig LCP) solve; exact joints, deterministic
  QuickStep,  // dWorldQuickStep: iterative SOR; faster for big bodies, softer joints
};

enum class DragModel : uint8_t {
  Paper,      // F = -ρ (2RL sinθ + πR²)|v| v, always opposite v (Shim & Kim §5)
  CrossFlow,  // normal and axial parts dragged separately (drag.h): lets undulation thrust
  OpenEnds,   // cross-flow, but ends inside a neighbour meet no water; open ends rounded
};

// Every model, the default first: the order of drag_model_choices() and the --drag help.
inline constexpr DragModel kDragModels[] = {DragModel::CrossFlow, DragModel::OpenEnds, DragModel::Paper};

// Names used on the command line and in files: "crossflow", "open-ends", "paper".
const char* drag_model_name(DragModel m);
// The model called `name`; false (and *m unchanged) for an unknown name.
bool parse_drag_model(const std::string& name, DragModel* m);
// The names for an error message: "crossflow", "open-ends" or "paper".
std::string drag_model_choices();

struct SimConfig {
  // Fixed time step. 100 Hz resolves the fastest controller (D = 0.3 s, 6 pieces) with 5
  // steps a piece, keeps the explicit drag of the smallest capsule far inside its stability
  // limit (c |v| dt < 0.2 at 5 m/s), and makes the paper's 1000-2000 steps 10-20 s of
  // swimming. tests/sim checks halving it changes a swim by only a few per cent.
  double dt = 0.01;
  double water_density = kWaterDensity;
  // CrossFlow stays the default: the bundled creatures and brains were made with it. OpenEnds
  // (evoquarium evolve --drag open-ends) is the better physics for chains and breeds swimmers
  // three times faster in body lengths, but ten-link bodies that cost three times as much to
  // simulate; it becomes the default once stage 2 is retuned for it (notes on issue 4).
  DragModel drag_model = DragModel::CrossFlow;
  Stepper stepper = Stepper::Step;
  int quick_iterations = 20;
  // Capsules that are not parent and child (and do not already touch in the rest pose)
  // push each other apart, so limbs do not pass through each other in a render or a game.
  bool self_collision = true;
  // Fastest a motor may turn its joint, rad/s: the controllers' targets are clipped to it.
  // Like a muscle's maximum shortening speed it bounds how fast a stroke can be, and it is
  // set where dt resolves the stroke (0.15 rad a step). Without it evolution found strokes
  // of 25-30 rad/s that whipped the torso round at 24 rad/s, unresolved at dt = 0.01, and
  // lived on the integration error: that champion swam 0.74 m/s at dt = 0.01 and 0.57 at
  // dt = 0.000625. With the limit the champion of the same run swims 0.463 / 0.456 m/s
  // (tests/evolve TimeStep). Peak tail rotation of metre-long fish is near 10 rad/s.
  double max_joint_speed = 15.0;
  // Blow-up limits: beyond these the integration has failed (real swimmers are far slower).
  double max_speed = 50.0;          // m/s, any part
  double max_spin = 200.0;          // rad/s, any part
  double max_distance = 1.0e4;      // m from the origin
  double max_joint_separation = 0.5;// m: a joint's two anchors drifting apart means failure
};

struct PartState {
  glm::dvec3 position{0.0};   // centre of the capsule, world
  glm::dmat3 rotation{1.0};   // columns: the part's x, y, z axes, world
  glm::dvec3 velocity{0.0};
  glm::dvec3 angular_velocity{0.0};
};

class Swimmer {
 public:
  explicit Swimmer(const BodyPlan& plan, const SimConfig& config = {});
  ~Swimmer();
  Swimmer(const Swimmer&) = delete;
  Swimmer& operator=(const Swimmer&) = delete;

  const BodyPlan& plan() const { return plan_; }
  const SimConfig& config() const { return config_; }
  int part_count() const { return int(plan_.parts.size()); }
  int dof() const { return dof_; }

  // Motor target angular velocities, one per degree of freedom in part order (part 1's
  // DOFs, then part 2's, ...), rad/s, clipped to ±SimConfig::max_joint_speed. They hold
  // until set again.
  void set_motor_targets(const double* omega);

  // The paper's stage-1 drive: targets from each part's MotorProgram at the current time,
  // ω = mirror_sign · range · (2π/D) · U(t/D + phase). The 2π/D makes a full-amplitude
  // sinusoidal U sweep the joint through ± its range.
  void drive_controllers();

  // Applies drag (at mid-step velocities, see apply_drag), resolves self-contacts and
  // advances dt. Returns false once blown up (and
  // then does nothing more).
  bool step();

  double time() const { return time_; }
  int steps() const { return steps_; }
  bool blown_up() const { return blown_up_; }
  const std::string& blowup_reason() const { return blowup_reason_; }

  PartState part(int i) const;
  glm::dvec3 centre_of_mass() const;
  glm::dvec3 centre_of_mass_velocity() const;
  double total_mass() const { return total_mass_; }
  // Joint angles (rad), one per degree of freedom, in the order of set_motor_targets.
  std::vector<double> joint_angles() const;

  // Kicks for tests: set a part's velocities directly.
  void set_part_velocity(int i, const glm::dvec3& v, const glm::dvec3& w);
  void add_part_force(int i, const glm::dvec3& f);

 private:
  struct Ode;
  void apply_drag(bool restart);
  void collide();
  void check_blowup();

  BodyPlan plan_;
  SimConfig config_;
  std::unique_ptr<Ode> ode_;
  std::vector<double> masses_;
  std::vector<CapsuleShape> shapes_;  // per part, with its open ends for the drag model
  std::vector<glm::dvec3> inertia_;  // principal moments (local x, y, z) per part
  // Each part's velocities at the start of the previous step (world), for the mid-step drag.
  std::vector<glm::dvec3> last_velocity_, last_spin_;
  std::vector<std::pair<int, int>> contact_pairs_;
  std::vector<double> targets_;  // drive_controllers' scratch, one per DOF (no allocation per step)
  double total_mass_ = 0.0;
  int dof_ = 0;
  double time_ = 0.0;
  int steps_ = 0;
  bool blown_up_ = false;
  bool external_change_ = false;
  std::string blowup_reason_;
};

// Distance between segments [p0,p1] and [q0,q1]; closest points returned through a and b.
double segment_distance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                        const glm::dvec3& q1, glm::dvec3* a, glm::dvec3* b);

}  // namespace evo
