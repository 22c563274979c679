#include <algorithm>
#include <cmath>

#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/controller_reader.hpp"
#include "freefloat/io/excitation_reader.hpp"
#include "freefloat/io/instruments_reader.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/script_reader.hpp"
#include "freefloat/io/urdf_compose.hpp"
#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/sim/csv_logger.hpp"
#include "freefloat/sim/simulation.hpp"

namespace freefloat {

namespace {

std::filesystem::path besideItsFile(const ConfigReader& r) { return r.existingFilePath(); }

std::vector<std::string> jointNames(const Model& m) {
  std::vector<std::string> names;
  for (int i = 1; i < m.nbodies(); ++i) names.push_back(m.joint(i).name);
  return names;
}

std::vector<std::string> bodyNames(const Model& m) {
  std::vector<std::string> names;
  for (const Frame& f : m.frames()) names.push_back(f.name);
  return names;
}

// An entry (a map key) that must name something of the model.
ConfigError unknownName(const ConfigReader& entry, const std::string& what, const std::string& name,
                        const std::vector<std::string>& valid, const std::string& urdf) {
  const auto suggestion = didYouMean(name, valid);
  return entry.error("no " + what + " '" + name + "' in " + urdf +
                         (suggestion ? " (did you mean '" + *suggestion + "'?)" : std::string()),
                     "a " + what + " of the URDF");
}

int oneDofJoint(const Model& m, const ConfigReader& entry, const std::string& name, const std::string& urdf) {
  const auto id = m.jointId(name);
  if (!id) throw unknownName(entry, "joint", name, jointNames(m), urdf);
  if (const Joint& j = m.joint(*id); j.isMimic())
    throw entry.error("joint '" + name + "' is a mimic of '" + m.joint(j.mimic->leader).name +
                          "' and has no coordinate of its own",
                      "an independent revolute or prismatic joint (the leader)");
  if (!m.joint(*id).isOneDof())
    throw entry.error("joint '" + name + "' is " + std::string(toString(m.joint(*id).type)),
                      "a revolute or prismatic joint");
  return *id;
}

DcMotorParameters readMotor(const ConfigReader& r) {
  r.expectKeys({"torque_constant", "resistance", "viscous_friction", "coulomb_friction", "voltage_limit",
                "current_limit"});
  DcMotorParameters m;
  m.torque_constant = r.at("torque_constant").positive("N m/A");
  m.resistance = r.at("resistance").positive("ohm");
  if (auto x = r.optional("viscous_friction")) m.viscous_friction = x->nonNegative("N m s/rad");
  if (auto x = r.optional("coulomb_friction")) m.coulomb_friction = x->nonNegative("N m");
  if (auto x = r.optional("voltage_limit")) m.voltage_limit = x->positive("V");
  if (auto x = r.optional("current_limit")) m.current_limit = x->positive("A");
  return m;
}

double efficiency(const ConfigReader& r) { return r.number(0.0, 1.0, "", /*open_lo=*/true); }

DcDrive readDrive(const ConfigReader& r,
                  const std::vector<std::pair<std::string, DcMotorParameters>>& motors) {
  r.expectKeys({"motor", "gearhead", "lead_screw"});
  DcDrive d;
  const ConfigReader motor = r.at("motor");
  if (motor.node().isScalar()) {
    const std::string name = motor.string();
    const auto it =
        std::find_if(motors.begin(), motors.end(), [&](const auto& m) { return m.first == name; });
    if (it == motors.end()) {
      std::vector<std::string> names;
      names.reserve(motors.size());
      for (const auto& m : motors) names.push_back(m.first);
      const auto suggestion = didYouMean(name, names);
      throw motor.error("no motor '" + name + "' in plant.motors" +
                            (suggestion ? " (did you mean '" + *suggestion + "'?)" : std::string()),
                        "the name of a motor defined under plant.motors, or a motor's parameters");
    }
    d.motor = it->second;
  } else {
    d.motor = readMotor(motor);
  }
  d.transmission = {1.0, 1.0};
  if (auto g = r.optional("gearhead")) {
    g->expectKeys({"ratio", "efficiency"});
    d.transmission = d.transmission * gearhead(g->at("ratio").positive(""), efficiency(g->at("efficiency")));
  }
  if (auto s = r.optional("lead_screw")) {
    s->expectKeys({"lead", "efficiency"});
    d.transmission = d.transmission * leadScrew(s->at("lead").positive("m"), efficiency(s->at("efficiency")));
  }
  return d;
}

Vector3 vector3(const ConfigReader& r) {
  const auto x = r.numbers(3);
  return {x[0], x[1], x[2]};
}

ThrusterSet readThrusters(const ConfigReader& r) {
  if (auto eight = r.optional("planar_eight")) {
    eight->expectKeys({"moment_arm", "height", "max_thrust"});
    return planarEightThrusters(eight->at("moment_arm").positive("m"), eight->at("height").number(),
                                eight->at("max_thrust").nonNegative("N"));
  }
  const ConfigReader list = r.at("list");
  std::vector<Thruster> thrusters;
  for (const ConfigReader& t : list.items()) {
    t.expectKeys({"position", "direction", "max_thrust"});
    const Vector3 d = vector3(t.at("direction"));
    if (std::abs(d.norm() - 1.0) > 1e-9)
      throw t.at("direction").error("is not a unit vector", "a unit direction");
    thrusters.push_back({vector3(t.at("position")), d, t.at("max_thrust").nonNegative("N")});
  }
  return ThrusterSet(std::move(thrusters));
}

// One value per sensor axis, each checked where it is written.
std::vector<double> perAxis(const ConfigReader& r, double (ConfigReader::*check)(const char*) const,
                            const char* unit) {
  std::vector<double> values;
  for (const ConfigReader& x : r.items()) values.push_back((x.*check)(unit));
  return values;
}

SensorJointsSpec readSensorJoints(const ConfigReader& r) {
  r.expectKeys({"name", "axes", "stiffness", "damping", "deflection", "load", "velocity", "body"});
  SensorJointsSpec s;
  if (auto n = r.optional("name")) s.name = n->string();
  for (const ConfigReader& a : r.at("axes").items())
    s.axes.push_back(a.choice({"x", "y", "z", "rx", "ry", "rz"}));
  s.stiffness = perAxis(r.at("stiffness"), &ConfigReader::positive, "N/m or N m/rad");
  s.damping = perAxis(r.at("damping"), &ConfigReader::nonNegative, "N s/m or N m s/rad");
  s.deflection = perAxis(r.at("deflection"), &ConfigReader::positive, "m or rad");
  s.load = perAxis(r.at("load"), &ConfigReader::nonNegative, "N or N m");
  s.velocity = perAxis(r.at("velocity"), &ConfigReader::nonNegative, "m/s or rad/s");
  const ConfigReader body = r.at("body");
  body.expectKeys({"mass", "center_of_mass", "inertia"});
  s.body_mass = body.at("mass").positive("kg");
  if (auto c = body.optional("center_of_mass")) s.body_center_of_mass = vector3(*c);
  const ConfigReader inertia = body.at("inertia");
  const std::size_t count = inertia.node().isSequence() ? inertia.node().items.size() : 0;
  if (count != 3 && count != 6)
    throw inertia.error(count == 0 ? "is not a list" : "has " + std::to_string(count) + " numbers",
                        "[ixx, iyy, izz] (principal, kg m^2) or [ixx, iyy, izz, ixy, ixz, iyz]");
  const auto I = inertia.numbers(static_cast<int>(count));
  s.body_inertia.diagonal() << I[0], I[1], I[2];
  if (count == 6) {
    s.body_inertia(0, 1) = s.body_inertia(1, 0) = I[3];
    s.body_inertia(0, 2) = s.body_inertia(2, 0) = I[4];
    s.body_inertia(1, 2) = s.body_inertia(2, 1) = I[5];
  }
  return s;
}

UrdfPart readPart(const ConfigReader& r, bool first) {
  r.expectKeys({"urdf", "prefix", "attach"});
  UrdfPart part;
  part.urdf = besideItsFile(r.at("urdf"));
  if (auto p = r.optional("prefix")) part.prefix = p->string();
  if (first) {
    if (r.has("attach"))
      throw r.at("attach").error("is set on the first part",
                                 "no attach: the first part's root link is the plant's root");
    return part;
  }
  const ConfigReader attach = r.at("attach");
  attach.expectKeys({"parent", "origin", "joint", "sensor"});
  part.parent = attach.at("parent").string();
  if (auto o = attach.optional("origin")) {
    o->expectKeys({"xyz", "rpy"});
    if (auto x = o->optional("xyz")) part.xyz = vector3(*x);
    if (auto x = o->optional("rpy")) part.rpy = vector3(*x);
  }
  if (auto j = attach.optional("joint")) part.joint = j->string();
  if (auto sensor = attach.optional("sensor")) {
    if (attach.has("joint"))
      throw attach.error("sets both joint and sensor",
                         "joint for a weld, or sensor (which names its own joints)");
    part.sensor = readSensorJoints(*sensor);
  }
  return part;
}

// The plant from plant.parts: s.urdf becomes the parts' file names joined by '+', for messages.
ComposedUrdf readParts(const ConfigReader& r, const std::string& robot_name, Scenario& s) {
  std::vector<UrdfPart> parts;
  const std::vector<ConfigReader> items = r.items();
  if (items.empty()) throw r.error("is empty", "a list of URDF parts, the plant's root part first");
  std::string names;
  for (std::size_t k = 0; k < items.size(); ++k) {
    parts.push_back(readPart(items[k], k == 0));
    names += (k == 0 ? "" : "+") + parts.back().urdf.filename().string();
  }
  s.urdf = names;
  try {
    return composeUrdf(parts, {s.root}, robot_name);
  } catch (const UrdfCompositionError& e) {
    if (!e.part) throw r.error(e.problem, e.expected);
    // Point at the deepest key of the part that the scenario wrote ("attach.sensor.name" may be a default).
    ConfigReader at = items[*e.part];
    std::string rest = e.key;
    while (!rest.empty()) {
      const std::size_t dot = rest.find('.');
      const std::string key = rest.substr(0, dot);
      const auto next = at.optional(key);
      if (!next) break;
      at = *next;
      rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
    }
    const std::string path = rest.empty() ? at.path() : at.path() + "." + rest;
    throw ConfigError(at.node().source, path, e.problem, e.expected);
  }
}

// Returns the plant's input names, from the Plant built to check the description.
std::vector<std::string> readPlant(const ConfigReader& r, Scenario& s) {
  r.expectKeys({"urdf", "parts", "name", "root", "gravity", "coulomb_width", "platform_tilt", "limit_stops",
                "motors", "drives", "thrusters", "sensor", "bodies", "space_robot"});
  if (auto root = r.optional("root")) s.root = parseRootJoint(root->choice({"fixed", "planar", "floating"}));
  // `urdf: ~` drops an included single URDF, so that a file can compose its plant instead.
  if (r.has("urdf") && r.has("parts"))
    throw r.error("sets both urdf and parts", "one of them (urdf: ~ drops an included urdf)");
  Model model;
  std::vector<std::string> generated_sensor;
  std::string urdf_name;  // as messages name the plant's URDF
  if (r.has("parts")) {
    ComposedUrdf composed = readParts(r.at("parts"), r.has("name") ? r.at("name").string() : "", s);
    model = std::move(composed.model);
    generated_sensor = std::move(composed.sensor_joints);
    urdf_name = s.urdf.string();
  } else {
    if (r.has("name"))
      throw r.at("name").error("is set for a single urdf",
                               "a name only with plant.parts (a URDF names its robot)");
    const ConfigReader urdf = r.at("urdf");
    s.urdf = besideItsFile(urdf);
    model = loadUrdf(s.urdf.string(), {s.root});
    urdf_name = urdf.string();
  }

  if (auto g = r.optional("gravity")) model = model.withGravity(vector3(*g));  // [0, 0, 0]: in orbit

  if (auto bodies = r.optional("bodies")) {
    for (const std::string& name : bodies->keys()) {
      const ConfigReader b = bodies->at(name);
      b.expectKeys({"mass", "scale"});
      const auto id = model.bodyId(name);
      if (!id || *id == 0) throw unknownName(b, "moving body", name, bodyNames(model), urdf_name);
      if (b.has("mass") == b.has("scale"))
        throw b.error("sets " + std::string(b.has("mass") ? "both" : "neither") + " of mass and scale",
                      "one of them");
      // Both scale m, m·c and Ī together: the CoM and the radii of gyration stay (the MSR's rule).
      const double factor =
          b.has("scale") ? b.at("scale").positive("") : b.at("mass").positive("kg") / model.inertia(*id).mass;
      const std::vector<std::string> one{name};
      model = withScaledBodies(model, one, factor);
    }
  }

  PlantDescription& d = s.plant;
  if (auto w = r.optional("coulomb_width")) {
    w->expectKeys({"rotary", "linear"});
    if (auto x = w->optional("rotary")) d.coulomb_width_rotary = x->nonNegative("rad/s");
    if (auto x = w->optional("linear")) d.coulomb_width_linear = x->nonNegative("m/s");
  }
  if (auto t = r.optional("platform_tilt")) d.platform_tilt = vector3(*t);
  if (auto stops = r.optional("limit_stops")) {
    stops->expectKeys({"enabled", "time_constant", "damping_ratio"});
    if (auto x = stops->optional("enabled")) d.limit_stops.enabled = x->choice({"true", "false"}) == "true";
    if (auto x = stops->optional("time_constant")) d.limit_stops.time_constant = x->positive("s");
    if (auto x = stops->optional("damping_ratio")) d.limit_stops.damping_ratio = x->nonNegative("");
  }
  if (auto sr = r.optional("space_robot")) {
    const auto id = model.bodyId(sr->string());
    if (!id || *id == 0) throw unknownName(*sr, "moving body", sr->string(), bodyNames(model), urdf_name);
    d.space_robot = sr->string();
  }

  std::vector<std::pair<std::string, DcMotorParameters>> motors;
  if (auto m = r.optional("motors"))
    for (const std::string& name : m->keys()) motors.emplace_back(name, readMotor(m->at(name)));
  if (auto drives = r.optional("drives")) {
    for (const std::string& joint : drives->keys()) {
      const ConfigReader entry = drives->at(joint);
      const Joint& j = model.joint(oneDofJoint(model, entry, joint, urdf_name));
      DcDrive drive = readDrive(entry, motors);
      if (j.hasRotor() && std::abs(j.gear_ratio - drive.transmission.ratio) > 1e-6 * j.gear_ratio)
        throw entry.error("the transmission's ratio " + std::to_string(drive.transmission.ratio) +
                              " differs from the joint's rotor gear_ratio " + std::to_string(j.gear_ratio) +
                              " in " + urdf_name,
                          "gearhead ratio × 2π/lead equal to the URDF's <freefloat:rotor gear_ratio>");
      d.drives.push_back({joint, drive});
    }
    // Inputs follow the URDF's coordinates, not the order in which (included) files name
    // the drives: u = [V of the first driven joint in q, ...].
    std::stable_sort(d.drives.begin(), d.drives.end(), [&model](const DriveSpec& a, const DriveSpec& b) {
      return model.joint(*model.jointId(a.joint)).idx_v < model.joint(*model.jointId(b.joint)).idx_v;
    });
  }
  if (auto t = r.optional("thrusters")) {
    t->expectKeys({"body", "planar_eight", "list"});
    const ConfigReader body = t->at("body");
    const auto id = model.bodyId(body.string());
    if (!id || *id == 0) throw unknownName(body, "moving body", body.string(), bodyNames(model), urdf_name);
    d.thruster_body = body.string();
    d.thrusters = readThrusters(*t);
  }
  if (auto sensor = r.optional("sensor")) {
    sensor->expectKeys({"joints"});
    for (const ConfigReader& j : sensor->at("joints").items()) {
      const int id = oneDofJoint(model, j, j.string(), urdf_name);
      if (!model.joint(id).compliance)
        throw j.error("joint '" + j.string() + "' has no <freefloat:compliance> in " + urdf_name,
                      "a compliant joint");
      d.sensor_joints.push_back(j.string());
    }
  } else {
    d.sensor_joints = generated_sensor;  // a sensor of plant.parts is the plant's sensor
  }
  d.model = std::move(model);
  try {
    return Plant(d).inputNames();  // the plant's own checks: the sensor joints' chain, counts
  } catch (const PlantError& e) {
    throw r.error(e.what());
  }
}

void readInputs(const ConfigReader& r, const std::vector<std::string>& names, Scenario& s) {
  for (const std::string& name : names) s.run.inputs.push_back({.name = name});
  for (const std::string& name : r.keys()) {
    const ConfigReader in = r.at(name);
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      const auto suggestion = didYouMean(name, names);
      std::string valid;
      for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw in.error("no input '" + name + "' on this plant" +
                         (suggestion ? " (did you mean '" + *suggestion + "'?)" : std::string()),
                     names.empty() ? "no inputs: the plant has no drive or thruster" : "one of " + valid);
    }
    in.expectKeys({"min", "max", "excitation"});
    InputSpec& spec = s.run.inputs[static_cast<std::size_t>(it - names.begin())];
    if (auto x = in.optional("min")) spec.min = x->number();
    if (auto x = in.optional("max")) spec.max = x->number();
    if (spec.min > spec.max) throw in.error("min > max", "min ≤ max");
    if (auto e = in.optional("excitation")) spec.excitation = readExcitation(*e);
  }
}

void readInitialState(const ConfigReader& r, Scenario& s) {
  r.expectKeys({"q", "v"});
  const Model& m = s.plant.model;  // q0, v0 start neutral and at rest (interpretScenario)
  for (const char* part : {"q", "v"}) {
    const auto section = r.optional(part);
    if (!section) continue;
    const bool is_q = part[0] == 'q';
    for (const std::string& name : section->keys()) {
      const ConfigReader entry = section->at(name);
      const auto id = m.jointId(name);
      if (!id) throw unknownName(entry, "joint", name, jointNames(m), s.urdf.filename().string());
      const Joint& j = m.joint(*id);
      if (j.isMimic())
        throw entry.error("joint '" + name + "' is a mimic of '" + m.joint(j.mimic->leader).name +
                              "' and has no coordinate of its own",
                          "the leader's " + std::string(part));
      const int n = is_q ? j.nq : j.nv;
      const std::vector<double> x = n == 1 ? std::vector<double>{entry.number()} : entry.numbers(n);
      for (int k = 0; k < n; ++k)
        (is_q ? s.run.q0 : s.run.v0)[(is_q ? j.idx_q : j.idx_v) + k] = x[static_cast<std::size_t>(k)];
    }
  }
}

void readSimulation(const ConfigReader& r, SimulationSpec& sim) {
  r.expectKeys({"duration", "control_period", "integrator", "step", "rtol", "atol", "hmax", "max_energy",
                "on_limit", "saturation_time"});
  if (auto x = r.optional("duration")) sim.duration = x->positive("s");
  if (auto x = r.optional("control_period")) sim.control_period = x->positive("s");
  if (auto x = r.optional("integrator"))
    sim.integrator.kind = parseIntegratorKind(x->choice({"rk4", "dopri5", "rosenbrock2", "ros2"}));
  if (auto x = r.optional("step")) sim.integrator.step = x->positive("s");
  if (auto x = r.optional("rtol")) sim.integrator.rtol = x->positive("");
  if (auto x = r.optional("atol")) sim.integrator.atol = x->positive("");
  if (auto x = r.optional("hmax")) sim.integrator.hmax = x->positive("s");
  if (auto x = r.optional("max_energy")) sim.max_energy = x->positive("J");
  if (auto x = r.optional("on_limit"))
    sim.on_limit =
        x->choice({"stop", "warn"}) == "stop" ? SimulationSpec::OnLimit::Stop : SimulationSpec::OnLimit::Warn;
  if (auto x = r.optional("saturation_time")) sim.saturation_time = x->positive("s");
  if (sim.duration < sim.control_period)
    throw r.error("duration is shorter than one control period", "duration ≥ control_period");
}

void readLog(const ConfigReader& r, Scenario& s) {
  r.expectKeys({"file", "period", "signals"});
  // A log is a result: it goes where the user runs, not beside the scenario.
  if (auto f = r.optional("file")) {
    s.run.log.file = f->string();
    if (const std::string problem = s.run.log.file.empty() ? "" : logFileProblem(s.run.log.file);
        !problem.empty())
      throw f->error("cannot be written: " + problem, "a file in an existing, writable folder");
  }
  if (auto p = r.optional("period")) {
    s.run.log.period = p->positive("s");
    const double ratio = s.run.log.period / s.run.simulation.control_period;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 1.0 - 1e-9)
      throw p->error("is not a whole multiple of simulation.control_period (" +
                         std::to_string(s.run.simulation.control_period) + " s)",
                     "a log period of k control periods");
  } else {
    s.run.log.period = s.run.simulation.control_period;
  }
  if (auto sig = r.optional("signals"))
    for (const ConfigReader& g : sig->items()) s.run.log.signals.push_back(g.string());
}

void readVisuals(const ConfigReader& r, Scenario& s) {
  const Model& m = s.plant.model;
  for (const std::string& body : r.keys()) {
    const ConfigReader v = r.at(body);
    if (!m.frameId(body)) throw unknownName(v, "link", body, bodyNames(m), s.urdf.filename().string());
    v.expectKeys({"mesh", "primitive", "size", "color", "scale"});
    VisualSpec spec{.body = body};
    if (auto mesh = v.optional("mesh")) spec.mesh = besideItsFile(*mesh).string();
    if (auto p = v.optional("primitive")) {
      spec.primitive = p->choice({"box", "cylinder", "sphere"});
      const int n = spec.primitive == "box" ? 3 : (spec.primitive == "cylinder" ? 2 : 1);
      spec.size = v.at("size").numbers(n);
      for (double x : spec.size)
        if (!(x > 0.0)) throw v.at("size").error("has a size that is not > 0", "positive sizes in m");
    }
    if (spec.mesh.empty() == spec.primitive.empty())
      throw v.error("sets " + std::string(spec.mesh.empty() ? "neither" : "both") + " of mesh and primitive",
                    "one of them");
    if (auto c = v.optional("color")) {
      const auto rgba = c->numbers(4);
      for (std::size_t k = 0; k < 4; ++k) {
        if (rgba[k] < 0.0 || rgba[k] > 1.0)
          throw c->error("has a component outside [0, 1]", "r, g, b, a in [0, 1]");
        spec.color[k] = rgba[k];
      }
    }
    if (auto sc = v.optional("scale")) spec.scale = sc->positive("");
    s.visuals.push_back(spec);
  }
}

void readInstruments(const ConfigReader& r, Scenario& s) {
  r.expectKeys({"seed", "wrench", "gauge", "encoders"});
  const Model& m = s.plant.model;
  InstrumentsDescription d;
  if (auto x = r.optional("seed")) d.seed = static_cast<std::uint64_t>(x->number(0.0, 9.0e15, ""));
  if ((r.has("wrench") || r.has("gauge")) && s.plant.sensor_joints.empty())
    throw r.error("has a sensor path but plant.sensor lists no joints",
                  "plant.sensor.joints for a wrench or gauge path");
  if (auto w = r.optional("wrench"))
    readChannelImperfections(*w, d.wrench.channels, d.wrench.misalignment_rpy, "N, N m");
  if (auto g = r.optional("gauge")) {
    GaugeImperfections imp;
    readChannelImperfections(*g, imp.channels, imp.misalignment_rpy, "V");
    d.gauge = GaugePathSpec{GaugeCalibration::mini40(), imp};
  }
  if (auto e = r.optional("encoders")) {
    for (const std::string& joint : e->keys()) {
      const ConfigReader entry = e->at(joint);
      oneDofJoint(m, entry, joint, s.urdf.filename().string());
      entry.expectKeys({"counts_per_unit", "counts_per_revolution", "gear_ratio", "lead", "offset"});
      const double offset = entry.has("offset") ? entry.at("offset").number() : 0.0;
      if (auto k = entry.optional("counts_per_unit")) {
        d.encoders.push_back({joint, Encoder(k->positive("counts per m or rad"), offset)});
        continue;
      }
      const double cpr = entry.at("counts_per_revolution").positive("counts");
      const double gear = entry.has("gear_ratio") ? entry.at("gear_ratio").positive("") : 1.0;
      d.encoders.push_back({joint, entry.has("lead")
                                       ? leadScrewEncoder(cpr, gear, entry.at("lead").positive("m"), offset)
                                       : rotaryEncoder(cpr, gear, offset)});
    }
  }
  s.instruments = std::move(d);
}

}  // namespace

Scenario interpretScenario(const ConfigNode& root, const std::filesystem::path& file) {
  const ConfigReader r(root, "");
  r.expectKeys({"name", "plant", "instruments", "inputs", "initial_state", "coordinates", "simulation", "log",
                "visual", "controller", "script", "script_allow_io", "script_budget"});
  Scenario s;
  s.file = file;
  if (auto n = r.optional("name")) s.name = n->string();
  const std::vector<std::string> input_names = readPlant(r.at("plant"), s);
  ConfigNode no_inputs;
  no_inputs.kind = ConfigNode::Kind::Map;
  no_inputs.source = root.source;
  readInputs(r.has("inputs") ? r.at("inputs") : ConfigReader(no_inputs, "inputs"), input_names, s);
  s.run.q0 = s.plant.model.neutralConfiguration();
  s.run.v0 = VectorX::Zero(s.plant.model.nv());
  if (auto st = r.optional("initial_state")) readInitialState(*st, s);
  if (auto c = r.optional("coordinates")) {
    c->expectKeys({"wrap"});
    for (const ConfigReader& j : c->at("wrap").items()) {
      const int id = oneDofJoint(s.plant.model, j, j.string(), s.urdf.filename().string());
      if (s.plant.model.joint(id).type != JointType::Revolute)
        throw j.error("is not revolute", "a revolute joint to wrap");
      s.run.wrapped.push_back(j.string());
    }
  }
  if (auto sim = r.optional("simulation")) readSimulation(*sim, s.run.simulation);
  if (auto log = r.optional("log")) readLog(*log, s);
  if (auto vis = r.optional("visual")) readVisuals(*vis, s);
  if (auto i = r.optional("instruments")) readInstruments(*i, s);
  s.script = readScenarioScript(r);
  if (auto c = r.optional("controller")) {
    if (!s.instruments)
      throw c->error("reads instruments the scenario does not have", "an `instruments` section");
    s.controllers = readControllers(*c, s.plant);
    // The names must be the plant's: each is built as the run will build it, against the same
    // context, so that a mistake is reported at its line in the file.
    const ControlContext context = controlContext(s.run, &*s.instruments);
    for (const ControllerSpec& spec : s.controllers) {
      try {
        (void)spec.build(context);
      } catch (const std::invalid_argument& e) {
        throw c->at(spec.kind).error(e.what());
      }
    }
  }
  return s;
}

Scenario loadScenario(const std::filesystem::path& path, std::span<const std::string> overrides) {
  ConfigNode root = loadConfigFile(path);
  for (const std::string& o : overrides) applyOverride(root, o);
  return interpretScenario(root, path);
}

PlantDescription loadPlantFile(const std::filesystem::path& path, std::span<const std::string> overrides) {
  return loadScenario(path, overrides).plant;
}

Scenario loadScenarioString(const std::string& text, const std::string& source,
                            const std::filesystem::path& base_dir, std::span<const std::string> overrides) {
  ConfigNode root = loadConfigString(text, source, base_dir);
  for (const std::string& o : overrides) applyOverride(root, o);
  return interpretScenario(root, "");
}

}  // namespace freefloat
