// `evoquarium check`: validates a creature file and describes its body.
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "genome/creature_file.h"
#include "genome/expand.h"

namespace evo::cli {

Command add_check(CLI::App& root) {
  struct Options {
    std::string file;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app =
      root.add_subcommand("check", "Validate a creature file and print its links, degrees of freedom and body length.");
  app->add_option("file", opt->file, "Creature file (.creature.json)")->required();
  app->add_flag("--json", opt->json, "Print one JSON object instead of text");
  return {app, [opt] {
            const Creature c = load_creature(opt->file);  // throws InputError: main prints it, exit 2
            const BodyPlan plan = expand(c.genome);
            const double length = body_length(plan);  // longest extent of the rest pose, caps included
            if (opt->json) {
              const nlohmann::ordered_json j{{"file", opt->file},
                                             {"name", c.name},
                                             {"links", plan.parts.size()},
                                             {"dof", plan.dof()},
                                             {"body_length_m", length},
                                             {"nodes", c.genome.nodes.size()},
                                             {"edges", c.genome.edges.size()},
                                             {"brains", c.brains.size()},
                                             {"period_s", c.genome.period},
                                             {"phase_offsets", c.genome.phase_offsets},
                                             {"physics", physics_name(c.physics)},
                                             {"drag", drag_model_name(c.drag)}};
              std::printf("%s\n", j.dump().c_str());
            } else {
              std::printf("%s: valid creature \"%s\"\n", opt->file.c_str(), c.name.c_str());
              std::printf("  links: %zu\n  degrees of freedom: %d\n  body length: %.3f m\n", plan.parts.size(),
                          plan.dof(), length);
              std::printf("  genome: %zu nodes, %zu edges, period %.3f s, phase offsets %s\n", c.genome.nodes.size(),
                          c.genome.edges.size(), c.genome.period, c.genome.phase_offsets ? "on" : "off");
              std::printf("  water: %s drag\n", drag_model_name(c.drag));
              if (c.physics == Physics::Servo)
                std::printf(
                    "  physics: servo (bred before muscles: velocity servos, reflected universal\n"
                    "    joints not mirror images; it swims as it was bred)\n");
              else std::printf("  physics: muscle\n");
              std::printf("  brains: %zu", c.brains.size());
              for (const BrainRecord& b : c.brains) std::printf(" \"%s\"", b.name.c_str());
              std::printf("\n");
            }
            return 0;
          }};
}

}  // namespace evo::cli
