#pragma once
// Gravity-compensated force feedback on the spatial testbed (III.82-III.85): the sensor's
// wrench turned into the inertial frame (III.82), its error against the SR's expected weight
// wrench (III.83, space_robot_gravity.hpp) through a PID per axis, and the result realised by
// the RP's joints, one of two ways:
//  (a) TransposeJacobian, the thesis's: the PID gives a task wrench W, and
//      τ = ĝ(q) + Jᵀ W (III.84-85), ĝ the platform's gravity with the SR's expected weight.
//      The platform's inertia stays in the loop: it adds Λ(q)/(1 + k_p) to the SR.
//  (b) OperationalSpace, ours: the PID gives the end effector's desired acceleration a_d, and
//      the platform's own model (which a lab knows well, unlike the SR's) realises it:
//      q̈ = J⁺(a_d − J̇q̇) + N q̈₀, τ = M q̈ + n(q, q̇) − τ_passive − Jᵀ w, w the load on e: the
//      tool side's weight and the measured error beyond it.
// Both hold the redundant 7th degree of freedom at the starting posture through the null
// space N = I − J⁺J, brake a joint nearing its velocity limit, and clamp each joint's torque
// to its effort limit before the voltage.
#include <string>
#include <vector>

#include "freefloat/control/pid.hpp"
#include "freefloat/control/space_robot_gravity.hpp"

namespace freefloat {

struct SpatialForceFeedbackConfig {
  enum class Law { TransposeJacobian, OperationalSpace };
  Law law = Law::TransposeJacobian;
  std::vector<std::string> platform_joints;  ///< the RP's joints, base to flange: inputs V:j, encoders j
  /// On the force and torque errors, inertial frame. (a): N per N and N m per N m, the task
  /// wrench. (b): m/s² per N and rad/s² per N m, the desired accelerations.
  PidGains force, torque;
  /// The null-space posture servo, per joint. (a): N m/rad, N m s/rad. (b): 1/s², 1/s.
  double posture_kp = 0.0, posture_kd = 0.0;
  /// s, first-order low-passes of the measured forces and torques (0: none). The translational
  /// interface mode (300-500 Hz) needs the force filter; the torsional one (≈ 3 Hz) does not.
  double force_filter = 0.0, torque_filter = 0.0;
  /// The centre-of-mass regulator (ours, after III.43-47): the SR's CoM from the lab's point-mass
  /// model held where it started, added to the force loop's output: (a) N/m, N s/m; (b) 1/s²,
  /// 1/s. With no external force on the SR (an arm, a wheel: no thrusters) its free-floating CoM
  /// does not move, so this takes out the drift the force loop's errors integrate. 0: off.
  double com_kp = 0.0, com_kd = 0.0;
  double velocity_filter = 0.0;  ///< s, on the encoders' backward differences (0: none)
  double damping = 1e-3;         ///< λ of the damped least-squares J⁺ = Jᵀ(JJᵀ + λ²I)⁻¹
  /// Subtracted from the wrench error (inertial frame, [F; τ]): what weighing the SR on the
  /// sensor at rest before the run shows the lab's masses and first moments to miss
  /// (calibrationBias). Zero: the model is trusted.
  Vector6 bias = Vector6::Zero();
  /// The platform's speed guard: past this fraction of a joint's velocity limit (URDF) a brake
  /// torque takes the excess out within `speed_brake_time`. 0: off.
  double speed_margin = 0.9;
  double speed_brake_time = 0.02;  ///< s
  /// Evaluate the expected wrench with the sensor deflected as the measured wrench holds it
  /// (SpaceRobotGravity::deflect), not rigid as III.70 has it: the SR's tilt on the sensor
  /// otherwise leaves a torque error m g h θ that the loops integrate into drift.
  bool sensor_deflection = false;
};

class SpatialForceFeedback final : public Controller {
 public:
  /// `testbed` is what the lab knows: the platform's full model (its drives, friction, rotors)
  /// and the SR's masses and first moments; the controller never reads the SR's inertia
  /// tensors. Throws std::invalid_argument for a joint without drive, input or encoder.
  SpatialForceFeedback(const ControlContext& context, const PlantDescription& testbed,
                       SpatialForceFeedbackConfig config);

  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  [[nodiscard]] std::vector<ControllerSignal> signals() const override;
  [[nodiscard]] std::span<const double> signalValues() const override { return values_; }
  void reset() override;
  void update(const Measurement& m, std::span<double> command) override;

 private:
  void jacobian(const VectorX& q);
  void transposeJacobian(const Vector6& pid, std::span<double> command);
  void operationalSpace(const Vector6& pid, const Vector6& measured, std::span<double> command);
  void nullSpace(Eigen::Ref<VectorX> out) const;
  void drive(std::span<double> command);

  SpatialForceFeedbackConfig config_;
  SpaceRobotGravity gravity_;
  Plant platform_;  // the testbed with everything past the sensor massless: the RP alone
  EncodedConfiguration configuration_;
  std::vector<Pid> pids_;  // F_x F_y F_z τ_x τ_y τ_z
  std::vector<int> outputs_, encoders_, dofs_;
  std::vector<DcDrive> drives_;
  std::vector<double> widths_, effort_, speed_limit_, inertia_;
  int flange_ = 0;  // the body carrying e
  double period_;
  // Workspace (n = platform joints): no allocation per tick.
  Matrix6X J_;      // 6 × n at e, [angular; linear], world axes
  MatrixX J_pinv_;  // n × 6
  VectorX qp_, vp_, posture_, previous_, tau_, qdd_, v_, a_, passive_;
  Wrench6 filtered_ = Wrench6::Zero();
  Vector3 com_start_ = Vector3::Zero(), com_previous_ = Vector3::Zero(), com_rate_ = Vector3::Zero();
  bool first_ = true;
  std::vector<double> values_;  // error F τ (6), expected F_z τ_x τ_y (3), CoM error (3)
};

}  // namespace freefloat
