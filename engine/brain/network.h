#pragma once
// The stage-2 network (Shim & Kim 2005, §7.1; docs/stage2.md): one hidden layer of bipolar
// sigmoid units that modulates a stage-1 creature's motor controllers once per controller
// cycle.
//
// N = the body's degrees of freedom (motors), H = hidden units (the paper uses N..2N).
// Inputs x, I = 2N + 8 of them:
//   x[0..2]       v, the centre of mass velocity in the torso's frame, in body lengths per s
//   x[3..5]       T - c, the target relative to the centre of mass in the torso's frame, in
//                 body lengths (scaling by body length makes one brain's numbers mean the same
//                 on a small and a big creature; speeds are ~0.2-2 BL/s, targets ~1-3 BL)
//   x[6..2N+6]    the network's previous outputs o (2N + 1), fed back
//   x[2N+7]       1, the bias
// Hidden  h_j = σ(Σ_i W1[j][i] x_i),               j < H
// Outputs o_k = σ(Σ_j W2[k][j] h_j + W2[k][H]),     k < 2N + 1
//   o[0..N-1]  amplitude scale per motor:  s = 1 + o, in (0, 2)
//   o[N..2N-1] phase warp per motor:       p = kMaxWarp · o (brain/warp.h)
//   o[2N]      cycle duration for all:     D = D0 · 1.5^o, clamped to [0.3, 1.2] s
// Layout "bend" (BrainLayout::Bend), a deviation from the paper: N more outputs,
//   o[2N+1..3N+1] bend per motor: b = o, added to the motor's target angular velocity as
//                 b · r · 2π/D (r the joint's range): a constant push that holds the joint
//                 bent towards one stop while the stroke goes on about it, the way a fish
//                 holds its body bent to turn. The paper's s and p can only reshape a stroke
//                 about the stage-1 centre; docs/training.md has what the bend output buys.
//   The bend outputs are fed back like the others (I = 3N + 8 inputs).
// Layout "preview" (BrainLayout::Preview), a further deviation: the bend layout plus 3 inputs
//   after T - c: P - c, a point kPreviewArcBl body lengths further along the path than T, in
//   the torso's frame and body lengths (I = 3N + 11). With T alone a brain sees a sharp corner
//   only once T has passed it, too late for a body that turns no tighter than 1 BL: 11 of
//   swift-follow's 16 heading failures on the course's generated paths came just after a
//   corner of 88-117 degrees (docs/training.md, Seeing the corner coming). Steering to a point
//   (brain/target_follower.h), P is that point.
// Layout "rudder" (BrainLayout::Rudder), a further deviation: the preview layout, but on a
//   rudder, a DOF whose stage-1 controller is flat (every point 0, so the gait never moves
//   it), the bend output sets the joint's angle instead of pushing its velocity: the motor
//   is driven towards b · r at (b · r - θ) / (D / kRudderLagCycles). With the push a flat
//   joint integrates the bend and a rudder sits at one stop or the other, a bang-bang steering
//   that weaves about a straight (docs/training.md, A rudder that holds its angle). Joints
//   the gait drives keep the push, which on swift was measured better than an angle.
// Every output's zero means "as stage 1" (s = 1, no warp, the creature's own period D0), so
// an all-zero chromosome swims exactly the stage-1 gait and training starts from it.
//
// Chromosome: W1 row by row (H × I, the bias weight last in each row), then W2 row by row
// (O × (H+1), the bias weight last). Length H·I + O(H+1); paper layout H(2N+8) + (2N+1)(H+1).
// The paper prints (H+1)(4N+9) = (H+1)((2N+8) + (2N+1)): it counts the output bias as a
// (H+1)-th hidden unit with its own input weights, which a constant unit does not use. Ours
// is shorter by exactly those 2N+8 unused weights (tests/brain/network_test.cpp).
#include <string>
#include <vector>

#include "brain/warp.h"
#include "genome/creature.h"

namespace evo {

inline constexpr int kMaxHiddenUnits = 128;
inline constexpr double kMaxBrainWeight = 1.0e3;  // |w|: beyond this a weight is garbage
inline constexpr double kPeriodRange = 1.5;       // D = D0 · 1.5^o
inline constexpr double kMinCyclePeriod = 0.3;    // s, Table 1
inline constexpr double kMaxCyclePeriod = 1.2;    // s, Table 1

// Bipolar sigmoid 2/(1+e^-x) - 1 (= tanh(x/2)), values in (-1, 1).
double bipolar_sigmoid(double x);

// Which outputs a brain has. The paper's is what every brain without a "layout" field has.
enum class BrainLayout { Paper = 0, Bend = 1, Preview = 2, Rudder = 3 };
inline constexpr BrainLayout kBrainLayouts[] = {BrainLayout::Paper, BrainLayout::Bend, BrainLayout::Preview,
                                                BrainLayout::Rudder};
const char* layout_name(BrainLayout l);  // "paper", "bend", "preview", "rudder"
// "" (absent) and "paper" are Paper; false for an unknown name.
bool layout_from_name(const std::string& name, BrainLayout* out);
// The names, for messages: "paper", "bend", "preview" or "rudder" (quoted).
std::string layout_choices();

inline constexpr double kPreviewArcBl = 2.0;  // layout preview: P's arc beyond T, body lengths
// Layout rudder: the servo's time constant is D / this, so a rudder reaches 86 % of a new
// angle within a quarter cycle and holds it for the rest.
inline constexpr double kRudderLagCycles = 8.0;

struct NetworkShape {
  int dof = 1;     // N
  int hidden = 1;  // H
  BrainLayout layout = BrainLayout::Paper;
  bool bends() const { return layout != BrainLayout::Paper; }
  bool previews() const { return layout == BrainLayout::Preview || layout == BrainLayout::Rudder; }
  bool holds_rudders() const { return layout == BrainLayout::Rudder; }
  int outputs() const { return 2 * dof + 1 + (bends() ? dof : 0); }
  int inputs() const { return outputs() + 7 + (previews() ? 3 : 0); }
  size_t weight_count() const;        // H·I + O(H+1); paper: H(2N+8) + (2N+1)(H+1)
  size_t paper_weight_count() const;  // (H+1)(4N+9)
};

class Network {
 public:
  // weights.size() must be shape.weight_count() (std::invalid_argument otherwise).
  Network(NetworkShape shape, std::vector<double> weights);
  const NetworkShape& shape() const { return shape_; }
  const std::vector<double>& weights() const { return weights_; }
  // in: shape.inputs() values; out: shape.outputs() values. Const and thread-safe: one
  // Network may serve many simulations at once.
  void evaluate(const double* in, double* out) const;

 private:
  NetworkShape shape_;
  std::vector<double> weights_;
};

// Fills the input vector x (layout above) from scaled velocity, scaled target, the scaled
// preview point (layout preview; null for the others) and the previous outputs.
void network_inputs(const double velocity_bl[3], const double target_bl[3], const double* preview_bl,
                    const std::vector<double>& previous_outputs, std::vector<double>& x);

// What a cycle runs with, decoded from the outputs.
struct CycleCommand {
  std::vector<double> scale;  // s per motor
  std::vector<double> warp;   // p per motor
  double period = 0.8;        // D, s
  std::vector<double> bend;   // b per motor (layout bend), empty in the paper's layout
};
// outputs.size() says the layout: 2N + 1 the paper's, 3N + 1 with bends.
CycleCommand decode_outputs(const std::vector<double>& outputs, int dof, double base_period);
// The stage-1 gait: s = 1, p = 0, D = D0.
CycleCommand neutral_command(int dof, double base_period);

// "" if the record fits a body with `dof` motors, else "FIELD: problem" (field relative to
// the record, e.g. "weights: 37 values, 3 motors and 4 hidden units need 60").
std::string validate_brain(const BrainRecord& record, int dof);
// Network of a record; throws InputError "SOURCE: brains[INDEX].FIELD: problem".
Network network_from_record(const BrainRecord& record, int dof, const std::string& source, int index);

}  // namespace evo
