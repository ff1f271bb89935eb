#include "evolve/settings_fields.h"

namespace evo {

namespace {

using S = EvolutionSettings;
using F = SettingField<S>;

// Where a field lives in EvolutionSettings, as the accessor the table keeps.
#define AT(member) \
  [](S & s) -> auto& { return s.member; }

bool steering(const S& s) { return s.trial.steer.radius_bl > 0.0; }

SettingTable<S> make_fields() {
  return {
      F::integer("population", closed(2, 100000), AT(population)).cli("--population"),
      F::integer("generations", closed(1, 1000000), AT(generations)).cli("--generations"),
      F::unsigned_integer("seed", AT(seed)).cli("--seed"),
      F::boolean("phase_offsets", AT(phase_offsets)),
      F::integer("steps", closed(1, 10000000), AT(trial.steps)).cli("--steps"),
      F::number("k_a", any_finite(), AT(trial.params.k_a)),
      F::number("k_b", any_finite(), AT(trial.params.k_b)),
      // Absent: distances in metres, the paper's fitness; written only when set, so
      // paper-fitness checkpoints keep their bytes.
      F::boolean("fitness_in_body_lengths", AT(trial.params.in_body_lengths))
          .written_when([](const S& s) { return s.trial.params.in_body_lengths; })
          .optional(),
      // Absent: no cost budget (0: off).
      F::number("max_cost_of_transport", closed(0, 1000), AT(trial.params.max_cost_of_transport))
          .cli("--max-cost-of-transport")
          .written_when([](const S& s) { return s.trial.params.max_cost_of_transport > 0.0; })
          .optional(),
      // The steering term's group, written only when the term is on (radius > 0).
      F::number("steer.radius_bl", closed(0, kSteerCapBl), AT(trial.steer.radius_bl))
          .in("BL")
          .cli("--steer-radius")
          .written_when(steering)
          .with("steer"),
      F::number("steer.speed_bl", above(0, kMaxSteerSpeedBl), AT(trial.steer.speed_bl))
          .in("BL/s")
          .cli("--steer-speed")
          .written_when(steering)
          .with("steer"),
      F::integer("steer.samples", closed(1, kMaxSteerSamples), AT(trial.steer.samples))
          .cli("--steer-samples")
          .written_when(steering)
          .with("steer"),
      // At least three turn samples after the settle time: validate_settings checks the pair.
      F::number("steer.seconds", closed(3 * kTurnSampleSeconds, 120), AT(trial.steer.seconds))
          .in("s")
          .written_when(steering)
          .with("steer"),
      F::number("steer.settle_seconds", closed(0, 120 - 3 * kTurnSampleSeconds), AT(trial.steer.settle_seconds))
          .in("s")
          .written_when(steering)
          .with("steer"),
      // Written only when not the default, so older steering checkpoints keep their bytes.
      F::number("steer.power", above(0, kMaxSteerPower), AT(trial.steer.power))
          .cli("--steer-power")
          .written_when([](const S& s) { return steering(s) && s.trial.steer.power != SteerTrial{}.power; })
          .with("steer")
          .optional(),
      F::number("cutoff_fraction", closed(0, 1), AT(trial.cutoff_fraction)),
      F::number("cutoff_ratio", closed(0, 1), AT(cutoff_ratio)),
      F::number("elite_fraction", closed(0, 1), AT(selection.elite_fraction)),
      F::number("tournament_win", closed(0, 1), AT(selection.tournament_win)),
      // With crossover's share at most 1 in all: validate_settings checks the pair.
      F::number("reproduction", closed(0, 1), AT(selection.reproduction)),
      F::number("crossover", closed(0, 1), AT(selection.crossover)),
      F::number("mutation_strength", closed(0, 100), AT(selection.mutation_strength)),
      F::number("sim.dt", above(0, 0.1), AT(trial.sim.dt)).in("s"),
      F::number("sim.water_density", any_finite(), AT(trial.sim.water_density)).in("kg/m^3"),
      // Absent in checkpoints written before the choices existed: those ran servo physics, the
      // cross-flow model and 15 rad/s joints (the default).
      F::choice(
          "sim.physics", [](const S& s) { return physics_name(s.trial.sim.physics); },
          [](const std::string& n, S& s) { return parse_physics(n, &s.trial.sim.physics); },
          [] { return std::string("\"muscle\" or \"servo\""); })
          .optional([](S& s) { s.trial.sim.physics = Physics::Servo; }),
      F::choice(
          "sim.drag", [](const S& s) { return drag_model_name(s.trial.sim.drag_model); },
          [](const std::string& n, S& s) { return parse_drag_model(n, &s.trial.sim.drag_model); }, drag_model_choices)
          .optional([](S& s) { s.trial.sim.drag_model = DragModel::CrossFlow; }),
      F::number("sim.max_joint_speed", any_finite(), AT(trial.sim.max_joint_speed)).in("rad/s").optional(),
      F::choice(
          "sim.stepper", [](const S& s) { return s.trial.sim.stepper == Stepper::Step ? "step" : "quickstep"; },
          [](const std::string& n, S& s) {
            if (n == "step") s.trial.sim.stepper = Stepper::Step;
            else if (n == "quickstep") s.trial.sim.stepper = Stepper::QuickStep;
            else return false;
            return true;
          },
          [] { return std::string("\"step\" or \"quickstep\""); }),
      F::integer("sim.quick_iterations", closed(1, 10000), AT(trial.sim.quick_iterations)),
      F::boolean("sim.self_collision", AT(trial.sim.self_collision)),
      F::number("sim.max_speed", any_finite(), AT(trial.sim.max_speed)).in("m/s"),
      F::number("sim.max_spin", any_finite(), AT(trial.sim.max_spin)).in("rad/s"),
      F::number("sim.max_distance", any_finite(), AT(trial.sim.max_distance)).in("m"),
      F::number("sim.max_joint_separation", any_finite(), AT(trial.sim.max_joint_separation)).in("m"),
  };
}

#undef AT

}  // namespace

const SettingTable<EvolutionSettings>& evolution_fields() {
  static const SettingTable<EvolutionSettings> table = make_fields();
  return table;
}

}  // namespace evo
