#include "evolve/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/fnv.h"
#include "core/json_fields.h"
#include "core/json_parse.h"
#include "evolve/settings_fields.h"
#include "genome/creature_file.h"

namespace evo {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "evoquarium-evolution-checkpoint";

// Written with sorted keys (json), read in file order like every file (core/json_parse.h).
using Field = JsonField<nlohmann::ordered_json>;

// Both by the one field table (evolve/settings_fields.h): a field cannot be written and not
// read, or read with other bounds than validate_settings' (docs/formats.md).
json settings_json(const EvolutionSettings& s) { return setting_fields_json<json>(evolution_fields(), s); }

EvolutionSettings settings_from(const Field& j) {
  EvolutionSettings s;
  read_setting_fields(evolution_fields(), j, s);
  const std::string problem = validate_settings(s);  // the rules that join fields: "FIELD: what"
  if (!problem.empty()) j.fail_member(problem);
  return s;
}

json stats_json(const GenerationStats& g) {
  return json{{"generation", g.generation},
              {"best", g.best},
              {"mean", g.mean},
              {"min", g.min},
              {"blowups", g.blowups},
              {"cutoffs", g.cutoffs},
              {"evaluations", g.evaluations},
              {"reused", g.reused},
              {"best_bl_per_s", g.best_bl_per_s},
              {"evals_per_s", g.evals_per_s},
              {"seconds", g.seconds}};
}

GenerationStats stats_from(const Field& j) {
  // Counts of a population and generation numbers within the settings' bounds.
  const int most = int(evolution_field("population").bounds.hi);
  GenerationStats g;
  g.generation = j["generation"].integer(0, int(evolution_field("generations").bounds.hi) - 1);
  g.best = j["best"].number();
  g.mean = j["mean"].number();
  g.min = j["min"].number();
  g.blowups = j["blowups"].integer(0, most);
  g.cutoffs = j["cutoffs"].integer(0, most);
  g.evaluations = j["evaluations"].integer(0, most);
  if (j.find("reused")) g.reused = j["reused"].integer(0, most);  // absent before score reuse
  if (j.find("best_bl_per_s")) g.best_bl_per_s = j["best_bl_per_s"].number();
  g.evals_per_s = j["evals_per_s"].number();
  g.seconds = j["seconds"].number();
  return g;
}

Origin origin_from(const Field& f) {
  const std::string name = f.string();
  for (Origin o :
       {Origin::Random, Origin::Elite, Origin::Reproduction, Origin::Crossover, Origin::Graft, Origin::Founder})
    if (name == origin_name(o)) return o;
  f.fail(in_quotes(name) + " is not \"random\", \"elite\", \"reproduction\", \"crossover\", \"graft\" or \"founder\"");
}

}  // namespace

Creature individual_creature(const Individual& ind, int generation, const SimConfig& sim) {
  Creature c;
  c.physics = sim.physics;
  c.drag = sim.drag_model;
  char name[64];
  std::snprintf(name, sizeof name, "gen%d-%u-%u", generation, unsigned(ind.id >> 32), unsigned(ind.id & 0xffffffffu));
  c.name = name;
  c.genome = ind.genome;
  c.fitness = ind.fitness();
  return c;
}

namespace {
// JSON has no NaN: a score without a check value is written as null.
json check_fitness_json(const SwimScore& s) {
  return std::isnan(s.check_fitness) ? json(nullptr) : json(s.check_fitness);
}
}  // namespace

std::string checkpoint_to_json_text(const EvolutionState& st) {
  json pop = json::array();
  for (const Individual& ind : st.population) {
    pop.push_back(
        json{{"id", ind.id},
             {"pinned", ind.pinned},
             {"removed", ind.removed},
             {"origin", origin_name(ind.origin)},
             {"parent_a", ind.parent_a},
             {"parent_b", ind.parent_b},
             {"evaluated", ind.evaluated},
             {"fitness", ind.score.fitness},
             {"blew_up", ind.score.blew_up},
             {"cut_off", ind.score.cut_off},
             {"steps", ind.score.steps},
             {"check_fitness", check_fitness_json(ind.score)},
             {"creature", json(creature_to_json(individual_creature(ind, st.generation, st.settings.trial.sim)))}});
  }
  json hist = json::array();
  for (const GenerationStats& g : st.history) hist.push_back(stats_json(g));
  const json j{{"format", kFormat},
               {"version", kCheckpointVersion},
               {"settings", settings_json(st.settings)},
               {"generation", st.generation},
               {"population", pop},
               {"history", hist}};
  return j.dump(1) + "\n";
}

EvolutionState checkpoint_from_json_text(const std::string& text, const std::string& source) {
  const nlohmann::ordered_json parsed = parse_json_document(text, source);
  const Field doc(parsed, source);
  doc.format_and_version(kFormat, kCheckpointVersion, kCheckpointVersion);
  EvolutionState st;
  st.settings = settings_from(doc["settings"]);
  st.generation = doc["generation"].integer(-1, st.settings.generations - 1);
  const Field pop = doc["population"];
  const size_t n = pop.array_size();
  if (st.generation >= 0 && n != size_t(st.settings.population))
    pop.fail(std::to_string(n) + " individuals, settings.population is " + std::to_string(st.settings.population));
  for (size_t i = 0; i < n; ++i) {
    const Field e = pop[i];
    Individual ind;
    ind.id = e["id"].unsigned_integer();
    ind.pinned = e["pinned"].boolean();
    ind.removed = e["removed"].boolean();
    ind.origin = origin_from(e["origin"]);
    ind.parent_a = e["parent_a"].unsigned_integer();
    ind.parent_b = e["parent_b"].unsigned_integer();
    ind.evaluated = e["evaluated"].boolean();
    ind.score.fitness = e["fitness"].number();
    ind.score.blew_up = e["blew_up"].boolean();
    ind.score.cut_off = e["cut_off"].boolean();
    ind.score.steps = e["steps"].integer(0, 10000000);
    // null (or absent, in checkpoints older than score reuse): the run never reached the check.
    if (const auto f = e.find("check_fitness"); f && !f->value().is_null()) ind.score.check_fitness = f->number();
    const Field c = e["creature"];
    ind.genome = creature_from_json_text(c.value().dump(), source + ": " + c.path()).genome;
    st.population.push_back(std::move(ind));
  }
  const Field hist = doc["history"];
  const size_t h = hist.array_size();
  if (h != size_t(st.generation + 1))
    hist.fail(std::to_string(h) + " entries for " + std::to_string(st.generation + 1) + " generations");
  for (size_t i = 0; i < h; ++i) st.history.push_back(stats_from(hist[i]));
  return st;
}

void save_checkpoint(const std::string& path, const EvolutionState& st) {
  write_file_atomic(path, checkpoint_to_json_text(st));
}

EvolutionState load_checkpoint(const std::string& path) {
  return checkpoint_from_json_text(read_file(path, 512u << 20), path);
}

std::string generations_csv(const std::vector<GenerationStats>& history) {
  std::string out = std::string(kGenerationsCsvHeader) + "\n";
  char row[256];
  for (const GenerationStats& g : history) {
    std::snprintf(row, sizeof row, "%d,%.9g,%.9g,%.9g,%d,%d,%.4g,%.4g,%d,%d,%.6g\n", g.generation, g.best, g.mean,
                  g.min, g.blowups, g.cutoffs, g.evals_per_s, g.seconds, g.evaluations, g.reused, g.best_bl_per_s);
    out += row;
  }
  return out;
}

namespace {
void make_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(input_message(dir, "", "cannot create directory: " + ec.message()));
}
}  // namespace

void write_generation_files(const std::string& dir, const EvolutionState& st) {
  make_dir(dir);
  save_checkpoint(dir + "/checkpoint.json", st);
  write_file_atomic(dir + "/generations.csv", generations_csv(st.history));
  const std::vector<int> ranked = rank_population(st.population);
  if (!ranked.empty()) {
    const Creature best = individual_creature(st.population[size_t(ranked[0])], st.generation, st.settings.trial.sim);
    save_creature(dir + "/best.creature.json", best);
  }
}

void write_population_files(const std::string& dir, const EvolutionState& st, int count) {
  const std::string pdir = dir + "/population";
  make_dir(pdir);
  const std::vector<int> ranked = rank_population(st.population);
  const int n = std::min(count, int(ranked.size()));
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/%03d.creature.json", k);
    const Creature c =
        individual_creature(st.population[size_t(ranked[size_t(k)])], st.generation, st.settings.trial.sim);
    save_creature(pdir + name, c);
  }
}

uint64_t population_hash(const std::vector<Individual>& pop) {
  uint64_t h = kFnvOffsetBasis;
  auto mix = [&](const void* data, size_t n) { fnv1a(h, data, n); };
  for (const Individual& ind : pop) {
    // The genome as a servo-era document (no physics or water fields): the physics is in the
    // settings, and hashes recorded before it existed stay comparable.
    Creature c;
    c.physics = Physics::Servo;
    c.drag = DragModel::CrossFlow;
    c.genome = ind.genome;
    const std::string text = creature_to_json_text(c);
    mix(text.data(), text.size());
    mix(&ind.id, sizeof ind.id);
    uint64_t bits;
    std::memcpy(&bits, &ind.score.fitness, sizeof bits);
    mix(&bits, sizeof bits);
    const unsigned char flags[3] = {ind.score.blew_up, ind.score.cut_off, ind.evaluated};
    mix(flags, sizeof flags);
    mix(&ind.score.steps, sizeof ind.score.steps);
  }
  return h;
}

}  // namespace evo
