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
#include "genome/creature_file.h"

namespace evo {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "evoquarium-evolution-checkpoint";

// Written with sorted keys (json), read in file order like every file (core/json_parse.h).
using Field = JsonField<nlohmann::ordered_json>;

json settings_json(const EvolutionSettings& s) {
  const SimConfig& c = s.trial.sim;
  json j{
      {"population", s.population},
      {"generations", s.generations},
      {"seed", s.seed},
      {"phase_offsets", s.phase_offsets},
      {"steps", s.trial.steps},
      {"k_a", s.trial.params.k_a},
      {"k_b", s.trial.params.k_b},
      {"cutoff_fraction", s.trial.cutoff_fraction},
      {"cutoff_ratio", s.cutoff_ratio},
      {"elite_fraction", s.selection.elite_fraction},
      {"tournament_win", s.selection.tournament_win},
      {"reproduction", s.selection.reproduction},
      {"crossover", s.selection.crossover},
      {"mutation_strength", s.selection.mutation_strength},
      {"sim",
       {{"dt", c.dt},
        {"water_density", c.water_density},
        {"physics", physics_name(c.physics)},
        {"drag", drag_model_name(c.drag_model)},
        {"max_joint_speed", c.max_joint_speed},
        {"stepper", c.stepper == Stepper::Step ? "step" : "quickstep"},
        {"quick_iterations", c.quick_iterations},
        {"self_collision", c.self_collision},
        {"max_speed", c.max_speed},
        {"max_spin", c.max_spin},
        {"max_distance", c.max_distance},
        {"max_joint_separation", c.max_joint_separation}}},
  };
  // Written only when set, so paper-fitness checkpoints keep their bytes.
  if (s.trial.params.in_body_lengths) j["fitness_in_body_lengths"] = true;
  if (s.trial.params.max_cost_of_transport > 0.0) j["max_cost_of_transport"] = s.trial.params.max_cost_of_transport;
  if (s.trial.steer.radius_bl > 0.0)
    j["steer"] = {{"radius_bl", s.trial.steer.radius_bl},
                  {"speed_bl", s.trial.steer.speed_bl},
                  {"samples", s.trial.steer.samples},
                  {"seconds", s.trial.steer.seconds},
                  {"settle_seconds", s.trial.steer.settle_seconds}};
  // Written only when not the default, so older steering checkpoints keep their bytes.
  if (s.trial.steer.radius_bl > 0.0 && s.trial.steer.power != SteerTrial{}.power)
    j["steer"]["power"] = s.trial.steer.power;
  return j;
}

EvolutionSettings settings_from(const Field& j) {
  EvolutionSettings s;
  s.population = j["population"].integer(2, 100000);
  s.generations = j["generations"].integer(1, 1000000);
  s.seed = j["seed"].unsigned_integer();
  s.phase_offsets = j["phase_offsets"].boolean();
  s.trial.steps = j["steps"].integer(1, 10000000);
  s.trial.params.k_a = j["k_a"].number();
  s.trial.params.k_b = j["k_b"].number();
  if (const auto unit = j.find("fitness_in_body_lengths")) s.trial.params.in_body_lengths = unit->boolean();
  // Absent: no cost budget (the paper's fitness).
  if (const auto budget = j.find("max_cost_of_transport")) s.trial.params.max_cost_of_transport = budget->number();
  // Absent: no steering term.
  if (const auto steer = j.find("steer")) {
    SteerTrial& t = s.trial.steer;
    t.radius_bl = (*steer)["radius_bl"].number();
    t.speed_bl = (*steer)["speed_bl"].number();
    t.samples = (*steer)["samples"].integer(1, kMaxSteerSamples);
    t.seconds = (*steer)["seconds"].number();
    t.settle_seconds = (*steer)["settle_seconds"].number();
    if (const auto power = steer->find("power")) t.power = power->number();  // absent: 0.5
  }
  s.trial.cutoff_fraction = j["cutoff_fraction"].number();
  s.cutoff_ratio = j["cutoff_ratio"].number();
  s.selection.elite_fraction = j["elite_fraction"].number();
  s.selection.tournament_win = j["tournament_win"].number();
  s.selection.reproduction = j["reproduction"].number();
  s.selection.crossover = j["crossover"].number();
  s.selection.mutation_strength = j["mutation_strength"].number();
  const Field sim = j["sim"];
  SimConfig& c = s.trial.sim;
  c.dt = sim["dt"].number();
  c.water_density = sim["water_density"].number();
  // Absent in checkpoints written before the choices existed: those ran servo physics, the
  // cross-flow model and 15 rad/s joints.
  c.physics = Physics::Servo;
  c.drag_model = DragModel::CrossFlow;
  if (const auto physics = sim.find("physics")) {
    const std::string name = physics->string();
    if (!parse_physics(name, &c.physics)) physics->fail(in_quotes(name) + " is not \"muscle\" or \"servo\"");
  }
  if (const auto speed = sim.find("max_joint_speed")) c.max_joint_speed = speed->number();
  if (const auto drag = sim.find("drag")) {
    const std::string name = drag->string();
    if (!parse_drag_model(name, &c.drag_model)) drag->fail(in_quotes(name) + " is not " + drag_model_choices());
  }
  const Field stepper = sim["stepper"];
  const std::string name = stepper.string();
  if (name == "step") c.stepper = Stepper::Step;
  else if (name == "quickstep") c.stepper = Stepper::QuickStep;
  else stepper.fail(in_quotes(name) + " is not \"step\" or \"quickstep\"");
  c.quick_iterations = sim["quick_iterations"].integer(1, 10000);
  c.self_collision = sim["self_collision"].boolean();
  c.max_speed = sim["max_speed"].number();
  c.max_spin = sim["max_spin"].number();
  c.max_distance = sim["max_distance"].number();
  c.max_joint_separation = sim["max_joint_separation"].number();
  const std::string problem = validate_settings(s);  // "FIELD: what"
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
  GenerationStats g;
  g.generation = j["generation"].integer(0, 1000000);
  g.best = j["best"].number();
  g.mean = j["mean"].number();
  g.min = j["min"].number();
  g.blowups = j["blowups"].integer(0, 100000);
  g.cutoffs = j["cutoffs"].integer(0, 100000);
  g.evaluations = j["evaluations"].integer(0, 100000);
  if (j.find("reused")) g.reused = j["reused"].integer(0, 100000);  // absent before score reuse
  if (j.find("best_bl_per_s")) g.best_bl_per_s = j["best_bl_per_s"].number();
  g.evals_per_s = j["evals_per_s"].number();
  g.seconds = j["seconds"].number();
  return g;
}

Origin origin_from(const Field& f) {
  const std::string name = f.string();
  for (Origin o : {Origin::Random, Origin::Elite, Origin::Reproduction, Origin::Crossover, Origin::Graft})
    if (name == origin_name(o)) return o;
  f.fail(in_quotes(name) + " is not \"random\", \"elite\", \"reproduction\", \"crossover\" or \"graft\"");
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
