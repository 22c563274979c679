#include "freefloat/io/controller_reader.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/script_reader.hpp"
#include "freefloat/multibody/body_scaling.hpp"

namespace freefloat {

namespace {

PidGains readPid(const ConfigReader& r, std::initializer_list<const char*> keys) {
  r.expectKeys(keys);
  PidGains g;
  if (auto v = r.optional("kp")) g.kp = v->nonNegative("");
  if (auto v = r.optional("ki")) g.ki = v->nonNegative("");
  if (auto v = r.optional("kd")) g.kd = v->nonNegative("");
  if (auto v = r.optional("derivative_filter")) g.derivative_filter = v->nonNegative("s");
  return g;
}

}  // namespace

ForceFeedbackConfig readForceFeedback(const ConfigReader& r, double gravity) {
  r.expectKeys({"platform_joints", "force", "torque", "com", "tare"});
  ForceFeedbackConfig c;
  if (auto p = r.optional("platform_joints")) {
    const std::vector<ConfigReader> axes = p->items();
    if (axes.size() != 3)
      throw p->error("has " + std::to_string(axes.size()) + " joints", "[x, y, psi] joints");
    for (std::size_t k = 0; k < 3; ++k) {
      c.encoders[k] = axes[k].string();
      c.inputs[k] = "V:" + c.encoders[k];
    }
  }
  const ConfigReader force = r.at("force"), torque = r.at("torque");
  c.force = readPid(force, {"kp", "ki", "kd", "kii", "derivative_filter", "input_filter"});
  if (auto v = force.optional("kii")) c.force_kii = v->nonNegative("V/(N s^2)");
  c.torque = readPid(torque, {"kp", "ki", "kd", "kii", "derivative_filter", "input_filter"});
  if (auto v = torque.optional("kii")) c.torque_kii = v->nonNegative("V/(N m s^2)");
  if (auto v = force.optional("input_filter")) c.force_filter = v->nonNegative("s");
  if (auto v = torque.optional("input_filter")) c.torque_filter = v->nonNegative("s");
  if (auto t = r.optional("tare")) c.tare_samples = static_cast<int>(t->number(0, 1e6, "ticks"));
  if (auto com = r.optional("com")) {
    ComRegulatorConfig g;
    g.gains =
        readPid(*com, {"kp", "ki", "kd", "derivative_filter", "mass", "height", "output", "static_model"});
    if (auto o = com->optional("output"))
      g.output = o->choice({"voltage", "force"}) == "force" ? ComRegulatorConfig::Output::Force
                                                            : ComRegulatorConfig::Output::Voltage;
    if (auto v = com->optional("mass")) g.mass = v->nonNegative("kg");
    if (auto v = com->optional("height")) g.height = v->number();
    g.gravity = gravity;
    if (auto m = com->optional("static_model")) {
      // III.47 instead of the torques: the lab's static model of the SR and its joints' encoders.
      m->expectKeys({"plant", "joints"});
      const ConfigReader file = m->at("plant");
      const std::filesystem::path path = file.existingFilePath();
      try {
        g.static_model = loadPlantFile(path).model;
      } catch (const ConfigError&) {
        throw;
      } catch (const std::exception& e) {
        throw file.error(e.what());
      }
      for (const ConfigReader& j : m->at("joints").items()) g.static_model_joints.push_back(j.string());
    }
    c.com = g;
  }
  return c;
}

SpatialForceFeedbackConfig readSpatialForceFeedback(const ConfigReader& r,
                                                    std::initializer_list<const char*> extra_keys) {
  std::vector<const char*> keys{
      "law",     "platform_joints",   "force",       "torque", "posture", "com", "velocity_filter",
      "damping", "sensor_deflection", "speed_guard", "bias"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  r.expectKeys(keys);
  SpatialForceFeedbackConfig c;
  c.law = r.at("law").choice({"transpose_jacobian", "operational_space"}) == "operational_space"
              ? SpatialForceFeedbackConfig::Law::OperationalSpace
              : SpatialForceFeedbackConfig::Law::TransposeJacobian;
  if (auto p = r.optional("platform_joints"))
    for (const ConfigReader& j : p->items()) c.platform_joints.push_back(j.string());
  const ConfigReader force = r.at("force"), torque = r.at("torque");
  c.force = readPid(force, {"kp", "ki", "kd", "derivative_filter", "input_filter"});
  c.torque = readPid(torque, {"kp", "ki", "kd", "derivative_filter", "input_filter"});
  if (auto v = force.optional("input_filter")) c.force_filter = v->nonNegative("s");
  if (auto v = torque.optional("input_filter")) c.torque_filter = v->nonNegative("s");
  if (auto p = r.optional("posture")) {
    p->expectKeys({"kp", "kd"});
    if (auto v = p->optional("kp")) c.posture_kp = v->nonNegative("");
    if (auto v = p->optional("kd")) c.posture_kd = v->nonNegative("");
  }
  if (auto p = r.optional("com")) {
    p->expectKeys({"kp", "kd"});
    if (auto v = p->optional("kp")) c.com_kp = v->nonNegative("");
    if (auto v = p->optional("kd")) c.com_kd = v->nonNegative("");
  }
  if (auto g = r.optional("speed_guard")) {
    g->expectKeys({"margin", "brake_time"});
    if (auto v = g->optional("margin")) c.speed_margin = v->number(0.0, 1.0, "of the velocity limit");
    if (auto v = g->optional("brake_time")) c.speed_brake_time = v->positive("s");
  }
  if (auto v = r.optional("velocity_filter")) c.velocity_filter = v->nonNegative("s");
  if (auto v = r.optional("damping")) c.damping = v->nonNegative("");
  if (auto v = r.optional("sensor_deflection")) c.sensor_deflection = v->choice({"true", "false"}) == "true";
  if (auto b = r.optional("bias")) {
    const std::vector<double> x = b->numbers(6);
    c.bias = Eigen::Map<const Vector6>(x.data());
  }
  return c;
}

namespace {

// The lab's model of the testbed: the scenario's plant, or a plant file (`model`), with the
// bodies of `model_error` scaled (the MSR's rule: mass, first and second moments together).
PlantDescription labModel(const ConfigReader& r, const PlantDescription& plant) {
  PlantDescription lab = plant;
  if (auto m = r.optional("model")) {
    const std::filesystem::path path = m->existingFilePath();
    try {
      lab = loadPlantFile(path);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw m->error(e.what());
    }
  }
  if (auto e = r.optional("model_error")) {
    e->expectKeys({"bodies", "scale"});
    std::vector<std::string> bodies;
    for (const ConfigReader& b : e->at("bodies").items()) {
      const auto id = lab.model.bodyId(b.string());
      if (!id || *id == 0) throw b.error("no moving body '" + b.string() + "' in the lab's model");
      bodies.push_back(b.string());
    }
    lab.model = withScaledBodies(lab.model, bodies, e->at("scale").positive(""));
  }
  return lab;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// III.31's q_D, q̇_D, q̈_D from a `freefloat run` log of the free-floating model: for each
// testbed coordinate, the logged /q/ signal named in `coordinates` and its /v/ twin; q̈_D by
// central differences of q̇_D (one-sided at the ends). The log's period is the reference's.
std::shared_ptr<const ReferenceTrajectory> readReferenceLog(const ConfigReader& r) {
  r.expectKeys({"log", "coordinates"});
  const ConfigReader file = r.at("log");
  const std::filesystem::path path = file.existingFilePath();
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw file.error("is empty", "a log written by freefloat run");
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> header = splitCsvLine(line);
  for (std::size_t k = 0; k < header.size(); ++k) column[header[k].substr(0, header[k].find('['))] = k;
  if (column.count("time") == 0)
    throw file.error("has no time[s] column", "a log written by freefloat run (docs/properties.md)");
  const ConfigReader coordinates = r.at("coordinates");
  auto ref = std::make_shared<ReferenceTrajectory>();
  std::vector<std::size_t> q_columns, v_columns;
  for (const std::string& joint : coordinates.keys()) {
    const ConfigReader signal = coordinates.at(joint);
    const std::string q = signal.string();
    if (q.rfind("/q/", 0) != 0) throw signal.error("is '" + q + "'", "a /q/... signal of the log");
    const std::string v = "/v/" + q.substr(3);
    for (const std::string& name : {q, v})
      if (column.count(name) == 0)
        throw signal.error("the log has no column " + name,
                           "a signal the log holds (log.signals: [/q/**, /v/**])");
    ref->coordinates.push_back(joint);
    q_columns.push_back(column[q]);
    v_columns.push_back(column[v]);
  }
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != header.size())
      throw file.error("row " + std::to_string(rows.size() + 2) + " has " + std::to_string(cells.size()) +
                       " cells, the header " + std::to_string(header.size()));
    std::vector<double> row;
    row.reserve(cells.size());
    for (const std::string& c : cells) row.push_back(std::stod(c));
    t.push_back(row[column["time"]]);
    rows.push_back(std::move(row));
  }
  if (rows.size() < 3) throw file.error("has fewer than 3 rows", "a log of the reference run");
  ref->period = t[1] - t[0];
  const auto n = static_cast<Eigen::Index>(rows.size()), m = static_cast<Eigen::Index>(q_columns.size());
  ref->q.resize(n, m);
  ref->v.resize(n, m);
  ref->a.resize(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < m; ++k) {
      ref->q(i, k) = rows[i][q_columns[k]];
      ref->v(i, k) = rows[i][v_columns[k]];
    }
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index lo = std::max<Eigen::Index>(i - 1, 0), hi = std::min<Eigen::Index>(i + 1, n - 1);
    ref->a.row(i) = (ref->v.row(hi) - ref->v.row(lo)) / (static_cast<double>(hi - lo) * ref->period);
  }
  return ref;
}

ControllerSpec readForceFeedbackSpec(const ConfigReader& r, const PlantDescription& plant) {
  return forceFeedbackSpec(readForceFeedback(r, plant.model.gravity().norm()));
}

ControllerSpec readJointServo(const ConfigReader& r, const PlantDescription&) {
  r.expectKeys({"targets", "kp", "kd"});
  std::vector<JointTarget> targets;
  const ConfigReader t = r.at("targets");
  for (const std::string& joint : t.keys()) targets.push_back({joint, t.at(joint).number()});
  return jointServoSpec(std::move(targets), r.at("kp").nonNegative("V/rad"),
                        r.at("kd").nonNegative("V s/rad"));
}

ControllerSpec readComputedTorque(const ConfigReader& r, const PlantDescription& plant) {
  r.expectKeys({"kp", "kd", "velocity_filter", "model", "model_error", "reference"});
  ComputedTorqueConfig c;
  c.kp = r.at("kp").nonNegative("1/s^2");
  c.kd = r.at("kd").nonNegative("1/s");
  if (auto v = r.optional("velocity_filter")) c.velocity_filter = v->nonNegative("s");
  return computedTorqueSpec(labModel(r, plant), readReferenceLog(r.at("reference")), c);
}

ControllerSpec readJointGravityCompensation(const ConfigReader& r, const PlantDescription& plant) {
  r.expectKeys({"joints", "model", "model_error"});
  std::vector<std::string> joints;
  for (const ConfigReader& j : r.at("joints").items()) joints.push_back(j.string());
  return jointGravityCompensationSpec(labModel(r, plant), std::move(joints));
}

ControllerSpec readLuaControllerSpec(const ConfigReader& r, const PlantDescription&) {
  return readLuaController(r);
}

ControllerSpec readSpatialForceFeedbackSpec(const ConfigReader& r, const PlantDescription& plant) {
  return spatialForceFeedbackSpec(labModel(r, plant), readSpatialForceFeedback(r, {"model", "model_error"}));
}

// The registry: one row per kind.
struct ControllerKind {
  const char* name;
  ControllerSpec (*read)(const ConfigReader&, const PlantDescription&);
};
constexpr std::array<ControllerKind, 6> kKinds{{
    {"force_feedback", readForceFeedbackSpec},
    {"joint_servo", readJointServo},
    {"computed_torque", readComputedTorque},
    {"joint_gravity_compensation", readJointGravityCompensation},
    {"spatial_force_feedback", readSpatialForceFeedbackSpec},
    {"lua", readLuaControllerSpec},
}};

}  // namespace

std::vector<std::string> controllerKinds() {
  std::vector<std::string> names;
  names.reserve(kKinds.size());
  for (const ControllerKind& k : kKinds) names.emplace_back(k.name);
  return names;
}

std::vector<ControllerSpec> readControllers(const ConfigReader& section, const PlantDescription& plant) {
  std::vector<ControllerSpec> specs;
  for (const std::string& key : section.keys()) {
    const auto kind =
        std::find_if(kKinds.begin(), kKinds.end(), [&](const ControllerKind& k) { return key == k.name; });
    if (kind == kKinds.end()) {
      const std::vector<std::string> names = controllerKinds();
      std::string valid;
      for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw section.at(key).error("no controller kind '" + key + "'", "one of " + valid);
    }
    specs.push_back(kind->read(section.at(key), plant));
  }
  return specs;
}

}  // namespace freefloat
