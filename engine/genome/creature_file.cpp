#include "genome/creature_file.h"

#include <algorithm>
#include <optional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"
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

using Field = JsonField<Json>;

MotorProgram read_motor(const Field& v) {
  v.only_fields({"points", "phase"});
  MotorProgram m;
  const Field points = v["points"];
  m.curve.count = int(points.array_size(kMinControlPoints, kMaxControlPoints, "points"));
  m.curve.points.fill(0.0);
  for (size_t j = 0; j < size_t(m.curve.count); ++j) m.curve.points[j] = points[j].number();
  m.phase = v["phase"].number();
  return m;
}

NodeGene read_node(const Field& v) {
  v.only_fields({"length", "radius", "joint", "joint_range", "recursion_limit", "motors", "copy_phase"});
  NodeGene n;
  n.length = v["length"].number();
  n.radius = v["radius"].number();
  const std::string joint = v["joint"].string();
  if (!parse_joint_type(joint, &n.joint)) v["joint"].fail(in_quotes(joint) + " is not " + joint_type_choices());
  // Both degrees of freedom are stored even for a hinge, so a mutation to a universal joint
  // finds its second controller where it was.
  const Field range = v["joint_range"];
  range.array_size(2, 2, "values");
  for (size_t k = 0; k < 2; ++k) n.joint_range[k] = range[k].number();
  n.recursion_limit = v["recursion_limit"].integer(limits::kMinRecursion, limits::kMaxRecursion);
  const Field motors = v["motors"];
  motors.array_size(2, 2, "motors");
  for (size_t k = 0; k < 2; ++k) n.motor[k] = read_motor(motors[k]);
  // Optional: files from before the wave gene have none, and mean 0.
  if (const std::optional<Field> copy_phase = v.find("copy_phase")) n.copy_phase = copy_phase->number();
  return n;
}

EdgeGene read_edge(const Field& v, int node_count) {
  v.only_fields(
      {"from", "to", "attach", "theta", "phi", "delta", "length_scale", "radius_scale", "reflect", "terminal_only"});
  EdgeGene e;
  e.from = v["from"].integer(0, node_count - 1);
  e.to = v["to"].integer(0, node_count - 1);
  e.attach = v["attach"].number();
  e.theta = v["theta"].number();
  e.phi = v["phi"].number();
  e.delta = v["delta"].number();
  e.length_scale = v["length_scale"].number();
  e.radius_scale = v["radius_scale"].number();
  e.reflect = v["reflect"].boolean();
  e.terminal_only = v["terminal_only"].boolean();
  return e;
}

Genome read_genome(const Field& v) {
  v.only_fields({"root", "period", "phase_offsets", "nodes", "edges"});
  Genome g;
  const Field nodes = v["nodes"];
  const Field edges = v["edges"];
  const int n = int(nodes.array_size(1, limits::kMaxNodes, "nodes"));
  const size_t edge_count = edges.array_size(0, limits::kMaxEdges, "edges");
  g.root = v["root"].integer(0, n - 1);
  g.period = v["period"].number();
  g.phase_offsets = v["phase_offsets"].boolean();
  for (int i = 0; i < n; ++i) g.nodes.push_back(read_node(nodes[size_t(i)]));
  for (size_t i = 0; i < edge_count; ++i) g.edges.push_back(read_edge(edges[i], n));
  // Types are right; now every range, reachability and the 3-10 links of the body.
  if (const std::string problem = validate_genome(g); !problem.empty()) v.fail_member(problem);
  return g;
}

BrainRecord read_brain(const Field& v) {
  v.only_fields({"name", "hidden", "layout", "weights", "trained_on", "fitness"});
  BrainRecord b;
  b.name = v["name"].string();
  if (b.name.empty()) v["name"].fail("must not be empty");
  b.hidden = v["hidden"].integer(0, kMaxHidden);
  if (const std::optional<Field> layout = v.find("layout")) b.layout = layout->string();  // absent: the paper's
  const Field weights = v["weights"];
  const size_t count = weights.array_size(0, kMaxWeights, "weights");
  b.weights.reserve(count);
  for (size_t i = 0; i < count; ++i) b.weights.push_back(weights[i].number());
  b.trained_on = v["trained_on"].string();
  b.fitness = v["fitness"].number();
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
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(input_message(source_name, "", "file is empty"));
  const Json parsed = parse_json_document(text, source_name);
  const Field doc(parsed, source_name);
  if (!parsed.is_object())
    doc.fail(std::string("not a creature file: the top level is ") + parsed.type_name() + ", not an object");

  // Format and version first: a different file kind or a newer version should say so, not
  // report the first field this version does not know.
  doc.format_and_version(kFormat, kCreatureFormatVersion, kCreatureFormatVersion);
  doc.only_fields({"format", "version", "name", "fitness", "physics", "drag", "genome", "brains"});

  Creature c;
  c.name = doc["name"].string();
  c.fitness = doc["fitness"].number();
  // A file without "physics" was bred under the servo physics, and one without "drag" in its
  // default water then, crossflow; a muscle file without "drag" in the drag-only water, before
  // the reactive one: such files swim exactly as they were bred (docs/formats.md).
  c.physics = Physics::Servo;
  c.drag = DragModel::CrossFlow;
  if (const std::optional<Field> field = doc.find("physics")) {
    const std::string physics = field->string();
    if (!parse_physics(physics, &c.physics)) field->fail(in_quotes(physics) + " is not \"muscle\" or \"servo\"");
    if (c.physics == Physics::Muscle) c.drag = DragModel::Water;
  }
  if (const std::optional<Field> field = doc.find("drag")) {
    const std::string drag = field->string();
    if (!parse_drag_model(drag, &c.drag)) field->fail(in_quotes(drag) + " is not " + drag_model_choices());
    const WaterModel& water = water_model(c.drag);
    if (c.physics == Physics::Muscle && !water.muscle)
      field->fail(in_quotes(drag) + " is a servo-era water; muscle physics swims in " + water_choices());
    if (c.physics == Physics::Servo && !water.servo) field->fail(in_quotes(drag) + " needs \"physics\": \"muscle\"");
  }
  c.genome = read_genome(doc["genome"]);
  // Brains are optional: a stage-1 creature has none yet.
  if (const std::optional<Field> brains = doc.find("brains")) {
    const size_t count = brains->array_size(0, kMaxBrains, "brains");
    for (size_t i = 0; i < count; ++i) {
      const Field entry = (*brains)[i];
      BrainRecord b = read_brain(entry);
      for (size_t k = 0; k < c.brains.size(); ++k)
        if (c.brains[k].name == b.name)
          entry["name"].fail(in_quotes(b.name) + " is already the name of brains[" + std::to_string(k) + "]");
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
