#include "freefloat/actuation/thrusters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freefloat {

ThrusterSet::ThrusterSet(std::vector<Thruster> thrusters) : thrusters_(std::move(thrusters)) {
  map_.resize(6, size());
  for (int k = 0; k < size(); ++k) {
    const Thruster& t = thrusters_[k];
    if (std::abs(t.direction.norm() - 1.0) > 1e-9)
      throw std::invalid_argument("thruster " + std::to_string(k + 1) + ": direction must be a unit vector");
    if (!(t.max_thrust >= 0.0))
      throw std::invalid_argument("thruster " + std::to_string(k + 1) + ": max_thrust must be >= 0");
    map_.col(k) << t.position.cross(t.direction), t.direction;
  }
}

Force ThrusterSet::bodyWrench(const Eigen::Ref<const Eigen::VectorXd>& thrusts) const {
  Vector6 w = Vector6::Zero();
  for (int k = 0; k < size(); ++k) w += map_.col(k) * std::clamp(thrusts[k], 0.0, thrusters_[k].max_thrust);
  return Force(w);
}

ThrusterSet planarEightThrusters(double l, double z, double max_thrust) {
  // Each thruster pushes along ±x or ±y from a point at distance l_T off the axis through
  // the base origin, so that its moment about z is ±l_T per newton (III.9's signs).
  const auto at = [&](double x, double y, double dx, double dy) {
    return Thruster{Vector3(x, y, z), Vector3(dx, dy, 0.0), max_thrust};
  };
  return ThrusterSet({
      at(-l, 0.0, 0.0, -1.0),  // T1: −y, +l_T
      at(l, 0.0, 0.0, -1.0),   // T2: −y, −l_T
      at(0.0, l, -1.0, 0.0),   // T3: −x, +l_T
      at(0.0, -l, -1.0, 0.0),  // T4: −x, −l_T
      at(l, 0.0, 0.0, 1.0),    // T5: +y, +l_T
      at(-l, 0.0, 0.0, 1.0),   // T6: +y, −l_T
      at(0.0, -l, 1.0, 0.0),   // T7: +x, +l_T
      at(0.0, l, 1.0, 0.0),    // T8: +x, −l_T
  });
}

Eigen::Matrix<double, 3, 8> planarThrusterMatrix(double l) {
  Eigen::Matrix<double, 3, 8> M;
  M << 0, 0, -1, -1, 0, 0, 1, 1,  //
      -1, -1, 0, 0, 1, 1, 0, 0,   //
      l, -l, l, -l, l, -l, l, -l;
  return M;
}

Eigen::Vector3d planarInertialWrench(double psi, const Eigen::Vector3d& w) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * w[0] - s * w[1], s * w[0] + c * w[1], w[2]};
}

}  // namespace freefloat
