// The spatial campaign file (docs/campaign.md): plants, postures, sets and every gain.
#include "campaign_file.hpp"
#include "freefloat/experiment/spatial_campaign.hpp"
#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/controller_reader.hpp"
#include "freefloat/io/scenario.hpp"

namespace freefloat {

using experiment_detail::readIntegrator;
using experiment_detail::readNames;
using experiment_detail::readPlant;
using experiment_detail::readSets;

namespace {

SpatialForceFeedbackConfig readLaw(const ConfigReader& r, SpatialForceFeedbackConfig::Law law,
                                   const std::vector<std::string>& platform_joints) {
  SpatialForceFeedbackConfig c = readSpatialForceFeedback(r);
  if (c.law != law)
    throw r.at("law").error("is not this run's law", law == SpatialForceFeedbackConfig::Law::TransposeJacobian
                                                         ? "transpose_jacobian"
                                                         : "operational_space");
  if (r.has("platform_joints"))
    throw r.at("platform_joints").error("is set", "the campaign's platform_joints");
  c.platform_joints = platform_joints;
  return c;
}

}  // namespace

SpatialCampaign loadSpatialCampaign(const std::filesystem::path& file,
                                    std::span<const std::string> overrides) {
  ConfigNode root = loadConfigFile(file);
  for (const std::string& o : overrides) applyOverride(root, o);
  return interpretSpatialCampaign(root, file);
}

SpatialCampaign interpretSpatialCampaign(const ConfigNode& root, const std::filesystem::path& file) {
  const ConfigReader r(root, "");
  r.expectKeys({"name", "testbed", "space_robot", "sets", "sets_seed", "duration", "control_period",
                "integrator", "space_robot_frame", "platform_joints", "start", "joint_gravity_compensation",
                "ff_tj", "ff_os", "lab_model_error", "calibrate_at_rest", "servo", "figures"});
  SpatialCampaign c;
  c.file = file;
  c.testbed = readPlant(r.at("testbed"));
  c.space_robot = readPlant(r.at("space_robot"));
  if (c.testbed.sensor_joints.size() != 6)
    throw r.at("testbed").error("has a sensor of " + std::to_string(c.testbed.sensor_joints.size()) + " axes",
                                "a 6-axis sensor (III.66-70)");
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
  c.platform_joints = readNames(platform);
  for (const std::string& j : c.platform_joints)
    if (!c.testbed.model.jointId(j)) throw platform.error("no joint '" + j + "' in the testbed");
  const ConfigReader start = r.at("start");
  start.expectKeys({"platform", "space_robot"});
  c.platform_start = start.at("platform").numbers(static_cast<int>(c.platform_joints.size()));
  c.sr_start = start.at("space_robot").numbers(static_cast<int>(c.sr_joints.size()));
  for (std::size_t k = 0; k < c.platform_joints.size(); ++k) {
    const JointLimits& lim = c.testbed.model.joint(*c.testbed.model.jointId(c.platform_joints[k])).limits;
    if (c.platform_start[k] < lim.lower || c.platform_start[k] > lim.upper)
      throw start.at("platform")
          .error(c.platform_joints[k] + " starts outside its limits", "angles within the URDF's limits");
  }
  c.duration = r.at("duration").positive("s");
  c.control_period = r.at("control_period").positive("s");
  if (auto i = r.optional("integrator")) readIntegrator(*i, c.integrator);
  if (auto g = r.optional("joint_gravity_compensation"))
    c.joint_gravity_compensation = g->choice({"true", "false"}) == "true";
  c.ff_tj = readLaw(r.at("ff_tj"), SpatialForceFeedbackConfig::Law::TransposeJacobian, c.platform_joints);
  c.ff_os = readLaw(r.at("ff_os"), SpatialForceFeedbackConfig::Law::OperationalSpace, c.platform_joints);
  if (auto e = r.optional("lab_model_error")) {
    e->expectKeys({"bodies", "scale"});
    c.lab_error_bodies = readNames(e->at("bodies"));
    for (const std::string& b : c.lab_error_bodies)
      if (!c.testbed.model.bodyId(b)) throw e->at("bodies").error("no body '" + b + "' in the testbed");
    c.lab_error_scale = e->at("scale").positive("");
  }
  if (auto v = r.optional("calibrate_at_rest")) c.calibrate_at_rest = v->choice({"true", "false"}) == "true";
  const ConfigReader servo = r.at("servo");
  servo.expectKeys({"kp", "kd"});
  c.servo_kp = servo.at("kp").nonNegative("V/rad");
  c.servo_kd = servo.at("kd").nonNegative("V s/rad");
  c.sets = readSets(r, c.space_robot, c.sets_file);
  if (auto f = r.optional("figures")) {
    f->expectKeys({"set"});
    c.figure_set = static_cast<int>(f->at("set").number(1, static_cast<double>(c.sets.size()), "set number"));
  }
  return c;
}

}  // namespace freefloat
