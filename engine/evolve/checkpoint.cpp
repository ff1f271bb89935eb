#include "evolve/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "genome/creature_file.h"

namespace evo {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "evoquarium-evolution-checkpoint";

// Reads fields of a JSON object with one-line errors naming the field.
struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(input_message(source, field, problem));
  }
  const json& at(const json& obj, const std::string& key, const std::string& field) const {
    if (!obj.is_object()) fail(field, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(field.empty() ? key : field + "." + key, "missing");
    return *it;
  }
  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  double number(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = at(obj, key, field);
    if (!v.is_number()) fail(join(field, key), "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(join(field, key), "not finite");
    return x;
  }
  int64_t integer(const json& obj, const std::string& key, const std::string& field, int64_t lo, int64_t hi) const {
    const json& v = at(obj, key, field);
    if (!v.is_number_integer()) fail(join(field, key), "expected an integer");
    if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX)) fail(join(field, key), "too large");
    const int64_t x = v.get<int64_t>();
    if (x < lo || x > hi)
      fail(join(field, key), std::to_string(x) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  uint64_t unsigned_integer(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = at(obj, key, field);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
      fail(join(field, key), "expected a non-negative integer");
    return v.get<uint64_t>();
  }
  bool boolean(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = at(obj, key, field);
    if (!v.is_boolean()) fail(join(field, key), "expected true or false");
    return v.get<bool>();
  }
  std::string string(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = at(obj, key, field);
    if (!v.is_string()) fail(join(field, key), "expected a string");
    return v.get<std::string>();
  }
};

json settings_json(const EvolutionSettings& s) {
  const SimConfig& c = s.trial.sim;
  return json{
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
        {"stepper", c.stepper == Stepper::Step ? "step" : "quickstep"},
        {"quick_iterations", c.quick_iterations},
        {"self_collision", c.self_collision},
        {"max_speed", c.max_speed},
        {"max_spin", c.max_spin},
        {"max_distance", c.max_distance},
        {"max_joint_separation", c.max_joint_separation}}},
  };
}

EvolutionSettings settings_from_json(const json& j, const Reader& r) {
  const std::string f = "settings";
  EvolutionSettings s;
  s.population = int(r.integer(j, "population", f, 2, 100000));
  s.generations = int(r.integer(j, "generations", f, 1, 1000000));
  s.seed = r.unsigned_integer(j, "seed", f);
  s.phase_offsets = r.boolean(j, "phase_offsets", f);
  s.trial.steps = int(r.integer(j, "steps", f, 1, 10000000));
  s.trial.params.k_a = r.number(j, "k_a", f);
  s.trial.params.k_b = r.number(j, "k_b", f);
  s.trial.cutoff_fraction = r.number(j, "cutoff_fraction", f);
  s.cutoff_ratio = r.number(j, "cutoff_ratio", f);
  s.selection.elite_fraction = r.number(j, "elite_fraction", f);
  s.selection.tournament_win = r.number(j, "tournament_win", f);
  s.selection.reproduction = r.number(j, "reproduction", f);
  s.selection.crossover = r.number(j, "crossover", f);
  s.selection.mutation_strength = r.number(j, "mutation_strength", f);
  const json& sim = r.at(j, "sim", f);
  const std::string fs = "settings.sim";
  SimConfig& c = s.trial.sim;
  c.dt = r.number(sim, "dt", fs);
  c.water_density = r.number(sim, "water_density", fs);
  const std::string stepper = r.string(sim, "stepper", fs);
  if (stepper == "step") c.stepper = Stepper::Step;
  else if (stepper == "quickstep") c.stepper = Stepper::QuickStep;
  else r.fail(fs + ".stepper", "\"" + stepper + "\" is not \"step\" or \"quickstep\"");
  c.quick_iterations = int(r.integer(sim, "quick_iterations", fs, 1, 10000));
  c.self_collision = r.boolean(sim, "self_collision", fs);
  c.max_speed = r.number(sim, "max_speed", fs);
  c.max_spin = r.number(sim, "max_spin", fs);
  c.max_distance = r.number(sim, "max_distance", fs);
  c.max_joint_separation = r.number(sim, "max_joint_separation", fs);
  const std::string problem = validate_settings(s);
  if (!problem.empty()) r.fail("settings." + problem.substr(0, problem.find(':')), problem.substr(problem.find(':') + 2));
  return s;
}

json stats_json(const GenerationStats& g) {
  return json{{"generation", g.generation}, {"best", g.best},   {"mean", g.mean},
              {"min", g.min},               {"blowups", g.blowups}, {"cutoffs", g.cutoffs},
              {"evaluations", g.evaluations}, {"evals_per_s", g.evals_per_s}, {"seconds", g.seconds}};
}

GenerationStats stats_from_json(const json& j, const Reader& r, const std::string& f) {
  GenerationStats g;
  g.generation = int(r.integer(j, "generation", f, 0, 1000000));
  g.best = r.number(j, "best", f);
  g.mean = r.number(j, "mean", f);
  g.min = r.number(j, "min", f);
  g.blowups = int(r.integer(j, "blowups", f, 0, 100000));
  g.cutoffs = int(r.integer(j, "cutoffs", f, 0, 100000));
  g.evaluations = int(r.integer(j, "evaluations", f, 0, 100000));
  g.evals_per_s = r.number(j, "evals_per_s", f);
  g.seconds = r.number(j, "seconds", f);
  return g;
}

Origin origin_from_name(const std::string& name, const Reader& r, const std::string& f) {
  for (Origin o : {Origin::Random, Origin::Elite, Origin::Reproduction, Origin::Crossover, Origin::Graft})
    if (name == origin_name(o)) return o;
  r.fail(f, "unknown origin \"" + name + "\"");
}

}  // namespace

Creature individual_creature(const Individual& ind, int generation) {
  Creature c;
  char name[64];
  std::snprintf(name, sizeof name, "gen%d-%u-%u", generation, unsigned(ind.id >> 32), unsigned(ind.id & 0xffffffffu));
  c.name = name;
  c.genome = ind.genome;
  c.fitness = ind.fitness();
  return c;
}

std::string checkpoint_to_json_text(const EvolutionState& st) {
  json pop = json::array();
  for (const Individual& ind : st.population) {
    pop.push_back(json{{"id", ind.id},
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
                       {"creature", json::parse(creature_to_json_text(individual_creature(ind, st.generation)))}});
  }
  json hist = json::array();
  for (const GenerationStats& g : st.history) hist.push_back(stats_json(g));
  const json j{{"format", kFormat},        {"version", kCheckpointVersion}, {"settings", settings_json(st.settings)},
               {"generation", st.generation}, {"population", pop},          {"history", hist}};
  return j.dump(1) + "\n";
}

EvolutionState checkpoint_from_json_text(const std::string& text, const std::string& source) {
  const Reader r{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    r.fail("", std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) r.fail("", "expected a JSON object");
  if (r.string(j, "format", "") != kFormat) r.fail("format", std::string("expected \"") + kFormat + "\"");
  const int64_t version = r.integer(j, "version", "", 0, 1000000);
  if (version != kCheckpointVersion) r.fail("version", "unsupported version " + std::to_string(version));
  EvolutionState st;
  st.settings = settings_from_json(r.at(j, "settings", ""), r);
  st.generation = int(r.integer(j, "generation", "", -1, st.settings.generations - 1));
  const json& pop = r.at(j, "population", "");
  if (!pop.is_array()) r.fail("population", "expected an array");
  if (st.generation >= 0 && pop.size() != size_t(st.settings.population))
    r.fail("population", std::to_string(pop.size()) + " individuals, settings.population is " +
                             std::to_string(st.settings.population));
  for (size_t i = 0; i < pop.size(); ++i) {
    const std::string f = "population[" + std::to_string(i) + "]";
    const json& e = pop[i];
    Individual ind;
    ind.id = r.unsigned_integer(e, "id", f);
    ind.pinned = r.boolean(e, "pinned", f);
    ind.removed = r.boolean(e, "removed", f);
    ind.origin = origin_from_name(r.string(e, "origin", f), r, f + ".origin");
    ind.parent_a = r.unsigned_integer(e, "parent_a", f);
    ind.parent_b = r.unsigned_integer(e, "parent_b", f);
    ind.evaluated = r.boolean(e, "evaluated", f);
    ind.score.fitness = r.number(e, "fitness", f);
    ind.score.blew_up = r.boolean(e, "blew_up", f);
    ind.score.cut_off = r.boolean(e, "cut_off", f);
    ind.score.steps = int(r.integer(e, "steps", f, 0, 10000000));
    const json& c = r.at(e, "creature", f);
    ind.genome = creature_from_json_text(c.dump(), source + ": " + f + ".creature").genome;
    st.population.push_back(std::move(ind));
  }
  const json& hist = r.at(j, "history", "");
  if (!hist.is_array()) r.fail("history", "expected an array");
  if (hist.size() != size_t(st.generation + 1))
    r.fail("history", std::to_string(hist.size()) + " entries for " + std::to_string(st.generation + 1) + " generations");
  for (size_t i = 0; i < hist.size(); ++i)
    st.history.push_back(stats_from_json(hist[i], r, "history[" + std::to_string(i) + "]"));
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
    std::snprintf(row, sizeof row, "%d,%.9g,%.9g,%.9g,%d,%d,%.4g,%.4g\n", g.generation, g.best, g.mean, g.min,
                  g.blowups, g.cutoffs, g.evals_per_s, g.seconds);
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
  if (!ranked.empty())
    save_creature(dir + "/best.creature.json", individual_creature(st.population[size_t(ranked[0])], st.generation));
}

void write_population_files(const std::string& dir, const EvolutionState& st, int count) {
  const std::string pdir = dir + "/population";
  make_dir(pdir);
  const std::vector<int> ranked = rank_population(st.population);
  const int n = std::min(count, int(ranked.size()));
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/%03d.creature.json", k);
    save_creature(pdir + name, individual_creature(st.population[size_t(ranked[size_t(k)])], st.generation));
  }
}

uint64_t population_hash(const std::vector<Individual>& pop) {
  uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  };
  for (const Individual& ind : pop) {
    Creature c;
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
