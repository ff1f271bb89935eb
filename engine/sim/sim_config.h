#pragma once
// What a simulation is run with: the physics generation, the water model, the stepper and the
// limits. Plain data, apart from the simulator class, so the file formats and the command line
// can name these options without depending on ODE (docs/physics.md).
#include <cstdint>
#include <string>

#include "sim/body_plan.h"

namespace evo {

// The generation of the physics a creature was bred under. A gait is tuned to the physics that
// bred it, so a creature file records its generation and every simulation of it uses that one:
// files shared before a change keep swimming exactly as they did (docs/physics.md, Generations).
enum class Physics : uint8_t {
  // Files without a "physics" field. Velocity servos with a torque cap (ODE motors), both
  // degrees of freedom of a reflected universal joint mirrored (so those pairs are not mirror
  // images), drag without the energy guard, reflected pairs never collide.
  Servo,
  // Muscles (sim/muscle.h): explicit joint torques with a force-velocity curve and a power
  // limit; reflected limbs move as mirror images; drag never adds energy; reflected pairs
  // collide beyond their shared joint.
  Muscle,
};

enum class Stepper : uint8_t {
  Step,       // dWorldStep: direct (Dantzig LCP) solve; exact joints, deterministic
  QuickStep,  // dWorldQuickStep: iterative SOR; faster for big bodies, softer joints
};

// The water. Each model's name, description and forces are its row of kWaterModels
// (sim/water.h), the one place that says what a water does.
enum class DragModel : uint8_t {
  Paper,      // Shim & Kim §5
  CrossFlow,  // servo era
  OpenEnds,   // servo era
  Water,      // muscle files before Reactive
  Reactive,   // the default
};

// The waters a new run may choose, the default first: the UI's list and --drag's choices.
inline constexpr DragModel kWaters[] = {DragModel::Reactive, DragModel::Paper};
// Waters kept only so that older files swim as they were bred: Water (muscle files before the
// wake's reaction), CrossFlow and OpenEnds (servo-era files). `swim --drag` still offers them.
inline constexpr DragModel kOlderWaters[] = {DragModel::Water, DragModel::CrossFlow, DragModel::OpenEnds};

// Names used on the command line and in files (WaterModel::name): "reactive", "water", "paper",
// "crossflow", "open-ends".
const char* drag_model_name(DragModel m);
// The model called `name` (any of them); false (and *m unchanged) for an unknown name.
bool parse_drag_model(const std::string& name, DragModel* m);
// The names of kWaters for an error message: "reactive" or "paper".
std::string water_choices();
// Every name parse_drag_model knows, for an error message about a file.
std::string drag_model_choices();
// What the water is (WaterModel::description), for --help and the UI.
const char* drag_model_description(DragModel m);

// "servo" or "muscle", as in creature files.
const char* physics_name(Physics p);
bool parse_physics(const std::string& name, Physics* p);

struct SimConfig {
  // Fixed time step. 100 Hz resolves the fastest controller (D = 0.3 s, 6 pieces) with 5 steps
  // a piece; tests/sim and tests/evolve check that finer steps change a swim by a few per cent.
  double dt = 0.01;
  double water_density = kWaterDensity;
  Physics physics = Physics::Muscle;
  DragModel drag_model = DragModel::Reactive;
  Stepper stepper = Stepper::Step;
  int quick_iterations = 20;
  // Capsules that are not parent and child push each other apart, so limbs do not pass
  // through each other in a render or a game.
  bool self_collision = true;
  // Fastest a joint may turn, rad/s. Servo physics clips its motor targets to it; muscles use
  // it as their unloaded shortening speed (the force-velocity curve reaches zero there). It is
  // set where dt resolves a stroke (0.15 rad a step): docs/physics.md, Joint speed.
  double max_joint_speed = 15.0;
  // Blow-up limits: beyond these the integration has failed (real swimmers are far slower).
  double max_speed = 50.0;            // m/s, any part
  double max_spin = 200.0;            // rad/s, any part
  double max_distance = 1.0e4;        // m from the origin
  double max_joint_separation = 0.5;  // m: a joint's two anchors drifting apart means failure
};

}  // namespace evo
