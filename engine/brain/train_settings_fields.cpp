#include "brain/train_settings_fields.h"

#include "brain/course.h"
#include "brain/network.h"

namespace evo {

namespace {

using S = TrainSettings;
using F = SettingField<S>;

// Where a field lives in TrainSettings, as the accessor the table keeps.
#define AT(member) \
  [](S & s) -> auto& { return s.member; }

SettingTable<S> make_fields() {
  // Version 2 checkpoints lack k4, min_pace, relative_fitness and the curriculum (from
  // curriculum_paths on): the paper's form, the struct's defaults.
  return {
      F::integer("population", closed(2, 100000), AT(population)).cli("--population"),
      F::integer("generations", closed(1, 1000000), AT(generations)).cli("--generations"),
      F::integer("steps", closed(1, 10000000), AT(steps)).cli("--steps"),
      F::unsigned_integer("seed", AT(seed)).cli("--seed"),
      F::integer("hidden", closed(0, kMaxHiddenUnits), AT(hidden)).cli("--hidden"),
      F::number("alpha", closed(0, 1), AT(alpha)),
      // Below 1: a generation of elites alone would have no offspring to search with.
      F::number("elite_fraction", below(0, 1), AT(elite_fraction)),
      F::number("tournament_win", closed(0, 1), AT(tournament_win)),
      F::number("reproduction", closed(0, 1), AT(reproduction)),
      F::integer("max_crossover_points", closed(1, 1000000), AT(max_crossover_points)),
      F::number("mutation_rate", closed(0, 1), AT(mutation_rate)),
      F::number("mutation_sigma", below(0, 100), AT(mutation_sigma)).cli("--mutation-sigma"),
      F::number("init_sigma", below(0, 100), AT(init_sigma)).cli("--init-sigma"),
      F::number("dt", closed(1e-5, 1), AT(follow.sim.dt)).in("s"),
      F::number("lookahead_time", closed(0, 1000), AT(follow.lookahead_time)).in("s"),
      F::number("min_lookahead_bl", closed(0, 1000), AT(follow.min_lookahead_bl)).in("BL"),
      F::number("heading_failure_bl", closed(kMinHeadingFailureBl, 100), AT(follow.heading_failure_bl))
          .in("BL")
          .cli("--heading-failure"),
      F::number("min_pace", closed(0, 10), AT(follow.min_pace)).cli("--min-pace").optional(),
      F::number("k1", closed(0, 1000), AT(follow.fitness.k1)).cli("--k1"),
      F::number("k2", closed(0, 1000), AT(follow.fitness.k2)).cli("--k2"),
      F::number("k3", closed(0, 1000), AT(follow.fitness.k3)).cli("--k3"),
      F::number("k4", closed(0, 1000), AT(follow.fitness.k4)).cli("--k4").optional(),
      F::number("heading_penalty", any_finite(), AT(follow.fitness.heading_penalty)),
      F::number("blowup_penalty", any_finite(), AT(follow.fitness.blowup_penalty)),
      F::integer("curriculum_paths", closed(0, 64), AT(curriculum.paths)).cli("--curriculum").optional(),
      F::number("curriculum_length_bl", closed(2, 1000), AT(curriculum.length_bl))
          .in("BL")
          .cli("--curriculum-length")
          .with("curriculum_paths"),
      F::integer("curriculum_ramp", closed(1, 1000000), AT(curriculum.ramp_generations))
          .cli("--curriculum-ramp")
          .with("curriculum_paths"),
      // 0 (none) or at least kMinHeadingFailureBl: validate_curriculum checks the gap. Older
      // curricula have none.
      F::number("curriculum_loose_heading_failure_bl", closed(0, 1000), AT(curriculum.loose_heading_failure_bl))
          .in("BL")
          .cli("--heading-failure-start")
          .with("curriculum_paths")
          .optional(),
      // Older checkpoints chose on 6 curriculum paths; they resume with the course's.
      F::integer("validation_paths", closed(0, kMaxCoursePaths), AT(validation_paths))
          .cli("--validation-paths")
          .with("curriculum_paths")
          .optional(),
      F::boolean("relative_fitness", AT(follow.fitness.relative)).optional(),
      F::choice(
          "layout", [](const S& s) { return layout_name(s.layout); },
          [](const std::string& n, S& s) { return layout_from_name(n, &s.layout); }, layout_choices)
          .with("curriculum_paths"),
  };
}

#undef AT

}  // namespace

const SettingTable<TrainSettings>& train_fields() {
  static const SettingTable<TrainSettings> table = make_fields();
  return table;
}

}  // namespace evo
