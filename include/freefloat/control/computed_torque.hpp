#pragma once
// HIL simulated-trajectory tracking (III.31-III.33): computed torque on the actuated
// coordinates of the testbed (platform axes and SR joints), the sensor's deflections passive
// and taken as zero (III.31). The law uses the lab's model of the whole testbed, SR included
// (the ASR or the MSR): that model is where HIL's error comes from.
#include <memory>

#include "freefloat/control/controller.hpp"
#include "freefloat/control/reference_trajectory.hpp"

namespace freefloat {

struct ComputedTorqueConfig {
  double kp = 0.0;  ///< 1/s², K_p of III.32 on every tracked coordinate
  double kd = 0.0;  ///< 1/s, K_d
  /// Time constant of the low-pass on the encoders' backward-difference velocity, s.
  double velocity_filter = 0.0;
};

class ComputedTorqueTracker final : public Controller {
 public:
  /// `model` is the lab's model of the testbed as a plant (drives and all); every driven
  /// joint of it must be a coordinate of `reference` and have an encoder in `context`.
  /// Throws std::invalid_argument naming what does not fit.
  ComputedTorqueTracker(const ControlContext& context, PlantDescription model,
                        std::shared_ptr<const ReferenceTrajectory> reference, ComputedTorqueConfig config);

  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  [[nodiscard]] std::vector<ControllerSignal> signals() const override;
  [[nodiscard]] std::span<const double> signalValues() const override { return errors_; }
  void reset() override;
  void update(const Measurement& m, std::span<double> command) override;

 private:
  Plant model_;
  std::shared_ptr<const ReferenceTrajectory> reference_;
  ComputedTorqueConfig config_;
  double period_;
  std::vector<int> outputs_, encoders_, dofs_, q_index_, reference_column_;
  VectorX q_, v_, a_, previous_, tau_passive_;
  std::vector<double> errors_;  // q_D − q per tracked coordinate
  bool first_ = true;
};

}  // namespace freefloat
