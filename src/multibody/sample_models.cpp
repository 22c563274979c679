#include "freefloat/multibody/sample_models.hpp"

#include <Eigen/Geometry>

namespace freefloat {

namespace {
Matrix3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}
Vector3 randomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}
}  // namespace

Inertia randomInertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double m = 0.1 + 1.9 * u(rng);
  // Principal moments from a random box shape: always physically valid.
  const Vector3 dims(0.05 + 0.3 * u(rng), 0.05 + 0.3 * u(rng), 0.05 + 0.3 * u(rng));
  const Vector3 principal(m / 12.0 * (dims.y() * dims.y() + dims.z() * dims.z()),
                          m / 12.0 * (dims.x() * dims.x() + dims.z() * dims.z()),
                          m / 12.0 * (dims.x() * dims.x() + dims.y() * dims.y()));
  const Matrix3 R = randomRotation(rng);
  return Inertia::fromCenterOfMass(m, randomVector(rng, 0.2), R * principal.asDiagonal() * R.transpose());
}

Model randomTree(const RandomTreeOptions& o) {
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ModelBuilder b("random_tree");
  b.setGravity(o.gravity);
  std::vector<int> ids{0};
  const int planar_at = o.planar_joints ? std::max(2, o.bodies / 2) : -1;
  for (int k = 1; k <= o.bodies; ++k) {
    JointSpec s;
    s.name = "joint" + std::to_string(k);
    s.placement = Transform(randomRotation(rng), randomVector(rng, 0.3));
    s.axis = randomVector(rng, 1.0);
    if (o.aligned_axes)
      s.axis = (u(rng) < 0.5 ? -1.0 : 1.0) * Vector3::Unit(static_cast<int>(3.0 * u(rng)) % 3);
    int parent = ids.back();
    if (k == 1) {
      s.type = o.root;
      parent = 0;
    } else {
      if (u(rng) < o.branch_probability)
        parent = ids[1 + static_cast<std::size_t>(u(rng) * double(ids.size() - 1))];
      s.type =
          k == planar_at ? JointType::Planar : (u(rng) < 0.7 ? JointType::Revolute : JointType::Prismatic);
    }
    const bool one_dof = s.type == JointType::Revolute || s.type == JointType::Prismatic;
    if (one_dof && o.rotors && u(rng) < 0.6) {
      s.rotor_inertia = 1e-4 + 1e-3 * u(rng);
      s.gear_ratio = (s.type == JointType::Revolute ? 10.0 : 300.0) * (0.5 + u(rng));
    }
    if (one_dof && u(rng) < 0.3) s.armature = 0.01 * u(rng);
    if (one_dof && o.compliant && u(rng) < 0.2)
      s.compliance = JointCompliance{o.max_stiffness * (0.1 + 0.9 * u(rng)), 0.0, 0.1};
    ids.push_back(b.addBody("body" + std::to_string(k), parent, s, randomInertia(rng)));
    if (o.fixed_bodies && u(rng) < 0.2) {
      const int weld =
          b.addFixedBody("weld" + std::to_string(k), ids.back(),
                         Transform(randomRotation(rng), randomVector(rng, 0.2)), randomInertia(rng));
      ids.back() = weld;  // later bodies may hang on the welded one
    }
  }
  return b.build();
}

Model randomChain(int n, unsigned seed, bool rotors) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ModelBuilder b("random_chain_" + std::to_string(n));
  int parent = 0;
  for (int k = 1; k <= n; ++k) {
    JointSpec s;
    s.name = "joint" + std::to_string(k);
    s.type = JointType::Revolute;
    s.placement = Transform(randomRotation(rng), randomVector(rng, 0.3));
    s.axis = randomVector(rng, 1.0);
    if (rotors) {
      s.rotor_inertia = 1e-4;
      s.gear_ratio = 100.0;
    }
    parent = b.addBody("body" + std::to_string(k), parent, s, randomInertia(rng));
  }
  return b.build();
}

}  // namespace freefloat
