#pragma once
// One creature in its own ODE world in still water: the changing state of a simulation, built
// from a BodyPlan (the Swimmer keeps its own copy, so the plan may go away). A Swimmer is used
// by one thread at a time; separate Swimmers may step on separate threads at once.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "sim/body_plan.h"
#include "sim/drag.h"
#include "sim/muscle.h"
#include "sim/segment.h"
#include "sim/sim_config.h"

namespace evo {

struct PartState {
  glm::dvec3 position{0.0};  // centre of the capsule, world
  glm::dmat3 rotation{1.0};  // columns: the part's x, y, z axes, world
  glm::dvec3 velocity{0.0};
  glm::dvec3 angular_velocity{0.0};
};

struct WaterModel;  // sim/water.h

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
  // until set again. Servo physics hands them to ODE's velocity motors; muscle physics turns
  // them into torques each step (sim/muscle.h).
  void set_motor_targets(const double* omega);

  // The paper's stage-1 drive: targets from each part's MotorProgram at the current time,
  // ω = motor_sign(k) · range · (2π/D) · U(t/D + phase). The 2π/D makes a full-amplitude
  // sinusoidal U sweep the joint through ± its range.
  void drive_controllers();
  // The same drive under a constant command, a stage-2 brain's outputs held still (no time
  // warp, the period unchanged; brain/network.h): ω_k = motor_sign · range · (2π/D) · scale_k ·
  // U + range · (2π/D) · bend_k. Either array may be null (scale 1, bend 0: the paper's drive).
  void drive_controllers(const double* scale, const double* bend);

  // +1, or -1 where degree of freedom k of a reflected part must turn the other way for the
  // part to move as the mirror image of its twin. The reflected frame is M R M (M = diag(1,
  // -1, 1), genome/expand.cpp): its x axis is the reflection of the twin's and its y axis the
  // reflection negated, and a reflection reverses the sense of a rotation, so DOF 0 (about x)
  // flips and DOF 1 (about y) keeps its sign. Servo-era files flipped both (Physics::Servo).
  double motor_sign(int k) const { return motor_sign_[size_t(k)]; }

  // Positive work the muscles have done since the start, J (Σ max(0, τ ω) dt per degree of
  // freedom); 0 under servo physics, whose motor work ODE does not report.
  double positive_work() const { return positive_work_; }
  // Muscle physics: the power joint i's muscles put into the body in the last step, W
  // (joint_power()[0] unused: the root has no joint).
  const std::vector<double>& joint_power() const { return joint_power_; }
  const std::vector<MuscleSpec>& muscles() const { return muscles_; }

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
  void apply_wake(size_t i, const glm::dmat3& rot, const glm::dvec3& v_mid, const glm::dvec3& w_mid,
                  const glm::dvec3& v, const glm::dvec3& w);
  void make_muscles();
  void make_contact_pairs();
  void apply_muscles();
  void add_muscle_work();
  void collide();
  void check_blowup();

  BodyPlan plan_;
  SimConfig config_;
  const WaterModel* water_;  // the row of config_.drag_model: the forces step() applies
  std::unique_ptr<Ode> ode_;
  std::vector<double> masses_;
  std::vector<CapsuleShape> shapes_;  // per part, with its open ends for the drag model
  std::vector<glm::dvec3> inertia_;   // principal moments (local x, y, z) per part
  // Each part's velocities at the start of the previous step (world), for the mid-step drag.
  std::vector<glm::dvec3> last_velocity_, last_spin_;
  // Reactive water: each part's axis this step, start and end (apply_wake tests every end
  // against every other part's axis, so they are computed once a step).
  std::vector<std::array<glm::dvec3, 2>> axes_;
  std::vector<glm::dvec3> torque_coefficients_;  // per part: T_i = -k_i ω_i|ω_i|, local axes
  // A pair of capsules that may collide, with the stretch of each axis that takes part: a
  // pair touching in the rest pose (a reflected pair on one attach point) collides only
  // beyond its shared joint, and no closer than it was at rest (Physics::Muscle).
  struct ContactPair {
    int a = 0, b = 0;
    double a_lo = 0.0, a_hi = 1.0, b_lo = 0.0, b_hi = 1.0;  // shares of each axis, from its start
    double reach = 0.0;                                     // contact below this distance, m
  };
  std::vector<ContactPair> contact_pairs_;
  std::vector<double> targets_;      // drive_controllers' scratch, one per DOF (no allocation per step)
  std::vector<double> motor_sign_;   // per DOF
  std::vector<double> command_;      // muscle physics: clipped targets, per DOF
  std::vector<double> activation_;   // muscle physics: the torque limit after activation, N·m
  std::vector<double> joint_power_;  // muscle physics: power each joint put in last step, W
  std::vector<MuscleSpec> muscles_;  // muscle physics: per DOF
  double positive_work_ = 0.0;
  double total_mass_ = 0.0;
  int dof_ = 0;
  double time_ = 0.0;
  int steps_ = 0;
  bool blown_up_ = false;
  bool external_change_ = false;
  std::string blowup_reason_;
};

}  // namespace evo
