// evoquarium swim: swims a creature straight from rest and reports how fast it goes.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "core/error.h"
#include "evolve/swim_fitness.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

Command add_swim(CLI::App& root) {
  struct Options {
    std::string creature;
    double seconds = kSpeedReportSeconds;
    double dt = SimConfig{}.dt;
    DragModel drag = SimConfig{}.drag_model;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand("swim",
                                      "Swim a creature straight from rest in still water and report its speed\n"
                                      "(distance of the centre of mass, in metres and in body lengths per second).");
  app->add_option("--creature", o->creature, "Creature file (.creature.json)")->required();
  app->add_option("--seconds", o->seconds, "Simulated time, s (default 10)")->check(finite_range(0.01, 3600.0));
  app->add_option("--dt", o->dt,
                  "Time step, s (default 0.01, the one evolution uses); a finer step\n"
                  "checks that the speed belongs to the swimmer, not to the integrator")
      ->check(finite_range(1e-5, 0.02));
  add_drag_option(app, o->drag, /*older=*/true);
  app->add_flag("--json", o->json, "Print one JSON object instead of text");
  return {app, [o, app] {
            const Creature c = load_creature(o->creature);
            const BodyPlan plan = expand(c.genome);
            SimConfig sim = creature_sim(c);  // the water the creature was evolved in...
            sim.dt = o->dt;
            if (app->count("--drag")) sim.drag_model = o->drag;  // ...unless another is asked for
            const SwimReport r = measure_swim(plan, o->seconds, sim);
            if (o->json) {
              nlohmann::json j{{"creature", o->creature},
                               {"seconds", r.seconds},
                               {"dt", o->dt},
                               {"physics", physics_name(sim.physics)},
                               {"drag", drag_model_name(sim.drag_model)},
                               {"distance_m", r.distance_m},
                               {"path_m", r.path_m},
                               {"speed_m_per_s", r.speed_m_per_s},
                               {"body_length_m", r.body_length_m},
                               {"speed_bl_per_s", r.speed_bl_per_s},
                               {"fitness", r.fitness},
                               {"links", plan.parts.size()},
                               {"blew_up", r.blew_up},
                               {"displacement_m", {r.displacement_m.x, r.displacement_m.y, r.displacement_m.z}},
                               {"mass_kg", r.mass_kg},
                               {"torso_roll_deg", r.torso_roll_deg},
                               {"torso_yaw_deg", r.torso_yaw_deg}};
              // Servo motors do not report their work: null rather than a made-up zero.
              j["cost_of_transport"] = r.has_work ? nlohmann::json(r.cost_of_transport) : nlohmann::json(nullptr);
              j["power_w_per_kg"] = r.has_work ? nlohmann::json(r.power_w_per_kg) : nlohmann::json(nullptr);
              std::printf("%s\n", j.dump().c_str());
            } else {
              std::printf("%s: %zu links, body length %.3f m\n", o->creature.c_str(), plan.parts.size(),
                          r.body_length_m);
              std::printf("swam %.3f m in %.2f s: %.3f m/s = %.3f body lengths/s%s\n", r.distance_m, r.seconds,
                          r.speed_m_per_s, r.speed_bl_per_s, r.blew_up ? " (the simulation blew up)" : "");
              if (r.has_work)
                std::printf("cost of transport %.3f, %.1f W/kg; torso roll %.1f deg, yaw %.1f deg\n",
                            r.cost_of_transport, r.power_w_per_kg, r.torso_roll_deg, r.torso_yaw_deg);
              else
                std::printf("torso roll %.1f deg, yaw %.1f deg (servo-era: no motor work reported)\n", r.torso_roll_deg,
                            r.torso_yaw_deg);
            }
            return 0;
          }};
}

}  // namespace evo::cli
