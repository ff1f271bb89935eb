// evoquarium targets: a measurement of steering to a moving target (brain/target_jumps.h): the
// target jumps to a random point some body lengths away at fixed intervals; how often the
// creature comes within reach of it before the next jump.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "brain/target_follower.h"
#include "brain/target_jumps.h"
#include "brain/train_files.h"
#include "commands.h"
#include "core/error.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

Command add_targets(CLI::App& root) {
  struct Options {
    std::string creature, brain;
    TargetJumpOptions jumps;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app =
      root.add_subcommand("targets",
                          "Steer a creature's brain to a target that jumps to a random point --distance body lengths\n"
                          "away every --interval seconds; print for each jump the closest it came and whether it came\n"
                          "within --reach body lengths before the next, and how many it reached.");
  app->add_option("--creature", o->creature, "Creature file with a brain (.creature.json)")->required();
  app->add_option("--brain", o->brain,
                  "Name of the brain to use (default: its brain named \"target\" if it has one, else its first)");
  app->add_option("--jumps", o->jumps.jumps, "How many targets (default 10)")->check(CLI::Range(1, 10000));
  app->add_option("--interval", o->jumps.interval, "Seconds between jumps (default 10)")
      ->check(finite_range(0.1, 3600.0));
  app->add_option("--distance", o->jumps.distance_bl, "Body lengths from the creature to each new target (default 5)")
      ->check(finite_range(0.0, 100.0));
  app->add_option("--reach", o->jumps.reach_bl, "Within this many body lengths a target counts as reached (default 1)")
      ->check(finite_range(0.0, 100.0));
  app->add_flag("--horizontal", o->jumps.horizontal, "Targets on the creature's level only (default: any direction)");
  app->add_flag("--raw", o->jumps.steering.raw,
                "Feed the network the target itself, not a point one look-ahead towards it");
  app->add_option("--seed", o->jumps.seed, "Seed of the targets (default 1)");
  return {app, [o] {
            const Creature c = load_creature(o->creature);
            const BodyPlan plan = expand(c.genome);
            // By default its brain for points (brain/target_follower.h), else its first.
            const int target = o->brain.empty() ? find_brain(c, kTargetBrainName) : -1;
            const int index = target >= 0 ? target : brain_to_use(c, o->brain, o->creature);
            if (index < 0) throw InputError(input_message(o->creature, "brains", "the creature has no brain"));
            const Network net = network_from_record(c.brains[size_t(index)], plan.dof(), o->creature, index);
            FollowParams params;
            params.sim = creature_sim(c);
            const TargetJumpResult r = run_target_jumps(plan, probe_creature(plan, params.sim), &net, params, o->jumps);
            for (size_t j = 0; j < r.closest_bl.size(); ++j) {
              if (r.reach_seconds[j] >= 0.0)
                std::printf("target %zu: within %.2g BL after %.1f s, closest %.2f BL\n", j + 1, o->jumps.reach_bl,
                            r.reach_seconds[j], r.closest_bl[j]);
              else std::printf("target %zu: not reached, closest %.2f BL\n", j + 1, r.closest_bl[j]);
            }
            std::printf("targets: %s [%s]: reached %d of %zu (%.3g BL away, every %.3g s, within %.3g BL)%s\n",
                        o->creature.c_str(), c.brains[size_t(index)].name.c_str(), r.reached, r.closest_bl.size(),
                        o->jumps.distance_bl, o->jumps.interval, o->jumps.reach_bl, r.blew_up ? ", blew up" : "");
            return 0;
          }};
}

}  // namespace evo::cli
