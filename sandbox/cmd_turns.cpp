// evoquarium turns: how tightly a body can turn, before any brain is trained on it
// (brain/turning.h): the tightest steady turn each way that some constant command gives, and
// the speed it keeps there. A brain can steer a body no tighter than this.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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

nlohmann::ordered_json report_json(const std::string& file, const TurningReport& r, uint64_t seed) {
  return {{"creature", file},
          {"body_length_m", r.body_length_m},
          {"samples", r.samples},
          {"seed", seed},
          {"straight_bl_per_s", r.straight.speed_bl_per_s},
          {"left", turn_json(r.left)},
          {"right", turn_json(r.right)},
          {"quickest_left", turn_json(r.quickest_left)},
          {"quickest_right", turn_json(r.quickest_right)}};
}

// The worse side decides how well a body steers: a path turns both ways.
double worse_radius(const TurningReport& r) { return std::max(r.left.radius_bl, r.right.radius_bl); }

Command add_turns(CLI::App& root) {
  struct Options {
    std::vector<std::string> creatures;
    std::string json;
    int samples = 120, threads = 0;
    uint64_t seed = 1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand(
      "turns",
      "How tightly a body can turn (before stage 2): drives it with --samples random constant commands\n"
      "(bends and amplitude scales, as a brain's outputs held still) and prints the tightest steady turn\n"
      "each way that keeps it moving and level, with its speed, and the quickest (largest yaw rate).\n"
      "A brain cannot steer it tighter.\n"
      "With several creatures (e.g. an evolution's DIR/population/*.creature.json) it ranks them by\n"
      "their worse side, the steerable first: a way to choose the body for stage 2.");
  app->add_option("--creature", o->creatures, "Creature file(s) (.creature.json)")->required();
  app->add_option("--samples", o->samples, "Random commands to try (default 120)")->check(CLI::Range(1, 100000));
  app->add_option("--seed", o->seed, "Seed of the commands (default 1)");
  app->add_option("--threads", o->threads, "Worker threads (default 0: every core); never changes the result")
      ->check(CLI::Range(0, 256));
  app->add_option("--json", o->json, "Also write the report to this file (.json; an array for several creatures)");
  return {app, [o] {
            std::vector<std::pair<Creature, BodyPlan>> bodies;  // all read first: a bad file stops before any work
            for (const std::string& f : o->creatures) {
              Creature c = load_creature(f);
              BodyPlan plan = expand(c.genome);
              if (plan.dof() < 1) throw InputError(input_message(f, "genome", "the body has no joint to turn with"));
              bodies.emplace_back(std::move(c), std::move(plan));
            }
            ThreadPool pool(o->threads);
            std::vector<TurningReport> reports;
            for (const auto& [c, plan] : bodies)
              reports.push_back(measure_turning(plan, creature_sim(c), o->samples, o->seed, &pool));
            if (reports.size() == 1) {
              const TurningReport& r = reports[0];
              std::printf("turns: %s, %.2f m, %d motors, %d commands\n", o->creatures[0].c_str(), r.body_length_m,
                          bodies[0].second.dof(), r.samples);
              std::printf("%-9s %.2f BL/s, %+.1f deg/s\n", "straight", r.straight.speed_bl_per_s,
                          r.straight.yaw_deg_per_s);
              print_turn("left", r.left);
              print_turn("right", r.right);
              std::printf("quickest (what a corner needs):\n");
              print_turn("left", r.quickest_left);
              print_turn("right", r.quickest_right);
              if (!o->json.empty()) write_file_atomic(o->json, report_json(o->creatures[0], r, o->seed).dump(2) + "\n");
              return 0;
            }
            std::vector<size_t> order(reports.size());
            for (size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::stable_sort(order.begin(), order.end(),
                             [&](size_t a, size_t b) { return worse_radius(reports[a]) < worse_radius(reports[b]); });
            std::printf("turns: %zu creatures, %d commands each, steerable first (radius of the worse side)\n",
                        reports.size(), o->samples);
            std::printf("%8s %8s %8s %9s  %s\n", "worse BL", "left BL", "right BL", "straight", "creature");
            nlohmann::ordered_json all = nlohmann::ordered_json::array();
            for (size_t i : order) {
              const TurningReport& r = reports[i];
              std::printf("%8.2f %8.2f %8.2f %6.2f BL/s  %s\n", worse_radius(r), r.left.radius_bl, r.right.radius_bl,
                          r.straight.speed_bl_per_s, o->creatures[i].c_str());
              all.push_back(report_json(o->creatures[i], r, o->seed));
            }
            if (!o->json.empty()) write_file_atomic(o->json, all.dump(2) + "\n");
            return 0;
          }};
}

}  // namespace evo::cli
