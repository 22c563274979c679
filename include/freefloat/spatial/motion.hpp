#pragma once
// Spatial motion vectors (velocities, accelerations, joint motion subspace columns).
#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

struct Force;

/// A spatial motion vector [ω; v]: angular part and linear part of the body point that
/// coincides with the frame's origin, both in that frame's coordinates.
struct Motion {
  Vector3 angular = Vector3::Zero();
  Vector3 linear = Vector3::Zero();

  Motion() = default;
  Motion(const Vector3& w, const Vector3& v) : angular(w), linear(v) {}
  explicit Motion(const Vector6& m) : angular(m.head<3>()), linear(m.tail<3>()) {}

  static Motion Zero() { return {}; }
  [[nodiscard]] Vector6 vector() const {
    Vector6 m;  // fixed-size segments: the comma initialiser costs a dynamic block loop
    m.head<3>() = angular;
    m.tail<3>() = linear;
    return m;
  }

  Motion& operator+=(const Motion& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  Motion& operator-=(const Motion& o) {
    angular -= o.angular;
    linear -= o.linear;
    return *this;
  }
  friend Motion operator+(Motion a, const Motion& b) { return a += b; }
  friend Motion operator-(Motion a, const Motion& b) { return a -= b; }
  friend Motion operator*(double s, const Motion& m) { return {s * m.angular, s * m.linear}; }
  friend Motion operator-(const Motion& m) { return {-m.angular, -m.linear}; }

  /// Motion cross product m × o (Featherstone's crm), the derivative of o carried by m.
  [[nodiscard]] Motion cross(const Motion& o) const {
    return {angular.cross(o.angular), angular.cross(o.linear) + linear.cross(o.angular)};
  }
  [[nodiscard]] double dot(const Force& f) const;
};

}  // namespace freefloat
