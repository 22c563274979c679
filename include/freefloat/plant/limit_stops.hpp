#pragma once
// A joint's ends of travel as one-sided spring-dampers: what a URDF <limit lower upper> is
// in the lab (a rail's end stop, a cable's last turn, a servo's hard stop). Soft, as
// MuJoCo's joint limits are: the stop's stiffness comes from the joint's own effective
// inertia, so every stop closes in the same time whatever it moves (docs/plant.md).
#include <span>
#include <string>
#include <vector>

#include "freefloat/multibody/data.hpp"
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// How stiff the stops are: a stop is a critically damped (by default) oscillator of natural
/// frequency ω = 1 / time_constant on the joint's effective inertia. A body that meets its
/// stop at speed v sinks v·time_constant/e past it (ζ = 1); a drive pushing on it with force F
/// sinks it F·time_constant²/m_eff. 5 ms: a platform drive at stall stays within a few
/// centiradians of its stop, and ωh = 0.2 at the 1 ms step keeps RK4 and ROS2 accurate.
struct LimitStopOptions {
  bool enabled = true;
  double time_constant = 0.005;  ///< s
  double damping_ratio = 1.0;    ///< ζ
};

/// One joint's stop pair.
struct LimitStop {
  std::string joint;
  int idx_q = 0, idx_v = 0;
  double lower = 0.0, upper = 0.0;  ///< m or rad, lower < upper
  double stiffness = 0.0;           ///< k = m_eff ω², N/m or N·m/rad
  double damping = 0.0;             ///< d = 2 ζ m_eff ω
  [[nodiscard]] bool engaged(double q) const { return q > upper || q < lower; }
};

/// Joints whose <limit> is a stop: 1-DOF, both bounds finite, lower < upper (URDF's 0/0 of a
/// <limit> without bounds means none). The sensor's compliant joints are left out: their
/// limits are an overload, not a hardware stop. m_eff = 1/(M⁻¹)ᵢᵢ at the neutral
/// configuration (rotors included): the inertia the joint shows with the rest of the tree
/// free, as a constraint sees it.
std::vector<LimitStop> makeLimitStops(const Model& model, Data& data, const LimitStopOptions& options);

/// Adds the stops' forces to tau (nv): past the upper bound −k (q − upper) − d q̇, never
/// pulling toward the bound (a stop pushes, it does not hold).
void addLimitStopForces(std::span<const LimitStop> stops, ConstVectorRef q, ConstVectorRef v,
                        Eigen::Ref<VectorX> tau);

/// −∂τ/∂q and −∂τ/∂q̇ of the engaged stops, added to k and d (nv): a linearly implicit
/// method's view of them.
void addLimitStopStiffness(std::span<const LimitStop> stops, ConstVectorRef q, Eigen::Ref<VectorX> k,
                           Eigen::Ref<VectorX> d);

}  // namespace freefloat
