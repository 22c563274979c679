#pragma once
// The SR's own joint servo for the tracking tests of the excitation sets: V = kp (θ_d − θ)
// − kd θ̇ on each joint, from the SR's joint encoders (velocity by backward difference). It
// is the SR's controller, not the lab's, and runs the same free-floating or on the testbed.
#include <vector>

#include "freefloat/control/controller.hpp"

namespace freefloat {

struct JointTarget {
  std::string joint;
  double position = 0.0;  ///< rad or m
};

class JointPdController final : public Controller {
 public:
  /// Drives input "V:JOINT" of each target. Throws std::invalid_argument for an input or
  /// encoder the context lacks.
  JointPdController(const ControlContext& context, std::vector<JointTarget> targets, double kp, double kd);

  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  void reset() override;
  void update(const Measurement& m, std::span<double> command) override;

 private:
  std::vector<JointTarget> targets_;
  double kp_, kd_, period_;
  std::vector<int> outputs_, encoders_;
  std::vector<double> previous_;
  bool first_ = true;
};

}  // namespace freefloat
