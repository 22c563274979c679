#pragma once
// The plant: a Model with its drives, thrusters and force-torque sensor, as the thesis's
// dynamics(x, u) (III.36-III.42): inputs in volts and newtons, the true sensor wrench out.
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "freefloat/actuation/dc_motor.hpp"
#include "freefloat/actuation/thrusters.hpp"
#include "freefloat/multibody/data.hpp"
#include "freefloat/plant/limit_stops.hpp"
#include "freefloat/plant/second_order_system.hpp"

namespace freefloat {

/// A model that cannot make a plant (unknown joint, a drive on a multi-DOF joint, ...).
class PlantError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A drive bound to the 1-DOF joint it turns.
struct DriveSpec {
  std::string joint;
  DcDrive drive;
};

/// What a plant is made of. Inputs u, in this order: one voltage per drive (in `drives`
/// order), then one thrust per thruster.
struct PlantDescription {
  Model model;
  std::vector<DriveSpec> drives;
  std::string thruster_body;  ///< body carrying `thrusters` (empty: none)
  ThrusterSet thrusters;
  /// The force-torque sensor's compliant joints, base to tip: 3 (planar: dx dy dψ, III.25-27)
  /// or 6 (dx dy dz dψ dθ dφ, III.66-70). Frame e is the first joint's frame. Empty: none.
  std::vector<std::string> sensor_joints;
  /// The space robot's root body: the run loop's /sr/... signals (momentum, centre of mass)
  /// are of its subtree. Empty: the whole tree (a plant that is the SR alone).
  std::string space_robot;
  /// Misalignment of the platform: roll, pitch, yaw (rad) of its base frame in the lab. Gravity
  /// is rotated into it, so a tilt lets the weight into the planar axes (Chapter III's drift).
  Vector3 platform_tilt = Vector3::Zero();
  /// Widths of the smoothed Coulomb sign (coulombSign) of joint friction, motor friction and
  /// the transmission's loss regime: rad/s on revolute joints, m/s on prismatic ones. Friction
  /// reverses over |q̇| ≲ width; the slope β/(w J) it puts on a joint of inertia J bounds an
  /// explicit integrator's step (docs/plant.md has the study behind these defaults).
  double coulomb_width_rotary = 0.01;
  double coulomb_width_linear = 1e-3;
  /// The joints' <limit> bounds as end stops (limit_stops.hpp); the sensor's are not stops.
  LimitStopOptions limit_stops;
};

/// The sensor's true reading: the spring-damper wrench, ATI order [Fx Fy Fz Tx Ty Tz].
using Wrench6 = Vector6;

class Plant final : public SecondOrderSystem {
 public:
  /// Checks the description against the model; throws PlantError naming what is wrong.
  explicit Plant(PlantDescription description);

  [[nodiscard]] const Model& model() const override { return desc_.model; }
  [[nodiscard]] const PlantDescription& description() const { return desc_; }
  [[nodiscard]] int nu() const { return static_cast<int>(desc_.drives.size()) + desc_.thrusters.size(); }
  [[nodiscard]] int ndrives() const { return static_cast<int>(desc_.drives.size()); }
  /// Velocity index of drive k's joint.
  [[nodiscard]] int driveDof(int k) const { return drive_dof_[k]; }
  /// The Coulomb smoothing width of velocity index k (0 on multi-DOF joints).
  [[nodiscard]] double coulombWidth(int k) const { return coulomb_width_[k]; }
  [[nodiscard]] std::span<const double> coulombWidths() const { return coulomb_width_; }
  /// The names of the inputs, in u order ("V:<joint>", "T<k>").
  [[nodiscard]] std::vector<std::string> inputNames() const;

  /// Holds u (nu) until the next call (zero-order hold between control ticks).
  void setInput(ConstVectorRef u);
  [[nodiscard]] const VectorX& input() const { return u_; }

  /// q̈ under the held input: drives, passive joint forces (sensor springs, friction, end
  /// stops), thrusters and gravity, by ABA with the exact rotor model.
  void acceleration(double t, ConstVectorRef q, ConstVectorRef v, Eigen::Ref<VectorX> qdd) override;

  /// III.42 as the thesis writes it: x = [q; v] (nq + nv), ẋ = [q̇; q̈] under input u.
  void dynamics(ConstVectorRef x, ConstVectorRef u, Eigen::Ref<VectorX> xdot);

  /// M(q), and the diagonal stiffness and damping of the sensor springs, viscous friction,
  /// the drives' back-EMF (C²N²/R), the Coulomb slope at v and the engaged end stops: the W
  /// matrix of ROS2.
  void stiffApproximation(ConstVectorRef q, ConstVectorRef v, Eigen::Ref<MatrixX> M, Eigen::Ref<VectorX> k,
                          Eigen::Ref<VectorX> d) override;

  /// Generalised force of every drive under the held input at velocity v (nv), and each
  /// drive's state (current, torque) in `driveOutputs()` afterwards.
  void driveForces(ConstVectorRef v, Eigen::Ref<VectorX> tau);
  [[nodiscard]] const std::vector<DriveOutput>& driveOutputs() const { return drive_out_; }

  /// External wrench of the thrusters on their body (body coordinates) under the held input.
  [[nodiscard]] Force thrusterWrench() const;

  /// The joints' end stops (empty when description().limit_stops.enabled is false).
  [[nodiscard]] std::span<const LimitStop> limitStops() const { return stops_; }

  [[nodiscard]] bool hasSensor() const { return !sensor_dofs_.empty(); }
  /// The sensor's true reading at (q, v): the wrench the SR side applies to the sensor,
  /// in frame e, about e's origin, [F; τ] (III.25-27 for small deflections, exact for any:
  /// it solves sᵢᵀ w = kᵢ dᵢ + bᵢ ḋᵢ over the joint axes sᵢ expressed in e). Axes the sensor
  /// does not model (Fz, Tx, Ty of a 3-axis sensor) read zero.
  [[nodiscard]] Wrench6 sensorWrench(ConstVectorRef q, ConstVectorRef v);
  /// The same with all six axes of a 3-axis sensor: given the accelerations qdd at (q, v)
  /// under the held input (acceleration()), the axes the springs do not carry (Fz, Tx, Ty)
  /// are the constraint wrench the SR's subtree transmits, by RNEA: its weight's moments
  /// (III.44-46) and the moments in-plane forces make through its centre-of-mass height.
  [[nodiscard]] Wrench6 sensorWrench(ConstVectorRef q, ConstVectorRef v, ConstVectorRef qdd);
  /// The sensor frame e in the world, at q.
  [[nodiscard]] Transform sensorFrame(ConstVectorRef q);

  [[nodiscard]] Data& data() { return data_; }

 private:
  using SensorAxes = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
  // The springs' reading, with the kinematics already run and e given; S gets the joint axes in e.
  Wrench6 springWrench(ConstVectorRef q, ConstVectorRef v, const Transform& X_ew, SensorAxes& S) const;

  PlantDescription desc_;
  Data data_;
  std::vector<int> drive_dof_;
  std::vector<double> coulomb_width_;  // (nv)
  std::vector<DriveOutput> drive_out_;
  int thruster_body_ = -1;
  std::vector<int> sensor_dofs_;  // velocity index of each sensor joint, base to tip
  std::vector<int> sensor_bodies_;
  std::vector<LimitStop> stops_;
  VectorX u_, tau_, tau_drive_;
  std::vector<Force> external_;
  // The last acceleration() call's state and result, valid until the input or driveOutputs() change.
  VectorX memo_q_, memo_v_, memo_qdd_;
  bool memo_valid_ = false;
};

}  // namespace freefloat
