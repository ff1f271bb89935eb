#include "brain/train_files.h"

#include <cstdio>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "brain/network.h"
#include "brain/train_settings_fields.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/fnv.h"
#include "core/json_fields.h"
#include "core/json_parse.h"
#include "genome/creature_file.h"

namespace evo {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "evoquarium-brain-checkpoint";

using Field = JsonField<Json>;

void fnv(uint64_t& h, const void* data, size_t n) { fnv1a(h, data, n); }
void fnv(uint64_t& h, double x) { fnv(h, &x, sizeof x); }
void fnv(uint64_t& h, const glm::dvec3& v) {
  for (int i = 0; i < 3; ++i) fnv(h, v[i]);
}

// Both by the one field table (brain/train_settings_fields.h), the writer in its order: a field
// cannot be written and not read, or read with other bounds than the validator's.
Json settings_json(const TrainSettings& s) { return setting_fields_json<Json>(train_fields(), s); }

TrainSettings settings_from(const Field& j) {
  TrainSettings s;
  read_setting_fields(train_fields(), j, s);
  return s;
}

Json result_json(const FollowResult& r) {
  return Json{{"fitness", r.fitness},
              {"group", int(r.group)},
              {"seconds", r.seconds},
              {"steps", r.steps},
              {"mean_distance", r.mean_distance},
              {"max_distance", r.max_distance},
              {"progress", r.progress},
              {"reached_end", r.reached_end},
              {"strayed", r.strayed}};
}

FollowResult result_from(const Field& j) {
  FollowResult r;
  r.fitness = j["fitness"].number();
  r.group = FollowGroup(j["group"].integer(0, 2));
  r.seconds = j["seconds"].number(0.0, 1e12);
  r.steps = j["steps"].integer(0, 2000000000);
  r.mean_distance = j["mean_distance"].number(0.0, 1e12);
  r.max_distance = j["max_distance"].number(0.0, 1e12);
  r.progress = j["progress"].number(0.0, 1.0);
  r.reached_end = j["reached_end"].boolean();
  r.strayed = j["strayed"].boolean();
  return r;
}

Json stats_json(const TrainGenerationStats& g) {
  return Json{{"generation", g.generation},
              {"best", g.best},
              {"mean", g.mean},
              {"median", g.median},
              {"normal", g.normal},
              {"heading_failures", g.heading_failures},
              {"stayed", g.stayed},
              {"blowups", g.blowups},
              {"check_time", g.check_time},
              {"best_mean_distance_bl", g.best_mean_distance_bl},
              {"best_progress", g.best_progress},
              {"evaluations", g.evaluations}};
}

TrainGenerationStats stats_from(const Field& j) {
  // Counts of a population and generation numbers within the settings' bounds.
  const int most = int(train_field("population").bounds.hi);
  TrainGenerationStats g;
  g.generation = j["generation"].integer(0, int(train_field("generations").bounds.hi) - 1);
  g.best = j["best"].number();
  g.mean = j["mean"].number();
  g.median = j["median"].number();
  g.normal = j["normal"].integer(0, most);
  g.heading_failures = j["heading_failures"].integer(0, most);
  g.stayed = j["stayed"].integer(0, most);
  g.blowups = j["blowups"].integer(0, most);
  g.check_time = j["check_time"].number();
  g.best_mean_distance_bl = j["best_mean_distance_bl"].number();
  g.best_progress = j["best_progress"].number(0.0, 1.0);
  g.evaluations = j["evaluations"].integer(0, most);
  return g;
}

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

}  // namespace

uint64_t course_hash(const FollowCourse& c) {
  uint64_t h = kFnvOffsetBasis;
  fnv(h, c.plan.period);
  const uint8_t phase = c.plan.phase_offsets;
  fnv(h, &phase, 1);
  for (const PartPlan& p : c.plan.parts) {
    fnv(h, &p.parent, sizeof p.parent);
    const uint8_t joint = uint8_t(p.joint);
    fnv(h, &joint, 1);
    fnv(h, p.length);
    fnv(h, p.radius);
    fnv(h, p.start);
    for (int k = 0; k < 3; ++k) fnv(h, p.rotation[k]);
    for (int d = 0; d < 2; ++d) {
      fnv(h, p.range[size_t(d)]);
      fnv(h, p.motor[size_t(d)].phase);
      fnv(h, &p.motor[size_t(d)].curve.count, sizeof(int));
      for (double x : p.motor[size_t(d)].curve.points) fnv(h, x);
    }
    fnv(h, p.mirror_sign);
    fnv(h, p.max_torque);
  }
  fnv(h, &c.torso, sizeof c.torso);
  fnv(h, c.body_length);
  for (const glm::dvec3& q : c.path.points) fnv(h, q);
  return h;
}

uint64_t brain_population_hash(const std::vector<BrainIndividual>& pop) {
  uint64_t h = kFnvOffsetBasis;
  for (const BrainIndividual& ind : pop) {
    for (double w : ind.weights) fnv(h, w);
    const FollowResult& r = ind.result;
    const uint8_t flags[4] = {ind.evaluated, uint8_t(r.group), r.reached_end, r.strayed};
    fnv(h, flags, sizeof flags);
    fnv(h, ind.evaluated_check_time);
    fnv(h, r.fitness);
    fnv(h, r.seconds);
    fnv(h, &r.steps, sizeof r.steps);
    fnv(h, r.mean_distance);
    fnv(h, r.max_distance);
    fnv(h, r.progress);
  }
  return h;
}

std::string train_checkpoint_to_json_text(const TrainState& st, uint64_t hash) {
  Json pop = Json::array();
  for (const BrainIndividual& ind : st.population)
    pop.push_back(Json{{"weights", ind.weights},
                       {"evaluated", ind.evaluated},
                       {"evaluated_check_time", ind.evaluated_check_time},
                       {"result", result_json(ind.result)}});
  Json history = Json::array();
  for (const TrainGenerationStats& g : st.history) history.push_back(stats_json(g));
  const Json doc{{"format", kFormat},
                 {"version", kBrainCheckpointVersion},
                 {"course_hash", hash},
                 {"dof", st.dof},
                 {"hidden", st.hidden},
                 {"settings", settings_json(st.settings)},
                 {"generation", st.generation},
                 {"check_time", st.check_time},
                 {"population", std::move(pop)},
                 {"history", std::move(history)}};
  return doc.dump() + "\n";
}

TrainState train_checkpoint_from_json_text(const std::string& text, const std::string& source, uint64_t* hash) {
  const Json parsed = parse_json_document(text, source);
  const Field doc(parsed, source);
  doc.format_and_version(kFormat, 2, kBrainCheckpointVersion);
  TrainState st;
  st.settings = settings_from(doc["settings"]);
  const std::string problem = validate_train_settings(st.settings);
  // problem is "FIELD: what": the message reads "SOURCE: settings.FIELD: what".
  if (!problem.empty()) doc["settings"].fail_member(problem);
  if (hash) *hash = doc["course_hash"].unsigned_integer();
  st.dof = doc["dof"].integer(1, 10000);
  st.hidden = doc["hidden"].integer(1, kMaxHiddenUnits);
  st.generation = doc["generation"].integer(-1, st.settings.generations - 1);
  st.check_time = doc["check_time"].number(0.0, 1e12);
  const size_t weights = NetworkShape{st.dof, st.hidden, st.settings.layout}.weight_count();
  const Field pop = doc["population"];
  const size_t n = pop.array_size(0, size_t(st.settings.population), "individuals");
  if (st.generation >= 0 && n != size_t(st.settings.population))
    pop.fail(std::to_string(n) + " individuals, settings.population is " + std::to_string(st.settings.population));
  for (size_t i = 0; i < n; ++i) {
    const Field e = pop[i];
    BrainIndividual ind;
    const Field w = e["weights"];
    w.array_size(weights, weights, "weights");
    ind.weights.resize(weights);
    for (size_t k = 0; k < weights; ++k) ind.weights[k] = w[k].number(-kMaxBrainWeight, kMaxBrainWeight);
    ind.evaluated = e["evaluated"].boolean();
    ind.evaluated_check_time = e["evaluated_check_time"].number();
    ind.result = result_from(e["result"]);
    st.population.push_back(std::move(ind));
  }
  const Field history = doc["history"];
  const size_t h = history.array_size(0, 1000000, "rows");
  if (h != size_t(st.generation + 1))
    history.fail(std::to_string(h) + " rows for " + std::to_string(st.generation + 1) + " completed generations");
  for (size_t i = 0; i < h; ++i) st.history.push_back(stats_from(history[i]));
  return st;
}

TrainState load_train_checkpoint(const std::string& file, uint64_t* hash) {
  return train_checkpoint_from_json_text(read_file(file), file, hash);
}

std::string train_generations_csv(const std::vector<TrainGenerationStats>& history) {
  std::string out = std::string(kTrainCsvHeader) + "\n";
  for (const TrainGenerationStats& g : history) {
    out += std::to_string(g.generation) + "," + number_text(g.best) + "," + number_text(g.mean) + "," +
           number_text(g.median) + "," + std::to_string(g.normal) + "," + std::to_string(g.heading_failures) + "," +
           std::to_string(g.blowups) + "," + number_text(g.check_time) + "," + number_text(g.best_mean_distance_bl) +
           "," + number_text(g.best_progress) + "," + std::to_string(g.evaluations) + "," + std::to_string(g.stayed) +
           "\n";
  }
  return out;
}

BrainRecord best_brain_record(const TrainState& st, const std::string& name, const std::string& trained_on) {
  const BrainIndividual& best = st.saved();
  BrainRecord r;
  r.name = name;
  r.hidden = st.hidden;
  if (st.settings.layout != BrainLayout::Paper) r.layout = layout_name(st.settings.layout);
  r.weights = best.weights;
  r.trained_on = trained_on;
  r.fitness = best.result.fitness;
  return r;
}

int find_brain(const Creature& c, const std::string& name) {
  for (size_t i = 0; i < c.brains.size(); ++i)
    if (c.brains[i].name == name) return int(i);
  return -1;
}

Creature creature_with_brain(Creature base, const BrainRecord& brain) {
  const int i = find_brain(base, brain.name);
  if (i >= 0) base.brains[size_t(i)] = brain;
  else base.brains.push_back(brain);
  return base;
}

void write_train_files(const std::string& dir, const TrainState& st, uint64_t hash, const Creature& base,
                       const std::string& brain_name, const std::string& trained_on) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(input_message(dir, "", "cannot create the directory: " + ec.message()));
  write_file_atomic(dir + "/checkpoint.json", train_checkpoint_to_json_text(st, hash));
  write_file_atomic(dir + "/generations.csv", train_generations_csv(st.history));
  if (!st.population.empty() && st.generation >= 0)
    save_creature(dir + "/best.creature.json",
                  creature_with_brain(base, best_brain_record(st, brain_name, trained_on)));
}

}  // namespace evo
