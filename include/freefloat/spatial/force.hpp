#pragma once
// Spatial force vectors (wrenches, momenta).
#include "freefloat/spatial/motion.hpp"

namespace freefloat {

/// A spatial force vector [n; f]: moment about the frame's origin and force, both in that
/// frame's coordinates. Spatial momentum has the same type.
struct Force {
  Vector3 angular = Vector3::Zero();  ///< moment n (N·m) or angular momentum (kg·m²/s)
  Vector3 linear = Vector3::Zero();   ///< force f (N) or linear momentum (kg·m/s)

  Force() = default;
  Force(const Vector3& n, const Vector3& f) : angular(n), linear(f) {}
  explicit Force(const Vector6& f) : angular(f.head<3>()), linear(f.tail<3>()) {}

  static Force Zero() { return {}; }
  [[nodiscard]] Vector6 vector() const {
    Vector6 f;
    f.head<3>() = angular;
    f.tail<3>() = linear;
    return f;
  }

  Force& operator+=(const Force& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
  Force& operator-=(const Force& o) {
    angular -= o.angular;
    linear -= o.linear;
    return *this;
  }
  friend Force operator+(Force a, const Force& b) { return a += b; }
  friend Force operator-(Force a, const Force& b) { return a -= b; }
  friend Force operator*(double s, const Force& f) { return {s * f.angular, s * f.linear}; }
  friend Force operator-(const Force& f) { return {-f.angular, -f.linear}; }
};

inline double Motion::dot(const Force& f) const { return angular.dot(f.angular) + linear.dot(f.linear); }

/// Force cross product m ×* f (Featherstone's crf): the rate of change of a force (or
/// momentum) f fixed in a frame moving with m.
inline Force crossForce(const Motion& m, const Force& f) {
  return {m.angular.cross(f.angular) + m.linear.cross(f.linear), m.angular.cross(f.linear)};
}

}  // namespace freefloat
