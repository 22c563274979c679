#include "freefloat/control/controller_spec.hpp"

#include <stdexcept>

#include "freefloat/control/joint_gravity_compensation.hpp"

namespace freefloat {

std::unique_ptr<Controller> makeController(const ControllerSpec& spec, const ControlContext& context) {
  if (!spec.build) throw std::invalid_argument("controller '" + spec.kind + "': nothing builds it");
  try {
    return spec.build(context);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("controller " + spec.kind + ": " + e.what());
  }
}

namespace {

// A spec keeps its configuration shared and const: a campaign's runs build from one spec on
// several threads, and building only reads it.
template <class Config, class Build>
ControllerSpec specOf(std::string kind, Config config, Build build) {
  auto c = std::make_shared<const Config>(std::move(config));
  return {std::move(kind), c, [c, build](const ControlContext& context) { return build(context, *c); }};
}

}  // namespace

ControllerSpec forceFeedbackSpec(ForceFeedbackConfig config) {
  return specOf(
      "force_feedback", std::move(config),
      [](const ControlContext& context, const ForceFeedbackConfig& c) -> std::unique_ptr<Controller> {
        return std::make_unique<ForceFeedbackController>(context, c);
      });
}

ControllerSpec jointServoSpec(std::vector<JointTarget> targets, double kp, double kd) {
  return specOf("joint_servo", JointServoConfig{std::move(targets), kp, kd},
                [](const ControlContext& context, const JointServoConfig& c) -> std::unique_ptr<Controller> {
                  return std::make_unique<JointPdController>(context, c.targets, c.kp, c.kd);
                });
}

ControllerSpec computedTorqueSpec(PlantDescription model,
                                  std::shared_ptr<const ReferenceTrajectory> reference,
                                  ComputedTorqueConfig config) {
  if (!reference) throw std::invalid_argument("controller computed_torque: no reference trajectory");
  return specOf(
      "computed_torque", ComputedTorqueSpecConfig{std::move(model), std::move(reference), config},
      [](const ControlContext& context, const ComputedTorqueSpecConfig& c) -> std::unique_ptr<Controller> {
        return std::make_unique<ComputedTorqueTracker>(context, c.model, c.reference, c.gains);
      });
}

ControllerSpec jointGravityCompensationSpec(PlantDescription model, std::vector<std::string> joints) {
  return specOf("joint_gravity_compensation",
                JointGravityCompensationConfig{std::move(model), std::move(joints)},
                [](const ControlContext& context,
                   const JointGravityCompensationConfig& c) -> std::unique_ptr<Controller> {
                  return std::make_unique<JointGravityCompensation>(context, c.model, c.joints);
                });
}

ControllerSpec spatialForceFeedbackSpec(PlantDescription model, SpatialForceFeedbackConfig config) {
  return specOf("spatial_force_feedback", SpatialForceFeedbackSpecConfig{std::move(model), std::move(config)},
                [](const ControlContext& context,
                   const SpatialForceFeedbackSpecConfig& c) -> std::unique_ptr<Controller> {
                  return std::make_unique<SpatialForceFeedback>(context, c.model, c.config);
                });
}

}  // namespace freefloat
