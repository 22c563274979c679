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
template <class Range, class Name>
std::optional<int> findByName(const Range& r, std::string_view name, Name get) {
  for (std::size_t i = 0; i < r.size(); ++i)
    if (get(r[i]) == name) return static_cast<int>(i);
  return std::nullopt;
}
}  // namespace

std::optional<int> Model::bodyId(std::string_view name) const {
  return findByName(body_names_, name, [](const std::string& s) -> std::string_view { return s; });
}
std::optional<int> Model::jointId(std::string_view name) const {
  auto id = findByName(joints_, name, [](const Joint& j) -> const std::string& { return j.name; });
  if (id && *id == 0) return std::nullopt;  // the world has no joint
  return id;
}
Model Model::withInertia(int body, const Inertia& inertia) const {
  Model m = *this;
  m.total_mass_ += inertia.mass - inertias_.at(body).mass;
  m.inertias_.at(body) = inertia;
  return m;
}

std::optional<int> Model::frameId(std::string_view name) const {
  return findByName(frames_, name, [](const Frame& f) -> const std::string& { return f.name; });
}

VectorX Model::neutralConfiguration() const {
  VectorX q = VectorX::Zero(nq_);
  for (int i = 1; i < nbodies(); ++i)
    if (joint(i).type == JointType::FreeFlyer) q[joint(i).idx_q + 6] = 1.0;
  return q;
}

}  // namespace freefloat
