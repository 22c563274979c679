#pragma once
// A force-feedback controller as scenario and campaign files write it (docs/scenario.md,
// `controller.force_feedback`): the platform's joints, the force and torque loops, and the
// optional centre-of-mass regulator.
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/control/spatial_force_feedback.hpp"
#include "freefloat/io/config_reader.hpp"

namespace freefloat {

/// `gravity` (m/s²) is the plant's: the CoM regulator reads the SR's mass as −F_z/g.
ForceFeedbackConfig readForceFeedback(const ConfigReader& r, double gravity);

/// The spatial testbed's gravity-compensated force feedback (docs/campaign.md, `ff_tj`, `ff_os`):
/// `law`, the force and torque PIDs, the null-space `posture` servo, filters and J⁺'s damping.
SpatialForceFeedbackConfig readSpatialForceFeedback(const ConfigReader& r);

}  // namespace freefloat
