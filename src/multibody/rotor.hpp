#pragma once
// Internal: the drive rotor of a 1-DOF joint (III.57, III.59). A rotor of spin inertia J_m
// sits on the parent body at the joint, spinning about the joint axis at N q̇ relative to it.
// Its spatial inertia is J_m a aᵀ (zero mass), the same in the joint and child frames.
#include "freefloat/multibody/joint.hpp"

namespace freefloat::detail {

/// The rotor's wrench I_r a_r + v_r ×* I_r v_r in child coordinates, from the parent's
/// velocity and acceleration (also in child coordinates) and the joint's rate and acceleration.
inline Force rotorForce(const Joint& j, const Motion& v_parent, const Motion& a_parent, double qd,
                        double qdd) {
  const Vector3& axis = j.axis;
  const double N = j.gear_ratio;
  const Vector3 w_rotor = v_parent.angular + (N * qd) * axis;
  // III.57: ω̇_m = ω̇_parent + N q̈ a + N q̇ ω_parent × a.
  const Vector3 wd_rotor = a_parent.angular + (N * qdd) * axis + (N * qd) * v_parent.angular.cross(axis);
  const double spin = j.rotor_inertia * axis.dot(w_rotor);
  return {j.rotor_inertia * axis.dot(wd_rotor) * axis + spin * w_rotor.cross(axis), Vector3::Zero()};
}

/// The rotor's bias wrench v_r ×* I_r v_r (III.59's gyroscopic term), child coordinates.
inline Force rotorBiasForce(const Joint& j, const Motion& v_parent, double qd) {
  const Vector3& axis = j.axis;
  const double spin = j.rotor_inertia * (axis.dot(v_parent.angular) + j.gear_ratio * qd);
  return {spin * v_parent.angular.cross(axis), Vector3::Zero()};
}

/// The rotor's spin rate about its axis, a·ω_parent + N q̇, from body i's velocity v_i (body
/// coordinates): ω_parent = ω_i − q̇ a for a revolute joint, ω_i for a prismatic one.
inline double rotorSpinRate(const Joint& j, const Motion& v_body, double qd) {
  const double own = j.type == JointType::Revolute ? qd : 0.0;
  return j.axis.dot(v_body.angular) - own + j.gear_ratio * qd;
}

}  // namespace freefloat::detail
