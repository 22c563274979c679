#include "freefloat/control/joint_gravity_compensation.hpp"

#include <algorithm>
#include <stdexcept>

namespace freefloat {

JointGravityCompensation::JointGravityCompensation(const ControlContext& context,
                                                   const PlantDescription& testbed,
                                                   const std::vector<std::string>& joints)
    : gravity_(testbed), configuration_(testbed.model, context, joints) {
  const Model& m = testbed.model;
  for (const std::string& j : joints) {
    const auto drive = std::find_if(testbed.drives.begin(), testbed.drives.end(),
                                    [&j](const DriveSpec& d) { return d.joint == j; });
    if (drive == testbed.drives.end())
      throw std::invalid_argument("joint gravity compensation: joint '" + j + "' has no drive");
    outputs_.push_back(context.input("V:" + j));
    const Joint& joint = m.joint(*m.jointId(j));
    dofs_.push_back(joint.idx_v);
    drives_.push_back(drive->drive);
    widths_.push_back(joint.type == JointType::Prismatic ? testbed.coulomb_width_linear
                                                         : testbed.coulomb_width_rotary);
  }
}

void JointGravityCompensation::update(const Measurement& m, std::span<double> command) {
  // The SR's tilt on the sensor, from the reading, as in the force loop (deflect()).
  VectorX& q = configuration_.update(m);
  gravity_.deflect(m.wrench, q);
  gravity_.update(q);
  const VectorX& g = gravity_.gravityTorques();
  for (std::size_t k = 0; k < dofs_.size(); ++k)  // III.81: R_m τ_g, the voltage of the torque alone
    command[k] = driveVoltage(drives_[k], g[dofs_[k]], 0.0, widths_[k]) -
                 driveVoltage(drives_[k], 0.0, 0.0, widths_[k]);
}

}  // namespace freefloat
