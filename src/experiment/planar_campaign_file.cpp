// The campaign file (docs/campaign.md): plants, model error, sets, timing and every gain.
#include "campaign_file.hpp"
#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/controller_reader.hpp"
#include "freefloat/io/instruments_reader.hpp"
#include "freefloat/io/scenario.hpp"

namespace freefloat {

using experiment_detail::readIntegrator;
using experiment_detail::readNames;
using experiment_detail::readPlant;
using experiment_detail::readSets;
using experiment_detail::wholeNumber;

PlanarCampaign loadPlanarCampaign(const std::filesystem::path& file, std::span<const std::string> overrides) {
  ConfigNode root = loadConfigFile(file);
  for (const std::string& o : overrides) applyOverride(root, o);
  return interpretPlanarCampaign(root, file);
}

PlanarCampaign interpretPlanarCampaign(const ConfigNode& root, const std::filesystem::path& file) {
  const ConfigReader r(root, "");
  r.expectKeys({"name",
                "testbed",
                "space_robot",
                "sets",
                "sets_seed",
                "model_error",
                "msr2",
                "sensor",
                "testbed_plant",
                "excitation_start",
                "excitation_scale",
                "duration",
                "control_period",
                "integrator",
                "space_robot_frame",
                "platform_joints",
                "hil",
                "ff",
                "ff2",
                "servo",
                "figures"});
  PlanarCampaign c;
  c.file = file;
  c.testbed = readPlant(r.at("testbed"), r.optional("testbed_plant"));
  c.space_robot = readPlant(r.at("space_robot"));
  const ConfigReader frame = r.at("space_robot_frame");
  frame.expectKeys({"base", "joints"});
  c.base_body = frame.at("base").string();
  c.sr_joints = readNames(frame.at("joints"));
  for (const PlantDescription* d : {&c.testbed, &c.space_robot}) {
    if (!d->model.bodyId(c.base_body))
      throw frame.at("base").error("no body '" + c.base_body + "' in " + d->model.name());
    for (const std::string& j : c.sr_joints)
      if (!d->model.jointId(j)) throw frame.at("joints").error("no joint '" + j + "' in " + d->model.name());
  }
  const ConfigReader platform = r.at("platform_joints");
  const std::vector<std::string> axes = readNames(platform);
  if (axes.size() != 3)
    throw platform.error("has " + std::to_string(axes.size()) + " joints", "[x, y, psi] joints");
  for (std::size_t k = 0; k < 3; ++k) {
    if (!c.testbed.model.jointId(axes[k])) throw platform.error("no joint '" + axes[k] + "' in the testbed");
    c.platform_joints[k] = axes[k];
    c.ff.inputs[k] = "V:" + axes[k];
    c.ff.encoders[k] = axes[k];
  }
  const ConfigReader error = r.at("model_error");
  error.expectKeys({"bodies", "scale"});
  c.msr_bodies = readNames(error.at("bodies"));
  for (const std::string& b : c.msr_bodies)
    if (!c.space_robot.model.bodyId(b))
      throw error.at("bodies").error("no body '" + b + "' in the space robot");
  c.msr_scale = error.at("scale").positive("");
  // msr2: a model error, not another robot: scales in (0, 2], CoM offsets within 5 cm.
  if (auto e2 = r.optional("msr2")) {
    for (const std::string& body : e2->keys()) {
      const ConfigReader b = e2->at(body);
      if (!c.space_robot.model.bodyId(body) || !c.testbed.model.bodyId(body))
        throw b.error("no body '" + body + "' in the space robot and the testbed");
      b.expectKeys({"mass", "com", "inertia"});
      BodyError be;
      be.body = body;
      if (auto m = b.optional("mass")) be.mass_scale = m->number(0.0, 2.0, "", true);
      if (auto i = b.optional("inertia")) be.inertia_scale = i->number(0.0, 2.0, "", true);
      if (auto o = b.optional("com")) {
        const std::vector<ConfigReader> xyz = o->items();
        if (xyz.size() != 3)
          throw o->error("has " + std::to_string(xyz.size()) + " values", "[x, y, z] in m");
        for (std::size_t k = 0; k < 3; ++k)
          be.com_offset[static_cast<Eigen::Index>(k)] = xyz[k].number(-0.05, 0.05, "m");
      }
      c.msr2.push_back(std::move(be));
    }
  }
  // The force-torque sensor as the testbed runs' controllers read it: perfect unless set.
  if (auto s = r.optional("sensor")) {
    readChannelImperfections(*s, c.sensor.channels, c.sensor.misalignment_rpy, "N, N m", {"seed"});
    if (auto seed = s->optional("seed")) c.sensor_seed = wholeNumber(*seed);
  }
  c.duration = r.at("duration").positive("s");
  c.control_period = r.at("control_period").positive("s");
  if (auto i = r.optional("integrator")) readIntegrator(*i, c.integrator);
  const ConfigReader hil = r.at("hil");
  hil.expectKeys({"kp", "kd", "velocity_filter"});
  c.hil.kp = hil.at("kp").nonNegative("1/s^2");
  c.hil.kd = hil.at("kd").nonNegative("1/s");
  if (auto v = hil.optional("velocity_filter")) c.hil.velocity_filter = v->nonNegative("s");
  // FF-ASR runs `ff` without its `com`; FF-COM-ASR with it.
  const ConfigReader ff = r.at("ff");
  ForceFeedbackConfig read = readForceFeedback(ff, c.testbed.model.gravity().norm());
  if (!read.com) throw ff.error("has no `com`", "the CoM regulator's gains for FF-COM-ASR");
  c.com = *read.com;
  read.com.reset();
  read.inputs = c.ff.inputs;  // the campaign's platform_joints
  read.encoders = c.ff.encoders;
  c.ff = std::move(read);
  const ConfigReader ff2 = r.at("ff2");
  ForceFeedbackConfig second = readForceFeedback(ff2, c.testbed.model.gravity().norm());
  if (second.com) throw ff2.at("com").error("is set", "no `com`: FF2-ASR is force feedback alone");
  second.inputs = c.ff.inputs;
  second.encoders = c.ff.encoders;
  c.ff2 = std::move(second);
  const ConfigReader servo = r.at("servo");
  servo.expectKeys({"kp", "kd"});
  c.servo_kp = servo.at("kp").nonNegative("V/rad");
  c.servo_kd = servo.at("kd").nonNegative("V s/rad");
  c.sets = readSets(r, c.space_robot, c.sets_file);
  // Every set's sines and steps later by `excitation_start` (a force loop that tares sees the
  // SR at rest), and every excitation's size times `excitation_scale` (a Monte Carlo draw).
  const double t0 = r.has("excitation_start") ? r.at("excitation_start").nonNegative("s") : 0.0;
  const double scale = r.has("excitation_scale") ? r.at("excitation_scale").positive("") : 1.0;
  for (ExcitationSet& set : c.sets)
    for (InputExcitation& in : set.inputs) {
      Excitation& e = in.excitation;
      if (e.kind == Excitation::Kind::Sine) e.start += t0;
      if (e.kind == Excitation::Kind::Step) e.time += t0;
      e.value *= scale;
      e.amplitude *= scale;
      e.offset *= scale;
      e.initial *= scale;
    }
  if (auto f = r.optional("figures")) {
    f->expectKeys({"low", "high"});
    const auto count = static_cast<double>(c.sets.size());
    c.figure_low = static_cast<int>(f->at("low").number(1, count, "set number"));
    c.figure_high = static_cast<int>(f->at("high").number(1, count, "set number"));
  }
  return c;
}

}  // namespace freefloat
