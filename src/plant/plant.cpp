#include "freefloat/plant/plant.hpp"

#include <cmath>

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"

namespace freefloat {

namespace {

int oneDofJoint(const Model& model, const std::string& name, const char* role) {
  const auto id = model.jointId(name);
  if (!id)
    throw PlantError(std::string(role) + " '" + name + "': no such joint in model '" + model.name() + "'");
  const Joint& j = model.joint(*id);
  if (j.isMimic())  // no coordinate of its own: its drive or spring acts through the leader
    throw PlantError(std::string(role) + " '" + name + "': a mimic of '" + model.joint(j.mimic->leader).name +
                     "' has no coordinate of its own; expected an independent joint (the leader)");
  if (!j.isOneDof())
    throw PlantError(std::string(role) + " '" + name + "': expected a revolute or prismatic joint, got " +
                     std::string(toString(j.type)));
  return *id;
}

// d/dx of F·coulombSign(x, w): the slope a linearly implicit method should see.
double coulombSlope(double force, double x, double width) {
  if (width <= 0.0 || force == 0.0) return 0.0;
  const double c = std::cosh(x / width);
  return force / (width * c * c);
}

}  // namespace

namespace {

PlantDescription tilted(PlantDescription d) {
  if (!d.platform_tilt.isZero()) {
    const Matrix3 R = rpyRotation(d.platform_tilt[0], d.platform_tilt[1], d.platform_tilt[2]);
    d.model = d.model.withGravity(R.transpose() * d.model.gravity());
  }
  return d;
}

}  // namespace

Plant::Plant(PlantDescription description) : desc_(tilted(std::move(description))), data_(desc_.model) {
  const Model& model = desc_.model;
  for (const DriveSpec& d : desc_.drives) {
    const Joint& j = model.joint(oneDofJoint(model, d.joint, "drive"));
    const DcMotorParameters& m = d.drive.motor;
    if (!(m.torque_constant > 0.0) || !(m.resistance > 0.0))
      throw PlantError("drive '" + d.joint + "': torque_constant and resistance must be > 0");
    if (!(d.drive.transmission.ratio > 0.0) || !(d.drive.transmission.efficiency > 0.0) ||
        d.drive.transmission.efficiency > 1.0)
      throw PlantError("drive '" + d.joint + "': expected a ratio > 0 and an efficiency in (0, 1]");
    // The rotor lives in the model; its ratio and the drive's must be one number.
    if (j.hasRotor() && std::abs(j.gear_ratio - d.drive.transmission.ratio) > 1e-6 * std::abs(j.gear_ratio))
      throw PlantError("drive '" + d.joint + "': transmission ratio " +
                       std::to_string(d.drive.transmission.ratio) +
                       " differs from the joint's rotor gear_ratio " + std::to_string(j.gear_ratio));
    drive_dof_.push_back(j.idx_v);
  }
  drive_out_.resize(desc_.drives.size());
  if (desc_.thrusters.size() > 0) {
    const auto body = model.bodyId(desc_.thruster_body);
    if (!body || *body == 0)
      throw PlantError("thrusters: no body '" + desc_.thruster_body + "' in the model");
    thruster_body_ = *body;
  }
  const auto nsensor = desc_.sensor_joints.size();
  if (nsensor != 0 && nsensor != 3 && nsensor != 6)
    throw PlantError("sensor: expected 3 or 6 compliant joints, got " + std::to_string(nsensor));
  for (std::size_t k = 0; k < nsensor; ++k) {
    const int id = oneDofJoint(model, desc_.sensor_joints[k], "sensor joint");
    if (!model.joint(id).compliance)
      throw PlantError("sensor joint '" + desc_.sensor_joints[k] + "': expected a compliant joint");
    if (k > 0 && model.parent(id) != sensor_bodies_.back())
      throw PlantError("sensor joint '" + desc_.sensor_joints[k] + "': expected the child of '" +
                       desc_.sensor_joints[k - 1] + "' (the sensor joints form a chain)");
    sensor_bodies_.push_back(id);
    sensor_dofs_.push_back(model.joint(id).idx_v);
  }
  coulomb_width_.assign(model.nv(), 0.0);
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.isOneDof())
      coulomb_width_[j.idx_v] =
          j.type == JointType::Prismatic ? desc_.coulomb_width_linear : desc_.coulomb_width_rotary;
  }
  if (!(desc_.limit_stops.time_constant > 0.0) || !(desc_.limit_stops.damping_ratio >= 0.0))
    throw PlantError("limit stops: expected time_constant > 0 and damping_ratio >= 0");
  stops_ = makeLimitStops(model, data_, desc_.limit_stops);
  u_ = VectorX::Zero(nu());
  memo_q_ = VectorX::Zero(model.nq());
  memo_v_ = VectorX::Zero(model.nv());
  memo_qdd_ = VectorX::Zero(model.nv());
  tau_ = VectorX::Zero(model.nv());
  tau_drive_ = VectorX::Zero(model.nv());
  external_.assign(model.nbodies(), Force::Zero());
}

std::vector<std::string> Plant::inputNames() const {
  std::vector<std::string> names;
  names.reserve(desc_.drives.size() + static_cast<std::size_t>(desc_.thrusters.size()));
  for (const DriveSpec& d : desc_.drives) names.push_back("V:" + d.joint);
  for (int k = 0; k < desc_.thrusters.size(); ++k) names.push_back("T" + std::to_string(k + 1));
  return names;
}

void Plant::setInput(ConstVectorRef u) {
  if (u.size() != nu())
    throw PlantError("input: expected " + std::to_string(nu()) + " values, got " + std::to_string(u.size()));
  u_ = u;
  memo_valid_ = false;
}

void Plant::driveForces(ConstVectorRef v, Eigen::Ref<VectorX> tau) {
  memo_valid_ = false;  // driveOutputs() is no longer the remembered evaluation's
  tau.setZero();
  for (std::size_t k = 0; k < desc_.drives.size(); ++k) {
    const int dof = drive_dof_[k];
    drive_out_[k] =
        evaluateDrive(desc_.drives[k].drive, u_[static_cast<Eigen::Index>(k)], v[dof], coulomb_width_[dof]);
    tau[dof] += drive_out_[k].joint_force;
  }
}

Force Plant::thrusterWrench() const {
  if (thruster_body_ < 0) return Force::Zero();
  return desc_.thrusters.bodyWrench(u_.tail(desc_.thrusters.size()));
}

void Plant::acceleration(double /*t*/, ConstVectorRef q, ConstVectorRef v, Eigen::Ref<VectorX> qdd) {
  // The loop samples the sensor where the integrator's last evaluation was (DOPRI5's FSAL
  // stage at the end of the period), under the same input: that q̈ is not computed twice.
  if (memo_valid_ && q == memo_q_ && v == memo_v_) {
    qdd = memo_qdd_;
    return;
  }
  passiveJointForces(desc_.model, q, v, tau_, coulomb_width_);
  addLimitStopForces(stops_, q, v, tau_);
  driveForces(v, tau_drive_);
  tau_ += tau_drive_;
  if (thruster_body_ >= 0) {
    external_[thruster_body_] = thrusterWrench();
    qdd = aba(desc_.model, data_, q, v, tau_, external_);
  } else {
    qdd = aba(desc_.model, data_, q, v, tau_);
  }
  memo_q_ = q;
  memo_v_ = v;
  memo_qdd_ = qdd;
  memo_valid_ = true;
}

void Plant::dynamics(ConstVectorRef x, ConstVectorRef u, Eigen::Ref<VectorX> xdot) {
  const Model& model = desc_.model;
  const int nq = model.nq(), nv = model.nv();
  setInput(u);
  configurationRate(model, x.head(nq), x.tail(nv), xdot.head(nq));
  acceleration(0.0, x.head(nq), x.tail(nv), xdot.tail(nv));
}

void Plant::stiffApproximation(ConstVectorRef q, ConstVectorRef v, Eigen::Ref<MatrixX> M,
                               Eigen::Ref<VectorX> k, Eigen::Ref<VectorX> d) {
  const Model& model = desc_.model;
  M = crba(model, data_, q);
  k.setZero();
  d.setZero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (!j.isOneDof()) continue;
    const double qd = v[j.idx_v];
    d[j.idx_v] = j.viscous_friction + coulombSlope(j.coulomb_friction, qd, coulomb_width_[j.idx_v]);
    if (j.compliance) {
      k[j.idx_v] = j.compliance->stiffness;
      d[j.idx_v] += j.compliance->damping;
    }
  }
  for (std::size_t n = 0; n < desc_.drives.size(); ++n) {
    const DcDrive& drive = desc_.drives[n].drive;
    const double N = drive.transmission.ratio, C = drive.motor.torque_constant;
    const int dof = drive_dof_[n];
    // Back-EMF and motor friction seen at the joint: −∂F/∂q̇ of III.12 (efficiency ignored).
    d[dof] += N * N * (C * C / drive.motor.resistance + drive.motor.viscous_friction) +
              coulombSlope(N * drive.motor.coulomb_friction, v[dof], coulomb_width_[dof]);
  }
  addLimitStopStiffness(stops_, q, k, d);
}

Transform Plant::sensorFrame(ConstVectorRef q) {
  forwardKinematics(desc_.model, data_, q);
  const int first = sensor_bodies_.front();
  return data_.X_world[desc_.model.parent(first)] * desc_.model.joint(first).placement;
}

Wrench6 Plant::sensorWrench(ConstVectorRef q, ConstVectorRef v) {
  if (!hasSensor()) throw PlantError("sensorWrench: the plant has no force-torque sensor");
  SensorAxes S;
  return springWrench(q, v, sensorFrame(q).inverse(), S);  // sensorFrame runs the kinematics
}

Wrench6 Plant::springWrench(ConstVectorRef q, ConstVectorRef v, const Transform& X_ew, SensorAxes& S) const {
  const Model& model = desc_.model;
  const int m = static_cast<int>(sensor_bodies_.size());
  S.resize(6, m);  // joint axes in e, [F; τ] pairing
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> sigma(m);
  for (int k = 0; k < m; ++k) {
    const Joint& j = model.joint(sensor_bodies_[k]);
    const Transform X_e_joint = X_ew * (data_.X_world[j.parent] * j.placement);
    const Motion s = X_e_joint.act(jointAxisMotion(j));
    S.col(k) << s.linear, s.angular;  // pairs with [F; τ]: sᵀw = v·F + ω·τ
    // III.25-27: the spring-damper's load; minus the passive force it puts on the SR.
    sigma[k] =
        j.compliance->stiffness * (q[j.idx_q] - j.compliance->rest) + j.compliance->damping * v[j.idx_v];
  }
  // w in the span of the axes (all of R⁶ for six joints): Sᵀ S α = σ, w = S α.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> StS = S.transpose() * S;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> alpha = StS.ldlt().solve(sigma);
  return S * alpha;
}

Wrench6 Plant::sensorWrench(ConstVectorRef q, ConstVectorRef v, ConstVectorRef qdd) {
  if (!hasSensor()) throw PlantError("sensorWrench: the plant has no force-torque sensor");
  if (sensor_bodies_.size() == 6) return sensorWrench(q, v);
  const Model& model = desc_.model;
  // The wrench the sensor's tip body passes to the SR's subtree (RNEA's body force after the
  // inbound pass), with the thrusters on; the SR's load on the sensor is its opposite.
  if (thruster_body_ >= 0) external_[thruster_body_] = thrusterWrench();
  rnea(model, data_, q, v, qdd, {.external = external_});
  const int tip = sensor_bodies_.back();
  const Force f_tip = data_.f[tip];
  const Transform X_ew = sensorFrame(q).inverse();  // runs the kinematics once for both parts
  SensorAxes S;
  const Wrench6 springs = springWrench(q, v, X_ew, S);
  const Force load = (X_ew * data_.X_world[tip]).act(f_tip);
  Wrench6 transmitted;
  transmitted << -load.linear, -load.angular;
  // Keep the springs' reading on the axes they carry; take the rest from the constraint.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> StS = S.transpose() * S;
  const Wrench6 out_of_plane = transmitted - S * StS.ldlt().solve(S.transpose() * transmitted);
  return springs + out_of_plane;
}

}  // namespace freefloat
