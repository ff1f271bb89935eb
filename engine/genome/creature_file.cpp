#include "genome/creature_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_parse.h"
#include "genome/genome_edit.h"
#include "genome/limits.h"
#include "genome/operators.h"
#include "sim/water.h"

namespace evo {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "evoquarium-creature";
// A creature file is a few kilobytes; a few brains of a 10-link body stay far below this.
constexpr size_t kMaxFileBytes = 8u << 20;
constexpr int kMaxBrains = 64;
constexpr int kMaxHidden = 4096;
constexpr size_t kMaxWeights = 1u << 20;

std::string in_quotes(const std::string& s) {
  std::string q(1, '"');
  q += printable(s, 40);
  q += '"';
  return q;
}

// Reads typed fields out of the parsed document; every failure names the file and the field.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(input_message(file_, field, problem));
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const Json& field(const Json& obj, const char* key, const std::string& path) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing");
    return *it;
  }

  void expect_type(const Json& v, Json::value_t type, const std::string& at) const {
    const bool ok = type == Json::value_t::number_float ? v.is_number() : v.type() == type;
    if (!ok) {
      const char* want = type == Json::value_t::number_float ? "a number"
                         : type == Json::value_t::string     ? "a string"
                         : type == Json::value_t::boolean    ? "true or false"
                         : type == Json::value_t::array      ? "an array"
                                                             : "an object";
      fail(at, std::string("must be ") + want + ", not " + (v.is_number() ? "a number" : v.type_name()));
    }
  }

  // Fields of an object: the expected ones, no others (a misspelt key would otherwise be
  // silently ignored and the real one reported missing, or worse, defaulted).
  void only_fields(const Json& obj, const std::string& path, std::initializer_list<const char*> known) const {
    for (const auto& [k, v] : obj.items()) {
      bool found = false;
      for (const char* name : known) found = found || k == name;
      if (!found) fail(join(path, printable(k, 40)), "unknown field");
    }
  }

  const Json& object(const Json& v, const std::string& at) const {
    expect_type(v, Json::value_t::object, at);
    return v;
  }

  double number(const Json& v, const std::string& at) const {
    expect_type(v, Json::value_t::number_float, at);
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(at, "must be a finite number");
    return d;
  }
  double number(const Json& obj, const char* key, const std::string& path) const {
    return number(field(obj, key, path), join(path, key));
  }

  int integer(const Json& obj, const char* key, const std::string& path, int lo, int hi) const {
    const std::string at = join(path, key);
    const Json& v = field(obj, key, path);
    if (!v.is_number_integer())
      fail(at, v.is_number() ? "must be a whole number" : "must be a whole number, not " + std::string(v.type_name()));
    // Unsigned values beyond int64 and huge signed ones are both out of range.
    const bool big = v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max());
    const int64_t i = big ? std::numeric_limits<int64_t>::max() : v.get<int64_t>();
    if (i < lo || i > hi)
      fail(at, (big ? v.dump() : std::to_string(i)) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "]");
    return int(i);
  }

  bool boolean(const Json& obj, const char* key, const std::string& path) const {
    const Json& v = field(obj, key, path);
    expect_type(v, Json::value_t::boolean, join(path, key));
    return v.get<bool>();
  }

  std::string string(const Json& obj, const char* key, const std::string& path) const {
    const Json& v = field(obj, key, path);
    expect_type(v, Json::value_t::string, join(path, key));
    return v.get<std::string>();
  }

  const Json& array(const Json& obj, const char* key, const std::string& path, size_t lo, size_t hi,
                    const char* what) const {
    const std::string at = join(path, key);
    const Json& v = field(obj, key, path);
    expect_type(v, Json::value_t::array, at);
    if (v.size() < lo || v.size() > hi)
      fail(at, std::to_string(v.size()) + " " + what + ", need " +
                   (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)));
    return v;
  }

 private:
  std::string file_;
};

MotorProgram read_motor(const Reader& r, const Json& v, const std::string& at) {
  r.only_fields(r.object(v, at), at, {"points", "phase"});
  MotorProgram m;
  const Json& pts = r.array(v, "points", at, kMinControlPoints, kMaxControlPoints, "points");
  m.curve.count = int(pts.size());
  m.curve.points.fill(0.0);
  for (size_t j = 0; j < pts.size(); ++j)
    m.curve.points[j] = r.number(pts[j], at + ".points[" + std::to_string(j) + "]");
  m.phase = r.number(v, "phase", at);
  return m;
}

NodeGene read_node(const Reader& r, const Json& v, const std::string& at) {
  r.only_fields(r.object(v, at), at,
                {"length", "radius", "joint", "joint_range", "recursion_limit", "motors", "copy_phase"});
  NodeGene n;
  n.length = r.number(v, "length", at);
  n.radius = r.number(v, "radius", at);
  const std::string joint = r.string(v, "joint", at);
  if (!parse_joint_type(joint, &n.joint)) r.fail(at + ".joint", in_quotes(joint) + " is not " + joint_type_choices());
  // Both degrees of freedom are stored even for a hinge, so a mutation to a universal joint
  // finds its second controller where it was.
  const Json& range = r.array(v, "joint_range", at, 2, 2, "values");
  for (size_t k = 0; k < 2; ++k) n.joint_range[k] = r.number(range[k], at + ".joint_range[" + std::to_string(k) + "]");
  n.recursion_limit = r.integer(v, "recursion_limit", at, limits::kMinRecursion, limits::kMaxRecursion);
  const Json& motors = r.array(v, "motors", at, 2, 2, "motors");
  for (size_t k = 0; k < 2; ++k) n.motor[k] = read_motor(r, motors[k], at + ".motors[" + std::to_string(k) + "]");
  // Optional: files from before the wave gene have none, and mean 0.
  if (v.contains("copy_phase")) n.copy_phase = r.number(v, "copy_phase", at);
  return n;
}

EdgeGene read_edge(const Reader& r, const Json& v, const std::string& at, int node_count) {
  r.only_fields(
      r.object(v, at), at,
      {"from", "to", "attach", "theta", "phi", "delta", "length_scale", "radius_scale", "reflect", "terminal_only"});
  EdgeGene e;
  e.from = r.integer(v, "from", at, 0, node_count - 1);
  e.to = r.integer(v, "to", at, 0, node_count - 1);
  e.attach = r.number(v, "attach", at);
  e.theta = r.number(v, "theta", at);
  e.phi = r.number(v, "phi", at);
  e.delta = r.number(v, "delta", at);
  e.length_scale = r.number(v, "length_scale", at);
  e.radius_scale = r.number(v, "radius_scale", at);
  e.reflect = r.boolean(v, "reflect", at);
  e.terminal_only = r.boolean(v, "terminal_only", at);
  return e;
}

Genome read_genome(const Reader& r, const Json& v) {
  const std::string at = "genome";
  r.only_fields(r.object(v, at), at, {"root", "period", "phase_offsets", "nodes", "edges"});
  Genome g;
  const Json& nodes = r.array(v, "nodes", at, 1, limits::kMaxNodes, "nodes");
  const Json& edges = r.array(v, "edges", at, 0, limits::kMaxEdges, "edges");
  const int n = int(nodes.size());
  g.root = r.integer(v, "root", at, 0, n - 1);
  g.period = r.number(v, "period", at);
  g.phase_offsets = r.boolean(v, "phase_offsets", at);
  for (int i = 0; i < n; ++i)
    g.nodes.push_back(read_node(r, nodes[size_t(i)], at + ".nodes[" + std::to_string(i) + "]"));
  for (size_t i = 0; i < edges.size(); ++i)
    g.edges.push_back(read_edge(r, edges[i], at + ".edges[" + std::to_string(i) + "]", n));
  // Types are right; now every range, reachability and the 3-10 links of the body.
  if (const std::string problem = validate_genome(g); !problem.empty()) r.fail("", "genome." + problem);
  return g;
}

BrainRecord read_brain(const Reader& r, const Json& v, const std::string& at) {
  r.only_fields(r.object(v, at), at, {"name", "hidden", "layout", "weights", "trained_on", "fitness"});
  BrainRecord b;
  b.name = r.string(v, "name", at);
  if (b.name.empty()) r.fail(at + ".name", "must not be empty");
  b.hidden = r.integer(v, "hidden", at, 0, kMaxHidden);
  if (v.contains("layout")) b.layout = r.string(v, "layout", at);  // absent: the paper's
  const Json& w = r.array(v, "weights", at, 0, kMaxWeights, "weights");
  b.weights.reserve(w.size());
  for (size_t i = 0; i < w.size(); ++i) b.weights.push_back(r.number(w[i], at + ".weights[" + std::to_string(i) + "]"));
  b.trained_on = r.string(v, "trained_on", at);
  b.fitness = r.number(v, "fitness", at);
  return b;
}

// Pretty printing with arrays of plain values on one line ("points": [1.0, -0.5, -0.5]), so
// a creature stays short enough to read and edit by hand. Scalars use nlohmann's dump: the
// shortest text that reads back as the same double.
void write_pretty(const Json& v, int indent, std::string& out) {
  const std::string pad(size_t(indent + 2), ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    size_t i = 0;
    for (const auto& [k, x] : v.items()) {
      out += pad;
      out += Json(k).dump();
      out += ": ";
      write_pretty(x, indent + 2, out);
      out += ++i < v.size() ? ",\n" : "\n";
    }
    out.append(size_t(indent), ' ');
    out += '}';
  } else if (v.is_array() && !v.empty() &&
             !std::all_of(v.begin(), v.end(), [](const Json& x) { return x.is_primitive(); })) {
    out += "[\n";
    for (size_t i = 0; i < v.size(); ++i) {
      out += pad;
      write_pretty(v[i], indent + 2, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out.append(size_t(indent), ' ');
    out += ']';
  } else if (v.is_array()) {
    out += '[';
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      out += v[i].dump();
    }
    out += ']';
  } else {
    out += v.dump();
  }
}

Json motor_json(const MotorProgram& m) {
  Json points = Json::array();
  for (int j = 0; j < m.curve.count; ++j) points.push_back(m.curve.points[size_t(j)]);
  return Json{{"points", points}, {"phase", m.phase}};
}

}  // namespace

Creature creature_from_json_text(const std::string& text, const std::string& source_name) {
  const Reader r(source_name);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) r.fail("", "file is empty");
  JsonParseResult parsed = parse_json_guarded(text);
  if (!parsed.ok) r.fail(parsed.field, parsed.problem);
  const Json& doc = parsed.value;
  if (!doc.is_object())
    r.fail("", std::string("not a creature file: the top level is ") + doc.type_name() + ", not an object");

  // Format and version first: a different file kind or a newer version should say so, not
  // report the first field this version does not know.
  const std::string format = r.string(doc, "format", "");
  if (format != kFormat) r.fail("format", in_quotes(format) + " is not " + in_quotes(kFormat));
  const int version = r.integer(doc, "version", "", std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  if (version != kCreatureFormatVersion)
    r.fail("version", std::to_string(version) + " is not supported (this program reads version " +
                          std::to_string(kCreatureFormatVersion) + ")");
  r.only_fields(doc, "", {"format", "version", "name", "fitness", "physics", "drag", "genome", "brains"});

  Creature c;
  c.name = r.string(doc, "name", "");
  c.fitness = r.number(doc, "fitness", "");
  // A file without "physics" was bred under the servo physics, and one without "drag" in its
  // default water then, crossflow; a muscle file without "drag" in the drag-only water, before
  // the reactive one: such files swim exactly as they were bred (docs/formats.md).
  c.physics = Physics::Servo;
  c.drag = DragModel::CrossFlow;
  if (doc.contains("physics")) {
    const std::string physics = r.string(doc, "physics", "");
    if (!parse_physics(physics, &c.physics)) r.fail("physics", in_quotes(physics) + " is not \"muscle\" or \"servo\"");
    if (c.physics == Physics::Muscle) c.drag = DragModel::Water;
  }
  if (doc.contains("drag")) {
    const std::string drag = r.string(doc, "drag", "");
    if (!parse_drag_model(drag, &c.drag)) r.fail("drag", in_quotes(drag) + " is not " + drag_model_choices());
    const WaterModel& water = water_model(c.drag);
    if (c.physics == Physics::Muscle && !water.muscle)
      r.fail("drag", in_quotes(drag) + " is a servo-era water; muscle physics swims in " + water_choices());
    if (c.physics == Physics::Servo && !water.servo) r.fail("drag", in_quotes(drag) + " needs \"physics\": \"muscle\"");
  }
  c.genome = read_genome(r, r.field(doc, "genome", ""));
  // Brains are optional: a stage-1 creature has none yet.
  if (doc.contains("brains")) {
    const Json& brains = r.array(doc, "brains", "", 0, kMaxBrains, "brains");
    for (size_t i = 0; i < brains.size(); ++i) {
      const std::string at = "brains[" + std::to_string(i) + "]";
      BrainRecord b = read_brain(r, brains[i], at);
      for (size_t k = 0; k < c.brains.size(); ++k)
        if (c.brains[k].name == b.name)
          r.fail(at + ".name", in_quotes(b.name) + " is already the name of brains[" + std::to_string(k) + "]");
      c.brains.push_back(std::move(b));
    }
  }
  return c;
}

Creature load_creature(const std::string& path) {
  return creature_from_json_text(read_file(path, kMaxFileBytes), path);
}

nlohmann::ordered_json creature_to_json(const Creature& c) {
  const Genome& g = c.genome;
  Json nodes = Json::array();
  for (const NodeGene& n : g.nodes) {
    nodes.push_back(Json{{"length", n.length},
                         {"radius", n.radius},
                         {"joint", joint_type_name(n.joint)},
                         {"joint_range", {n.joint_range[0], n.joint_range[1]}},
                         {"recursion_limit", n.recursion_limit},
                         {"motors", {motor_json(n.motor[0]), motor_json(n.motor[1])}}});
    // Written only when set, so files from before the wave gene read and write back unchanged.
    if (n.copy_phase != 0.0) nodes.back()["copy_phase"] = n.copy_phase;
  }
  Json edges = Json::array();
  for (const EdgeGene& e : g.edges)
    edges.push_back(Json{{"from", e.from},
                         {"to", e.to},
                         {"attach", e.attach},
                         {"theta", e.theta},
                         {"phi", e.phi},
                         {"delta", e.delta},
                         {"length_scale", e.length_scale},
                         {"radius_scale", e.radius_scale},
                         {"reflect", e.reflect},
                         {"terminal_only", e.terminal_only}});
  Json brains = Json::array();
  for (const BrainRecord& b : c.brains) {
    Json brain{{"name", b.name}, {"hidden", b.hidden}};
    if (!b.layout.empty()) brain["layout"] = b.layout;  // absent: the paper's (older files)
    brain["weights"] = b.weights;
    brain["trained_on"] = b.trained_on;
    brain["fitness"] = b.fitness;
    brains.push_back(std::move(brain));
  }
  Json doc{{"format", kFormat}, {"version", kCreatureFormatVersion}, {"name", c.name}, {"fitness", c.fitness}};
  if (c.physics == Physics::Servo) {  // byte for byte as servo-era files were written
    if (c.drag != DragModel::CrossFlow) doc["drag"] = drag_model_name(c.drag);
  } else {
    doc["physics"] = physics_name(c.physics);
    doc["drag"] = drag_model_name(c.drag);
  }
  doc["genome"] = Json{
      {"root", g.root}, {"period", g.period}, {"phase_offsets", g.phase_offsets}, {"nodes", nodes}, {"edges", edges}};
  doc["brains"] = brains;
  return doc;
}

std::string creature_to_json_text(const Creature& c) {
  std::string text;
  write_pretty(creature_to_json(c), 0, text);
  text += '\n';
  return text;
}

void save_creature(const std::string& path, const Creature& c) {
  // Never write a file that load_creature would refuse: the text is read back first (a few
  // kilobytes; the loader's checks then need no second copy here). A non-finite number is
  // written by nlohmann as null, which the loader reports as the wrong type.
  const std::string text = creature_to_json_text(c);
  try {
    creature_from_json_text(text, path);
  } catch (const InputError& e) {
    throw InputError(std::string("cannot save: ") + e.what());
  }
  write_file_atomic(path, text);
}

}  // namespace evo
