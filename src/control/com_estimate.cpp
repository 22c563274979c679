#include "freefloat/control/com_estimate.hpp"

#include <cmath>
#include <stdexcept>

#include "freefloat/multibody/center_of_mass.hpp"

namespace freefloat {

Vector2 comFromTorques(const Wrench6& w, double mass, double gravity, double height) {
  const double weight = mass * gravity;
  return {(w[4] - height * w[0]) / weight, -(w[3] + height * w[1]) / weight};
}

Vector2 inInertialFrame(double x, double y, double psi, const Vector2& c_e) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {x + c * c_e.x() - s * c_e.y(), y + s * c_e.x() + c * c_e.y()};
}

StaticComModel::StaticComModel(Model sr, const std::vector<std::string>& joints)
    : model_(std::move(sr)), data_(model_), q_(model_.neutralConfiguration()) {
  for (const std::string& name : joints) {
    const auto id = model_.jointId(name);
    if (!id || !model_.joint(*id).isOneDof())
      throw std::invalid_argument("static CoM model: no 1-DOF joint '" + name + "' in model '" +
                                  model_.name() + "'");
    q_index_.push_back(model_.joint(*id).idx_q);
  }
  for (int i = 1; i < model_.nbodies(); ++i) mass_ += model_.inertia(i).mass;
}

Vector3 StaticComModel::at(std::span<const double> joint_angles) {
  for (std::size_t k = 0; k < q_index_.size(); ++k) q_[q_index_[k]] = joint_angles[k];
  return centerOfMass(model_, data_, q_);  // the root at the neutral pose: world = frame b
}

}  // namespace freefloat
