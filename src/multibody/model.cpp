#include "freefloat/multibody/model.hpp"

#include <algorithm>

namespace freefloat {

std::string_view toString(JointType t) {
  switch (t) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Planar:
      return "planar";
    case JointType::FreeFlyer:
      return "floating";
  }
  return "unknown";
}

namespace {
std::optional<int> find(const auto& index, std::string_view name) {
  const auto it = index.find(name);
  if (it == index.end()) return std::nullopt;
  return it->second;
}
}  // namespace

void Model::indexNames() {
  body_index_.clear();
  joint_index_.clear();
  frame_index_.clear();
  body_index_.reserve(body_names_.size());
  joint_index_.reserve(joints_.size());
  frame_index_.reserve(frames_.size());
  // emplace keeps the first of equal names, as a front-to-back scan would find.
  for (std::size_t i = 0; i < body_names_.size(); ++i)
    body_index_.emplace(body_names_[i], static_cast<int>(i));
  for (std::size_t i = 1; i < joints_.size(); ++i) joint_index_.emplace(joints_[i].name, static_cast<int>(i));
  for (std::size_t i = 0; i < frames_.size(); ++i) frame_index_.emplace(frames_[i].name, static_cast<int>(i));
}

std::optional<int> Model::bodyId(std::string_view name) const { return find(body_index_, name); }
std::optional<int> Model::jointId(std::string_view name) const {
  if (name.empty()) return std::nullopt;  // the world's placeholder joint (index 0) is unnamed
  return find(joint_index_, name);
}
Model Model::withGravity(const Vector3& gravity) const {
  Model m = *this;
  m.gravity_ = gravity;
  if (independent_) m.independent_ = std::make_shared<const Model>(independent_->withGravity(gravity));
  return m;
}

Model Model::withInertia(int body, const Inertia& inertia) const {
  Model m = *this;
  if (independent_) m.independent_ = std::make_shared<const Model>(independent_->withInertia(body, inertia));
  m.total_mass_ += inertia.mass - inertias_.at(body).mass;
  m.inertias_.at(body) = inertia;
  return m;
}

std::optional<int> Model::frameId(std::string_view name) const { return find(frame_index_, name); }

VectorX Model::neutralConfiguration() const {
  VectorX q = VectorX::Zero(nq_);
  for (int i = 1; i < nbodies(); ++i)
    if (joint(i).type == JointType::FreeFlyer) q[joint(i).idx_q + 6] = 1.0;
  return q;
}

}  // namespace freefloat
