#pragma once
// A force-feedback controller as scenario and campaign files write it (docs/scenario.md,
// `controller.force_feedback`): the platform's joints, the force and torque loops, and the
// optional centre-of-mass regulator.
#include <vector>

#include "freefloat/control/controller_spec.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/control/spatial_force_feedback.hpp"
#include "freefloat/io/config_reader.hpp"

namespace freefloat {

/// `gravity` (m/s²) is the plant's: the CoM regulator reads the SR's mass as −F_z/g.
ForceFeedbackConfig readForceFeedback(const ConfigReader& r, double gravity);

/// The spatial testbed's gravity-compensated force feedback (docs/campaign.md, `ff_tj`, `ff_os`):
/// `law`, the force and torque PIDs, the null-space `posture` servo, filters and J⁺'s damping.
/// `extra_keys` are the keys the caller reads itself beside them (a scenario's `model`).
SpatialForceFeedbackConfig readSpatialForceFeedback(const ConfigReader& r,
                                                    std::initializer_list<const char*> extra_keys = {});

/// A scenario's `controller` section (docs/scenario.md): one entry per controller, keyed by
/// its kind (force_feedback, joint_servo, computed_torque, joint_gravity_compensation,
/// spatial_force_feedback), in file order. `plant` is the scenario's: the lab's model of it
/// unless an entry names its own (`model`, `model_error`). Throws ConfigError at the key.
std::vector<ControllerSpec> readControllers(const ConfigReader& section, const PlantDescription& plant);

/// The kinds readControllers knows, in the order the docs list them.
std::vector<std::string> controllerKinds();

}  // namespace freefloat
