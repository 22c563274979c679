#include "freefloat/multibody/configuration.hpp"

#include <Eigen/Geometry>

#include "freefloat/multibody/mimic.hpp"

namespace freefloat {

namespace {

// SE(3) exponential of a body twist [v; ω] (Murray, Li, Sastry, eq. 2.36), as (R, p).
void se3Exp(const Vector3& v, const Vector3& w, Matrix3& R, Vector3& p) {
  const double theta = w.norm();
  const Matrix3 W = skew(w);
  double a, b;  // (1 − cos θ)/θ², (θ − sin θ)/θ³, series near 0
  if (theta < 1e-6) {
    a = 0.5 - theta * theta / 24.0;
    b = 1.0 / 6.0 - theta * theta / 120.0;
    R = Matrix3::Identity() + W + 0.5 * W * W;
  } else {
    a = (1.0 - std::cos(theta)) / (theta * theta);
    b = (theta - std::sin(theta)) / (theta * theta * theta);
    R = Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
  }
  p = (Matrix3::Identity() + a * W + b * W * W) * v;
}

void se3Log(const Matrix3& R, const Vector3& p, Vector3& v, Vector3& w) {
  const Eigen::AngleAxisd aa(R);
  w = aa.angle() * aa.axis();
  const double theta = aa.angle();
  const Matrix3 W = skew(w);
  double c;  // V⁻¹ = I − ½ W + c W², c = (1 − θ sin θ / (2 (1 − cos θ))) / θ²
  if (theta < 1e-6)
    c = 1.0 / 12.0;
  else
    c = (1.0 - theta * std::sin(theta) / (2.0 * (1.0 - std::cos(theta)))) / (theta * theta);
  v = (Matrix3::Identity() - 0.5 * W + c * W * W) * p;
}

}  // namespace

void integrate(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v,
               double dt, Eigen::Ref<VectorX> q_out) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type != JointType::FreeFlyer) {
      q_out.segment(j.idx_q, j.nq) = q.segment(j.idx_q, j.nq) + dt * v.segment(j.idx_v, j.nv);
      continue;
    }
    const Eigen::Quaterniond quat(q[j.idx_q + 6], q[j.idx_q + 3], q[j.idx_q + 4], q[j.idx_q + 5]);
    const Matrix3 R0 = quat.normalized().toRotationMatrix();
    Matrix3 dR;
    Vector3 dp;
    se3Exp(dt * v.segment<3>(j.idx_v), dt * v.segment<3>(j.idx_v + 3), dR, dp);
    q_out.segment<3>(j.idx_q) = q.segment<3>(j.idx_q) + R0 * dp;
    Eigen::Quaterniond out(R0 * dR);
    out.normalize();
    if (out.coeffs().dot(quat.coeffs()) < 0.0) out.coeffs() *= -1.0;  // keep the hemisphere
    q_out.segment<4>(j.idx_q + 3) = out.coeffs();                     // Eigen's coeffs() order is x y z w
  }
}

void difference(const Model& model, const Eigen::Ref<const VectorX>& q0, const Eigen::Ref<const VectorX>& q1,
                Eigen::Ref<VectorX> v_out) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type != JointType::FreeFlyer) {
      v_out.segment(j.idx_v, j.nv) = q1.segment(j.idx_q, j.nq) - q0.segment(j.idx_q, j.nq);
      continue;
    }
    const auto rot = [&](const Eigen::Ref<const VectorX>& q) {
      return Eigen::Quaterniond(q[j.idx_q + 6], q[j.idx_q + 3], q[j.idx_q + 4], q[j.idx_q + 5])
          .normalized()
          .toRotationMatrix();
    };
    const Matrix3 R0 = rot(q0), R1 = rot(q1);
    Vector3 v, w;
    se3Log(R0.transpose() * R1, R0.transpose() * (q1.segment<3>(j.idx_q) - q0.segment<3>(j.idx_q)), v, w);
    v_out.segment<3>(j.idx_v) = v;
    v_out.segment<3>(j.idx_v + 3) = w;
  }
}

void configurationRate(const Model& model, const Eigen::Ref<const VectorX>& q,
                       const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> qdot) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type != JointType::FreeFlyer) {
      qdot.segment(j.idx_q, j.nq) = v.segment(j.idx_v, j.nv);
      continue;
    }
    const Eigen::Quaterniond quat(q[j.idx_q + 6], q[j.idx_q + 3], q[j.idx_q + 4], q[j.idx_q + 5]);
    qdot.segment<3>(j.idx_q) = quat.toRotationMatrix() * v.segment<3>(j.idx_v);
    const Eigen::Quaterniond w(0.0, v[j.idx_v + 3], v[j.idx_v + 4], v[j.idx_v + 5]);
    qdot.segment<4>(j.idx_q + 3) = 0.5 * (quat * w).coeffs();
  }
}

void normalize(const Model& model, Eigen::Ref<VectorX> q) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type == JointType::FreeFlyer) q.segment<4>(j.idx_q + 3).normalize();
  }
}

VectorX randomConfiguration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal;
  VectorX q(model.nq());
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Prismatic: {
        if (j.isMimic()) break;  // it follows its leader, whose range its limits narrowed
        const JointLimits limits = model.hasMimic() ? coupledLimits(model, i) : j.limits;
        const double span = j.type == JointType::Revolute ? M_PI : 1.0;
        const double lo = std::isfinite(limits.lower) ? limits.lower : -span;
        const double hi = std::isfinite(limits.upper) ? limits.upper : span;
        q[j.idx_q] = lo + 0.5 * (unit(rng) + 1.0) * (hi - lo);
        break;
      }
      case JointType::Planar:
        q.segment<3>(j.idx_q) << unit(rng), unit(rng), M_PI * unit(rng);
        break;
      case JointType::FreeFlyer: {
        q.segment<3>(j.idx_q) << unit(rng), unit(rng), unit(rng);
        Eigen::Vector4d quat(normal(rng), normal(rng), normal(rng), normal(rng));
        q.segment<4>(j.idx_q + 3) = quat.normalized();
        break;
      }
    }
  }
  return q;
}

}  // namespace freefloat
