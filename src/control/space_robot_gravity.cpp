#include "freefloat/control/space_robot_gravity.hpp"

#include <utility>

#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/rnea.hpp"

namespace freefloat {

std::vector<std::string> subtreeBodies(const Model& model, int root) {
  std::vector<std::string> names;
  for (int i = root; i <= model.subtreeEnd(root); ++i) names.push_back(model.bodyName(i));
  return names;
}

EncodedConfiguration::EncodedConfiguration(const Model& model, const ControlContext& context,
                                           std::span<const std::string> required)
    : q_(model.neutralConfiguration()) {
  for (const std::string& j : required) (void)context.encoder(j);  // throws naming the joint
  for (std::size_t e = 0; e < context.encoders.size(); ++e)
    if (const auto id = model.jointId(context.encoders[e]); id && model.joint(*id).nq == 1)
      reads_.emplace_back(static_cast<int>(e), model.joint(*id).idx_q);
}

VectorX& EncodedConfiguration::update(const Measurement& m) {
  for (const auto& [e, i] : reads_) q_[i] = m.joint_positions[e];
  return q_;
}

namespace {

int firstSensorBody(const PlantDescription& d) {
  if (d.sensor_joints.empty()) throw PlantError("SR gravity model: the testbed has no force-torque sensor");
  const auto id = d.model.jointId(d.sensor_joints.front());
  if (!id) throw PlantError("SR gravity model: no sensor joint '" + d.sensor_joints.front() + "'");
  return *id;
}

PlantDescription pointMasses(const PlantDescription& testbed) {
  PlantDescription d = testbed;
  d.model = withMassMomentsOnly(testbed.model, subtreeBodies(testbed.model, firstSensorBody(testbed)));
  return d;
}

}  // namespace

SpaceRobotGravity::SpaceRobotGravity(const PlantDescription& testbed)
    : plant_(pointMasses(testbed)), tool_(firstSensorBody(testbed)) {
  const Model& m = plant_.model();
  if (testbed.sensor_joints.size() != 6)
    throw PlantError("SR gravity model: the sensor has " + std::to_string(testbed.sensor_joints.size()) +
                     " axes; the spatial testbed's has 6 (III.66-70)");
  mass_ = subtreeMass(m, tool_);
  // Each sensor joint's axis in e with the sensor undeflected: the joints' frames chain from e.
  Transform X_ej = Transform::Identity();
  for (const std::string& name : testbed.sensor_joints) {
    const Joint& j = m.joint(*m.jointId(name));
    if (!j.compliance) throw PlantError("SR gravity model: sensor joint '" + name + "' is not compliant");
    if (!sensor_dofs_.empty()) X_ej = X_ej * j.placement;
    const Motion s = X_ej.act(jointAxisMotion(j));
    Vector6 axis;
    axis << s.linear, s.angular;  // pairs with [F; τ]: sᵀw = v·F + ω·τ
    sensor_axes_.push_back(axis);
    sensor_stiffness_.push_back(j.compliance->stiffness);
    sensor_rest_.push_back(j.compliance->rest);
    sensor_dofs_.push_back(j.idx_v);
    sensor_bodies_.push_back(*m.jointId(name));
    sensor_q_.push_back(j.idx_q);
  }
  gravity_ = VectorX::Zero(m.nv());
}

void SpaceRobotGravity::deflect(const Wrench6& wrench, Eigen::Ref<VectorX> q) const {
  for (std::size_t k = 0; k < sensor_q_.size(); ++k)
    q[sensor_q_[k]] = sensor_rest_[k] + sensor_axes_[k].dot(wrench) / sensor_stiffness_[k];
}

void SpaceRobotGravity::update(ConstVectorRef q) {
  const Model& m = plant_.model();
  Data& data = plant_.data();
  gravity_ = generalizedGravity(m, data, q);  // III.75
  sensor_frame_ = plant_.sensorFrame(q);      // runs the kinematics, once for all below
  com_ = freefloat::centerOfMass(m, std::as_const(data), tool_);
  const Vector3 weight = mass_ * m.gravity();
  weight_ << weight, (com_ - sensor_frame_.translation).cross(weight);
  // III.72-74: at rest each sensor spring carries the weight of what lies past it, sᵢᵀ w = −gᵢ(q).
  // Solved for w over the joints' axes in e, this is Σm g at the SR's CoM as III.73 has it, and
  // also counts the sensor's own tool-side links exactly as the reading does.
  const Transform X_ew = sensor_frame_.inverse();
  Matrix6 S;
  Vector6 load;
  for (std::size_t k = 0; k < sensor_dofs_.size(); ++k) {
    const Joint& j = m.joint(sensor_bodies_[k]);
    const Motion a = (X_ew * (data.X_world[j.parent] * j.placement)).act(jointAxisMotion(j));
    S.col(static_cast<Eigen::Index>(k)) << a.linear, a.angular;
    load[static_cast<Eigen::Index>(k)] = -gravity_[sensor_dofs_[k]];
  }
  const Vector6 w = S.transpose().partialPivLu().solve(load);  // in e, [F; τ]
  expected_ << sensor_frame_.rotation * w.head<3>(), sensor_frame_.rotation * w.tail<3>();
}

}  // namespace freefloat
