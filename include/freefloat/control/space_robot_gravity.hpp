#pragma once
// The lab's gravity model of the SR on the spatial testbed (III.72-III.81). It knows the
// platform, the sensor's geometry, and of the SR only what can be weighed and balanced: each
// body's mass and first mass moment (III.74's G-vector parameters), never its inertia tensors.
// The sensor is taken as rigid, as the controller does (III.70: its deflections are ignored).
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/controller.hpp"
#include "freefloat/plant/plant.hpp"

namespace freefloat {

class SpaceRobotGravity {
 public:
  /// From the testbed's description: the bodies past the sensor's first joint (its tool side
  /// and the SR) reduced to point masses (withMassMomentsOnly). Throws PlantError for a
  /// testbed without a 6-axis sensor.
  explicit SpaceRobotGravity(const PlantDescription& testbed);

  /// Evaluates the model at the testbed configuration q (nq): the lab passes its encoders'
  /// angles and zero sensor deflections.
  void update(ConstVectorRef q);

  /// III.72-III.74 (garbled in the thesis; docs/errata.md): the wrench the SR's weight puts on the
  /// sensor, in the inertial frame about e's origin, ATI order [F; τ]: F = Σm g, τ = (r_cm − r_e)
  /// × Σm g, so τ_z = 0; exactly what the sensor reads at rest, its own tool-side links included.
  [[nodiscard]] const Wrench6& expectedWrench() const { return expected_; }
  /// The load the platform carries at rest through e: Σm g of everything past the sensor's
  /// first joint at its centre of mass, inertial frame about e's origin ([F; τ], III.73's form).
  /// It differs from expectedWrench() by the sensor's own links that only some springs carry.
  [[nodiscard]] const Wrench6& weightWrench() const { return weight_; }
  /// III.75: g(q) = ∂U/∂q on every coordinate (nv), the SR's weight on the platform's joints
  /// included; the SR joints' entries are the torques III.78 adds to their inputs.
  [[nodiscard]] const VectorX& gravityTorques() const { return gravity_; }
  /// Frame e in the world, and the SR side's centre of mass (world), at the last update.
  [[nodiscard]] const Transform& sensorFrame() const { return sensor_frame_; }
  [[nodiscard]] const Vector3& centerOfMass() const { return com_; }
  [[nodiscard]] double mass() const { return mass_; }
  /// The point-mass model it evaluates.
  [[nodiscard]] const Model& model() const { return plant_.model(); }
  /// The sensor's deflections a wrench in e (ATI order) holds, written into q's sensor
  /// coordinates: dᵢ = sᵢᵀ w / kᵢ on each joint's axis sᵢ at zero deflection (III.66-68 solved
  /// for d; damping aside). With them, the expected wrench sees the SR tilted as it is: the
  /// lab knows the sensor's stiffness from its datasheet.
  void deflect(const Wrench6& wrench, Eigen::Ref<VectorX> q) const;
  /// Velocity indices of the sensor's joints, base to tip.
  [[nodiscard]] std::span<const int> sensorDofs() const { return sensor_dofs_; }

 private:
  Plant plant_;   // the point-mass model, for its sensor frame
  int tool_ = 0;  // the first body past the sensor's first joint: the subtree the sensor carries
  double mass_ = 0.0;
  std::vector<int> sensor_dofs_, sensor_q_, sensor_bodies_;
  std::vector<Vector6> sensor_axes_;  // sᵢ in e, [F; τ] pairing, at zero deflection
  std::vector<double> sensor_stiffness_, sensor_rest_;
  Wrench6 expected_ = Wrench6::Zero(), weight_ = Wrench6::Zero();
  VectorX gravity_;
  Transform sensor_frame_;
  Vector3 com_ = Vector3::Zero();
};

/// The testbed's configuration as the lab knows it: each encoded joint of `model` at its
/// reading, every other coordinate (the sensor's deflections) at neutral.
class EncodedConfiguration {
 public:
  /// Throws std::invalid_argument when a joint in `required` has no encoder.
  EncodedConfiguration(const Model& model, const ControlContext& context,
                       std::span<const std::string> required);
  VectorX& update(const Measurement& m);
  [[nodiscard]] const VectorX& q() const { return q_; }

 private:
  std::vector<std::pair<int, int>> reads_;  // (encoder, q index)
  VectorX q_;
};

/// The bodies in the subtree rooted at `root`, by name (root included).
std::vector<std::string> subtreeBodies(const Model& model, int root);

}  // namespace freefloat
