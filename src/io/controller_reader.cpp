#include "freefloat/io/controller_reader.hpp"

#include "freefloat/io/scenario.hpp"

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

SpatialForceFeedbackConfig readSpatialForceFeedback(const ConfigReader& r) {
  r.expectKeys({"law", "platform_joints", "force", "torque", "posture", "com", "velocity_filter", "damping",
                "sensor_deflection", "speed_guard"});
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
  return c;
}

}  // namespace freefloat
