#pragma once
// III.75-III.81: the SR's joints moved as in zero g on Earth. The gravity torque of each SR
// joint, from the lab's point-mass model of the SR (space_robot_gravity.hpp) at the encoders'
// angles, is added to whatever drives that joint (its excitation or its own servo, u₀), as
// the voltage that makes it: u = u₀ + R_m τ_g (III.81). The sensor's deflections are taken
// from its reading (SpaceRobotGravity::deflect): the SR tilts ≈ 11 mrad on the torsion springs,
// and a rigid sensor would leave its joints ≈ m g l θ short.
#include <string>
#include <vector>

#include "freefloat/control/space_robot_gravity.hpp"

namespace freefloat {

class JointGravityCompensation final : public Controller {
 public:
  /// Compensates input "V:JOINT" of each of `joints` (drives of `testbed`); reads every
  /// encoded joint of the testbed. Throws std::invalid_argument for a joint without a drive,
  /// an input or an encoder.
  JointGravityCompensation(const ControlContext& context, const PlantDescription& testbed,
                           const std::vector<std::string>& joints);

  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  [[nodiscard]] bool additive() const override { return true; }
  void reset() override {}
  void update(const Measurement& m, std::span<double> command) override;

 private:
  SpaceRobotGravity gravity_;
  EncodedConfiguration configuration_;
  std::vector<int> outputs_, dofs_;
  std::vector<DcDrive> drives_;
  std::vector<double> widths_;
};

}  // namespace freefloat
