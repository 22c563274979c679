#pragma once
// The SR's centre of mass as the planar testbed can estimate it (III.44-III.47): from the
// torques its weight makes about the sensor's x and y axes, or from a static model and the
// SR's joint angles.
#include <span>
#include <string>
#include <vector>

#include "freefloat/multibody/data.hpp"
#include "freefloat/plant/plant.hpp"

namespace freefloat {

/// III.44-45, signs derived for our frames: the reading is the SR's load on the sensor in e,
/// F = (Fx, Fy, −m g) applied at c = (cx, cy, h), so τ = c × F gives
/// cx = (τy − h Fx)/(m g), cy = −(τx + h Fy)/(m g). h = 0 is the thesis's estimate; a known
/// centre-of-mass height removes the moments that in-plane forces make through it.
Vector2 comFromTorques(const Wrench6& w, double mass, double gravity, double height = 0.0);

/// III.46: a point c_e of frame e, with e at (x, y) turned by ψ, in the inertial frame.
Vector2 inInertialFrame(double x, double y, double psi, const Vector2& c_e);

/// III.47: Σ mᵢ rᵢ / Σ mᵢ of the SR's static model (masses and centres of mass only) at the
/// joint angles read, in the SR base frame b (frame e when the sensor is undeflected).
class StaticComModel {
 public:
  /// `sr` is the SR alone on a planar or floating root; `joints` the SR joints whose angles
  /// are given to at(), in that order. Throws std::invalid_argument for an unknown joint.
  StaticComModel(Model sr, const std::vector<std::string>& joints);
  [[nodiscard]] Vector3 at(std::span<const double> joint_angles);
  [[nodiscard]] double mass() const { return mass_; }

 private:
  Model model_;
  Data data_;
  VectorX q_;
  std::vector<int> q_index_;
  double mass_ = 0.0;
};

}  // namespace freefloat
