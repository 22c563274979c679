#pragma once
// Force-feedback control of the planar platform (III.34-III.35): the interface wrench turned
// into the inertial frame by the platform's angle, PID to the three platform voltages. It
// needs no model of the SR. Optionally with the centre-of-mass regulator (III.43-III.47): a
// PID on the SR's estimated centre of mass in x and y, added to the force loop's output.
#include <array>
#include <optional>

#include "freefloat/control/com_estimate.hpp"
#include "freefloat/control/controller.hpp"
#include "freefloat/control/pid.hpp"

namespace freefloat {

struct ComRegulatorConfig {
  /// Where the regulator acts. Voltage: its PID output is added to the force loop's voltages
  /// (III.43-47 as the thesis has it; the force loop's integral then works against it).
  /// Force: its output is the force loop's set point, a cascade (ours): the interface pushes
  /// the CoM back with the force that holds it, and the force loop realises that force.
  enum class Output { Voltage, Force };
  Output output = Output::Voltage;
  PidGains gains;            ///< V per m (Voltage) or N per m (Force) of CoM error, x and y alike
  double mass = 0.0;         ///< kg, the SR's; 0: read from −Fz/g at the first tick
  double gravity = 9.80665;  ///< m/s²
  double height = 0.0;       ///< m, the SR CoM's height over e (0: III.44-45 as printed)
  /// III.47's static model instead of the torques: the SR alone, and its joints read by encoders.
  std::optional<Model> static_model;
  std::vector<std::string> static_model_joints;
};

struct ForceFeedbackConfig {
  std::array<std::string, 3> inputs{"V:rp_x", "V:rp_y", "V:rp_psi"};  ///< x, y, ψ drives
  std::array<std::string, 3> encoders{"rp_x", "rp_y", "rp_psi"};      ///< the platform's axes
  PidGains force;  ///< V per N, on F_x and F_y in the inertial frame
  /// V/(N s²): a second integral on F_x and F_y (ours, not III.35). A PID on force against a
  /// velocity-like drive leaves an added mass 1/(g kᵢ) under steady acceleration; the double
  /// integral makes the loop type 2 in the platform's velocity, so that force goes to zero.
  double force_kii = 0.0;
  double torque_kii = 0.0;  ///< V/(N m s²): the same on τ_z
  PidGains torque;          ///< V per N m, on τ_z
  /// Time constants of first-order low-passes on the measured forces (and the torques about
  /// x and y the CoM estimate reads) and on τ_z, s (0: none). They keep the loops from
  /// exciting the SR-on-sensor modes (≈ 220 Hz on the planar testbed), which the platform's
  /// friction damps only while the platform is nearly still.
  double force_filter = 0.0;
  double torque_filter = 0.0;
  /// Ticks at the start over which the controller holds the platform (zero commands) and
  /// averages the in-plane readings (F_x, F_y, τ_z), then subtracts that mean from them: the
  /// tare a lab does with the SR at rest (a Net F/T "bias"). 0: no tare.
  int tare_samples = 0;
  std::optional<ComRegulatorConfig> com;
};

class ForceFeedbackController final : public Controller {
 public:
  /// Throws std::invalid_argument for an input or encoder the context lacks, or a CoM
  /// regulator on a plant whose sensor does not give the torques about x and y.
  ForceFeedbackController(const ControlContext& context, ForceFeedbackConfig config);

  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  [[nodiscard]] std::vector<ControllerSignal> signals() const override;
  [[nodiscard]] std::span<const double> signalValues() const override {
    return std::span<const double>(values_).first(com_pid_ ? 7 : 3);
  }
  void reset() override;
  void update(const Measurement& m, std::span<double> command) override;

 private:
  void addDoubleIntegral(const Vector3& error, std::span<double> command);

  ForceFeedbackConfig config_;
  std::array<double, 3> min_{}, max_{}, kii_{};  // the x, y, ψ inputs' saturation; the gains
  std::array<int, 3> outputs_{}, encoders_{};
  std::array<Pid, 3> force_pid_;
  std::optional<std::array<Pid, 2>> com_pid_;
  std::optional<StaticComModel> static_com_;
  std::vector<int> static_joint_encoders_;
  std::vector<double> joint_angles_;
  double mass_ = 0.0;
  Vector2 com_target_ = Vector2::Zero();
  Wrench6 filtered_ = Wrench6::Zero();
  Vector3 tare_ = Vector3::Zero();                                          // F_x, F_y, τ_z
  Vector3 integral_ = Vector3::Zero(), double_integral_ = Vector3::Zero();  // x, y, ψ loops
  int ticks_ = 0;
  double period_;
  bool first_ = true;
  // [F_x^I, F_y^I, τ_z, (CoM x, CoM y, CoM x error, CoM y error)]
  std::array<double, 7> values_{};
};

}  // namespace freefloat
