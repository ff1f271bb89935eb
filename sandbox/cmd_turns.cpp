// evoquarium turns: how tightly a body can turn, before any brain is trained on it
// (brain/turning.h): the tightest steady turn each way that some constant command gives, and
// the speed it keeps there. A brain can steer a body no tighter than this.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "brain/turning.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

namespace {

nlohmann::ordered_json turn_json(const TurnSample& t) {
  if (std::isinf(t.radius_bl)) return nullptr;
  return {{"radius_bl", t.radius_bl},
          {"speed_bl_per_s", t.speed_bl_per_s},
          {"yaw_deg_per_s", t.yaw_deg_per_s},
          {"climb_deg", t.climb_deg},
          {"outputs", t.outputs}};
}

void print_turn(const char* name, const TurnSample& t) {
  if (std::isinf(t.radius_bl)) {
    std::printf("%-9s none that keeps moving (>= %.2g BL/s) and level (within %.0f deg)\n", name, kMinTurnSpeedBl,
                kMaxTurnClimbDeg);
    return;
  }
  std::printf("%-9s radius %6.2f BL at %.2f BL/s (%+.1f deg/s, climb %+.0f deg)\n", name, t.radius_bl, t.speed_bl_per_s,
              t.yaw_deg_per_s, t.climb_deg);
}

}  // namespace

Command add_turns(CLI::App& root) {
  struct Options {
    std::string creature, json;
    int samples = 120, threads = 0;
    uint64_t seed = 1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "turns",
      "How tightly a body can turn (before stage 2): drives it with --samples random constant commands\n"
      "(bends and amplitude scales, as a brain's outputs held still) and prints the tightest steady turn\n"
      "each way that keeps it moving and level, with its speed. A brain cannot steer it tighter.");
  app->add_option("--creature", o->creature, "Creature file (.creature.json)")->required();
  app->add_option("--samples", o->samples, "Random commands to try (default 120)")->check(CLI::Range(1, 100000));
  app->add_option("--seed", o->seed, "Seed of the commands (default 1)");
  app->add_option("--threads", o->threads, "Worker threads (default 0: every core); never changes the result")
      ->check(CLI::Range(0, 256));
  app->add_option("--json", o->json, "Also write the report to this file (.json)");
  return {app, [o] {
            const Creature c = load_creature(o->creature);
            const BodyPlan plan = expand(c.genome);
            if (plan.dof() < 1)
              throw InputError(input_message(o->creature, "genome", "the body has no joint to turn with"));
            ThreadPool pool(o->threads);
            const TurningReport r = measure_turning(plan, creature_sim(c), o->samples, o->seed, &pool);
            std::printf("turns: %s, %.2f m, %d motors, %d commands\n", o->creature.c_str(), r.body_length_m, plan.dof(),
                        r.samples);
            std::printf("%-9s %.2f BL/s, %+.1f deg/s\n", "straight", r.straight.speed_bl_per_s,
                        r.straight.yaw_deg_per_s);
            print_turn("left", r.left);
            print_turn("right", r.right);
            if (!o->json.empty()) {
              nlohmann::ordered_json j = {{"creature", o->creature},
                                          {"body_length_m", r.body_length_m},
                                          {"samples", r.samples},
                                          {"seed", o->seed},
                                          {"straight_bl_per_s", r.straight.speed_bl_per_s},
                                          {"left", turn_json(r.left)},
                                          {"right", turn_json(r.right)}};
              write_file_atomic(o->json, j.dump(2) + "\n");
            }
            return 0;
          }};
}

}  // namespace evo::cli
