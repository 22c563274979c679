#pragma once
// A gripper with mimic fingers, for the tests of mimic joints (tests/multibody/mimic_test.cpp,
// tests/integrate/mimic_conservation_test.cpp): the model and its independent twin.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "freefloat/multibody/sample_models.hpp"

namespace freefloat::test {

/// Which joints follow: a finger on another branch than its leader, a tip below its leader,
/// or both and a follower of a follower (which must resolve to the root leader).
enum class Coupling { CrossBranch, SameBranch, All };

struct Follower {
  const char* name;
  const char* leader;  // resolved: the root leader
  double multiplier, offset;
};

/// The resolved couplings each case declares (tip_r follows finger_r: −1.3·2, 0.2·2 + 0.05).
inline std::vector<Follower> followersOf(Coupling c) {
  switch (c) {
    case Coupling::CrossBranch:
      return {{"finger_r", "finger_l", -1.3, 0.2}, {"slider_b", "slider_a", 1.0, 0.0}};
    case Coupling::SameBranch:
      return {{"tip_l", "finger_l", 0.7, -0.1}};
    case Coupling::All:
      return {{"finger_r", "finger_l", -1.3, 0.2},
              {"slider_b", "slider_a", 1.0, 0.0},
              {"tip_l", "finger_l", 0.7, -0.1},
              {"tip_r", "finger_l", -2.6, 0.45}};
  }
  return {};
}

/// A wrist, a hand and two fingers with tips and two sliders: random inertias, axes and
/// placements; rotors, armature, a spring and friction on followers too. `mimic` false gives
/// the twin with every joint independent; `friction` false a conservative gripper.
inline Model gripper(Coupling coupling, JointType base, bool mimic, bool friction = true, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto placement = [&] {
    const Vector3 w(u(rng), u(rng), u(rng));
    return Transform(Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix(),
                     Vector3(0.1 * u(rng), 0.1 * u(rng), 0.1 + 0.05 * u(rng)));
  };
  const auto joint = [&](const char* name, JointType type) {
    JointSpec s;
    s.name = name;
    s.type = type;
    s.placement = placement();
    s.axis = Vector3(u(rng), u(rng), u(rng)).normalized();
    return s;
  };
  const bool cross = coupling != Coupling::SameBranch, same = coupling != Coupling::CrossBranch;
  const bool chain = coupling == Coupling::All;
  ModelBuilder b("gripper");
  int root = 0;
  if (base == JointType::FreeFlyer) {
    JointSpec s;
    s.name = "base";
    s.type = JointType::FreeFlyer;
    root = b.addBody("base", 0, s, randomInertia(rng));
  }
  const int wrist = b.addBody("wrist", root, joint("wrist", JointType::Revolute), randomInertia(rng));
  const int hand = b.addBody("hand", wrist, joint("hand", JointType::Revolute), randomInertia(rng));
  JointSpec finger_l = joint("finger_l", JointType::Revolute);
  finger_l.rotor_inertia = 2e-3;
  finger_l.gear_ratio = 20.0;
  finger_l.viscous_friction = friction ? 0.05 : 0.0;
  const int fl = b.addBody("finger_l", hand, finger_l, randomInertia(rng));
  JointSpec finger_r = joint("finger_r", JointType::Revolute);
  finger_r.armature = 0.01;
  finger_r.rotor_inertia = 1e-3;
  finger_r.gear_ratio = 5.0;
  finger_r.viscous_friction = friction ? 0.2 : 0.0;
  finger_r.coulomb_friction = friction ? 0.1 : 0.0;
  if (mimic && cross) finger_r.mimic = MimicSpec{"finger_l", -1.3, 0.2};
  const int fr = b.addBody("finger_r", hand, finger_r, randomInertia(rng));
  JointSpec tip_l = joint("tip_l", JointType::Revolute);
  tip_l.compliance = JointCompliance{.stiffness = 3.0, .damping = friction ? 0.01 : 0.0, .rest = 0.05};
  if (mimic && same) tip_l.mimic = MimicSpec{"finger_l", 0.7, -0.1};
  const int tl = b.addBody("tip_l", fl, tip_l, randomInertia(rng));
  b.addFixedBody("tcp", tl, placement(), randomInertia(rng));
  JointSpec tip_r = joint("tip_r", JointType::Revolute);
  if (mimic && chain) tip_r.mimic = MimicSpec{"finger_r", 2.0, 0.05};  // a follower's follower
  b.addBody("tip_r", fr, tip_r, randomInertia(rng));
  b.addBody("slider_a", hand, joint("slider_a", JointType::Prismatic), randomInertia(rng));
  JointSpec slider_b = joint("slider_b", JointType::Prismatic);
  if (mimic && cross) slider_b.mimic = MimicSpec{"slider_a"};  // URDF's defaults: 1 and 0
  b.addBody("slider_b", hand, slider_b, randomInertia(rng));
  return b.build();
}

}  // namespace freefloat::test
