#pragma once
// Reaction-control thrusters fixed on the SR base: thrust magnitudes in, a body wrench out
// (III.5-III.11). Thrusters only push: each thrust is clamped to [0, max_thrust].
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "freefloat/spatial/force.hpp"

namespace freefloat {

/// One thruster in the base body's frame: it pushes the base along `direction` (unit) at
/// `position` with thrust T ≥ 0.
struct Thruster {
  Vector3 position = Vector3::Zero();
  Vector3 direction = Vector3::UnitX();
  double max_thrust = 0.0;  ///< N
};

/// The thrusters of one body; column k of the 6 × n map is the body wrench of unit thrust k.
class ThrusterSet {
 public:
  ThrusterSet() = default;
  explicit ThrusterSet(std::vector<Thruster> thrusters);

  [[nodiscard]] int size() const { return static_cast<int>(thrusters_.size()); }
  [[nodiscard]] const std::vector<Thruster>& thrusters() const { return thrusters_; }
  /// [moment about the body origin; force] per unit thrust, body coordinates (6 × n).
  [[nodiscard]] const Eigen::Matrix<double, 6, Eigen::Dynamic>& wrenchMap() const { return map_; }

  /// The body wrench (body coordinates, about the body origin) of thrusts T (n), each
  /// clamped to [0, max_thrust] first.
  [[nodiscard]] Force bodyWrench(const Eigen::Ref<const Eigen::VectorXd>& thrusts) const;

 private:
  std::vector<Thruster> thrusters_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> map_;
};

/// The thesis's eight-thruster planar layout (III.7-III.10): pairs on the four faces of the
/// base, moment arm l_T about z, in the plane z = height of the base frame. Its planar map
/// [F_x; F_y; τ_ψ] is exactly III.10's M.
ThrusterSet planarEightThrusters(double moment_arm, double height, double max_thrust);

/// III.10's M (3 × 8) for moment arm l_T, as printed: rows F_x^b, F_y^b, τ_ψ^b.
Eigen::Matrix<double, 3, 8> planarThrusterMatrix(double moment_arm);

/// III.11: a planar body wrench [F_x^b, F_y^b, τ_ψ^b] in the inertial frame of a base at yaw ψ.
Eigen::Vector3d planarInertialWrench(double psi, const Eigen::Vector3d& body_wrench);

}  // namespace freefloat
