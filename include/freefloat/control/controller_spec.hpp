#pragma once
// One place where every controller kind is built: a ControllerSpec says which kind and with
// what, and makeController binds it to a run's ControlContext. Scenario files (io's
// controller_reader), the campaigns and, next, Lua and the station create controllers through
// it. Adding a kind: its own files, one spec function here, one row in io's reader table.
#include <any>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "freefloat/control/computed_torque.hpp"
#include "freefloat/control/controller.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/control/joint_pd.hpp"
#include "freefloat/control/reference_trajectory.hpp"
#include "freefloat/control/spatial_force_feedback.hpp"
#include "freefloat/plant/plant.hpp"

namespace freefloat {

/// A controller not yet bound to a run: its kind (the scenario file's key), its configuration
/// (for who wants to read it: `validate`, tests) and what builds it.
struct ControllerSpec {
  std::string kind;
  std::any config;  ///< std::shared_ptr<const KindConfig>
  std::function<std::unique_ptr<Controller>(const ControlContext&)> build;

  /// The configuration, when this spec is of a kind configured by a T; else nullptr.
  template <class T>
  [[nodiscard]] const T* configAs() const {
    const auto* p = std::any_cast<std::shared_ptr<const T>>(&config);
    return p != nullptr ? p->get() : nullptr;
  }
};

/// The controller of `spec` for a run of `context`. Throws std::invalid_argument naming the
/// kind and what of the run does not fit (an input, an encoder, a joint).
std::unique_ptr<Controller> makeController(const ControllerSpec& spec, const ControlContext& context);

/// Force feedback on the planar platform (III.34-35): the thesis's PID, the type-2 loops of
/// FF2 (`force_kii`), the centre-of-mass regulator (`com`, III.43-47).
ControllerSpec forceFeedbackSpec(ForceFeedbackConfig config);
/// The SR's own joint servo (the excitation sets' targets).
struct JointServoConfig {
  std::vector<JointTarget> targets;
  double kp = 0.0, kd = 0.0;  ///< V/rad, V s/rad
};
ControllerSpec jointServoSpec(std::vector<JointTarget> targets, double kp, double kd);
/// HIL computed-torque tracking (III.31-33) of `reference` with the lab's `model` of the testbed.
struct ComputedTorqueSpecConfig {
  PlantDescription model;
  std::shared_ptr<const ReferenceTrajectory> reference;
  ComputedTorqueConfig gains;
};
ControllerSpec computedTorqueSpec(PlantDescription model,
                                  std::shared_ptr<const ReferenceTrajectory> reference,
                                  ComputedTorqueConfig config);
/// III.81: the SR's joints get the gravity torques of the lab's `model` added to their inputs.
struct JointGravityCompensationConfig {
  PlantDescription model;
  std::vector<std::string> joints;
};
ControllerSpec jointGravityCompensationSpec(PlantDescription model, std::vector<std::string> joints);
/// Gravity-compensated spatial FF (III.84-85): by the transpose Jacobian (FF-TJ) or in
/// operational space (FF-OS), with the lab's `model` of the testbed.
struct SpatialForceFeedbackSpecConfig {
  PlantDescription model;
  SpatialForceFeedbackConfig config;
};
ControllerSpec spatialForceFeedbackSpec(PlantDescription model, SpatialForceFeedbackConfig config);

}  // namespace freefloat
