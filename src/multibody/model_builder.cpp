#include "freefloat/multibody/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "freefloat/multibody/mimic.hpp"

namespace freefloat {

namespace {
int dofCount(JointType t, bool position) {
  switch (t) {
    case JointType::Revolute:
    case JointType::Prismatic:
      return 1;
    case JointType::Planar:
      return 3;
    case JointType::FreeFlyer:
      return position ? 7 : 6;
  }
  return 0;
}
/// A number as a file would write it (12 significant digits), for messages.
std::string shown(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

void checkMimicSpec(const JointSpec& spec) {
  const MimicSpec& m = *spec.mimic;
  const std::string who = "joint '" + spec.name + "' (mimic of '" + m.leader + "')";
  if (spec.type != JointType::Revolute && spec.type != JointType::Prismatic)
    throw ModelError(who + ": a " + std::string(toString(spec.type)) +
                     " joint cannot mimic; expected a revolute or prismatic joint");
  if (!std::isfinite(m.multiplier) || m.multiplier == 0.0)
    throw ModelError(who + ": multiplier " + shown(m.multiplier) +
                     "; expected a finite, non-zero number (0 would weld it: make it fixed)");
  if (!std::isfinite(m.offset))
    throw ModelError(who + ": offset " + shown(m.offset) + "; expected a finite number");
}

}  // namespace

ModelBuilder::ModelBuilder(std::string name) : name_(std::move(name)) {
  nodes_.push_back(Node{"world", -1, JointSpec{}, Inertia::Zero()});
  ids_.push_back(Weld{0, Transform::Identity()});
  frames_.push_back(Frame{"world", 0, Transform::Identity()});
}

int ModelBuilder::addBody(const std::string& name, int parent, const JointSpec& joint,
                          const Inertia& inertia) {
  if (parent < 0 || parent >= static_cast<int>(ids_.size()))
    throw ModelError("body '" + name + "': unknown parent id " + std::to_string(parent));
  const Weld& p = ids_[parent];
  JointSpec spec = joint;
  if (spec.type == JointType::Revolute || spec.type == JointType::Prismatic) {
    const double n = spec.axis.norm();
    if (!(n > 1e-12))
      throw ModelError("joint '" + spec.name + "': axis has zero length; expected a non-zero vector");
    spec.axis /= n;
  }
  if (spec.compliance && (spec.type == JointType::Planar || spec.type == JointType::FreeFlyer))
    throw ModelError("joint '" + spec.name + "': compliance needs a revolute or prismatic joint");
  if (spec.rotor_inertia != 0.0 && (spec.type == JointType::Planar || spec.type == JointType::FreeFlyer))
    throw ModelError("joint '" + spec.name + "': a rotor needs a revolute or prismatic joint");
  if (spec.mimic) checkMimicSpec(spec);
  spec.placement = p.X_BF * spec.placement;
  nodes_.push_back(Node{name, p.body, spec, inertia});
  ids_.push_back(Weld{static_cast<int>(nodes_.size()) - 1, Transform::Identity()});
  frames_.push_back(Frame{name, static_cast<int>(nodes_.size()) - 1, Transform::Identity()});
  return static_cast<int>(ids_.size()) - 1;
}

int ModelBuilder::addFixedBody(const std::string& name, int parent, const Transform& X_PB,
                               const Inertia& inertia) {
  if (parent < 0 || parent >= static_cast<int>(ids_.size()))
    throw ModelError("body '" + name + "': unknown parent id " + std::to_string(parent));
  const Weld p = ids_[parent];
  const Transform X_body = p.X_BF * X_PB;
  if (p.body != 0) nodes_[p.body].inertia += inertia.expressedIn(X_body);
  ids_.push_back(Weld{p.body, X_body});
  frames_.push_back(Frame{name, p.body, X_body});
  return static_cast<int>(ids_.size()) - 1;
}

const Inertia& ModelBuilder::bodyInertia(int id) const {
  if (id < 0 || id >= static_cast<int>(ids_.size()))
    throw ModelError("unknown body id " + std::to_string(id));
  return nodes_[ids_[id].body].inertia;
}

void ModelBuilder::setBodyInertia(int id, const Inertia& inertia) {
  if (id < 0 || id >= static_cast<int>(ids_.size()) || ids_[id].body == 0)
    throw ModelError("body id " + std::to_string(id) + " is not a moving body");
  nodes_[ids_[id].body].inertia = inertia;
}

void ModelBuilder::addFrame(const std::string& name, int body, const Transform& X_BF) {
  if (body < 0 || body >= static_cast<int>(ids_.size()))
    throw ModelError("frame '" + name + "': unknown body id " + std::to_string(body));
  const Weld& p = ids_[body];
  frames_.push_back(Frame{name, p.body, p.X_BF * X_BF});
}

Model ModelBuilder::buildTree(std::vector<int>& order) const {
  const int n = static_cast<int>(nodes_.size());
  std::vector<std::vector<int>> children(n);
  for (int i = 1; i < n; ++i) children[nodes_[i].parent].push_back(i);

  // Depth-first order, children in insertion order: a subtree is then contiguous. An explicit
  // stack, not recursion: a 20 000-link chain would overflow the call stack.
  order.clear();                  // new index → node
  std::vector<int> index(n, -1);  // node → new index
  order.reserve(n);
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    index[node] = static_cast<int>(order.size());
    order.push_back(node);
    for (auto c = children[node].rbegin(); c != children[node].rend(); ++c) stack.push_back(*c);
  }

  Model m;
  m.name_ = name_;
  m.gravity_ = gravity_;
  m.joints_.resize(n);
  m.inertias_.resize(n);
  m.body_names_.resize(n);
  m.subtree_end_.assign(n, 0);
  m.body_names_[0] = "world";
  m.joints_[0].name = "";
  int iq = 0, iv = 0;
  for (int k = 1; k < n; ++k) {
    const Node& node = nodes_[order[k]];
    Joint& j = m.joints_[k];
    const JointSpec& s = node.joint;
    j.name = s.name;
    j.type = s.type;
    j.parent = index[node.parent];
    j.placement = s.placement;
    j.axis = s.axis;
    for (int a = 0; a < 3; ++a)
      if (s.axis == Vector3::Unit(a)) j.aligned_axis = a;
    j.nq = dofCount(s.type, true);
    j.nv = dofCount(s.type, false);
    j.idx_q = iq;
    j.idx_v = iv;
    iq += j.nq;
    iv += j.nv;
    j.armature = s.armature;
    j.viscous_friction = s.viscous_friction;
    j.coulomb_friction = s.coulomb_friction;
    j.rotor_inertia = s.rotor_inertia;
    j.gear_ratio = s.gear_ratio;
    j.compliance = s.compliance;
    j.limits = s.limits;
    m.has_rotors_ = m.has_rotors_ || j.hasRotor();
    m.inertias_[k] = node.inertia;
    m.body_names_[k] = node.name;
    if (!(node.inertia.mass >= 0.0)) throw ModelError("body '" + node.name + "': mass must be >= 0");
    m.total_mass_ += node.inertia.mass;
  }
  m.nq_ = iq;
  m.nv_ = iv;
  for (int k = n - 1; k >= 1; --k) {
    auto& end = m.subtree_end_[k];
    end = std::max(end, k);
    auto& pend = m.subtree_end_[m.joints_[k].parent];
    pend = std::max(pend, end);
  }
  m.subtree_end_[0] = n - 1;

  m.parent_dof_.assign(iv, -1);
  m.dof_body_.assign(iv, 0);
  for (int k = 1; k < n; ++k) {
    const Joint& j = m.joints_[k];
    int above = -1;  // last dof of the nearest moving ancestor
    for (int p = j.parent; p > 0; p = m.joints_[p].parent) {
      const Joint& jp = m.joints_[p];
      if (jp.nv > 0) {
        above = jp.idx_v + jp.nv - 1;
        break;
      }
    }
    for (int d = 0; d < j.nv; ++d) {
      m.parent_dof_[j.idx_v + d] = d == 0 ? above : j.idx_v + d - 1;
      m.dof_body_[j.idx_v + d] = k;
    }
  }

  m.frames_ = frames_;
  for (Frame& f : m.frames_) f.body = index[f.body];
  m.indexNames();
  return m;
}

Model ModelBuilder::build() const {
  std::vector<int> order;
  Model full = buildTree(order);
  const int n = full.nbodies();
  std::vector<const MimicSpec*> declared(n, nullptr);  // by joint index
  for (int k = 1; k < n; ++k)
    if (const auto& m = nodes_[order[k]].joint.mimic) declared[k] = &*m;
  if (std::none_of(declared.begin(), declared.end(), [](const MimicSpec* m) { return m != nullptr; }))
    return full;

  // Resolve each follower to its root leader: q_k = m_k q_l + c_k and q_l = m_l q_r + c_l give
  // q_k = (m_k m_l) q_r + (m_k c_l + c_k). A loop of followers has no root: refused.
  Model m = full;
  for (int k = 1; k < n; ++k) {
    if (!declared[k]) continue;
    const Joint& follower = full.joint(k);
    JointMimic resolved{k, 1.0, 0.0};
    std::string path = "'" + follower.name + "'";
    std::vector<int> chain = {k};
    while (declared[resolved.leader]) {
      const MimicSpec& spec = *declared[resolved.leader];
      const std::string& who = full.joint(resolved.leader).name;
      const auto leader = full.jointId(spec.leader);
      if (!leader)
        throw ModelError("joint '" + who + "': mimics joint '" + spec.leader +
                         "', which does not exist; expected the name of a revolute or prismatic joint");
      if (*leader == resolved.leader)
        throw ModelError("joint '" + who + "': mimics itself; expected another joint");
      resolved.offset = resolved.multiplier * spec.offset + resolved.offset;
      resolved.multiplier *= spec.multiplier;
      resolved.leader = *leader;
      path += " -> '" + full.joint(*leader).name + "'";
      if (std::find(chain.begin(), chain.end(), *leader) != chain.end())
        throw ModelError("joint '" + follower.name + "': its mimic chain " + path +
                         " loops and never reaches an independent joint");
      chain.push_back(*leader);
    }
    const Joint& leader = full.joint(resolved.leader);
    if (leader.type != follower.type)
      throw ModelError("joint '" + follower.name + "' (" + std::string(toString(follower.type)) +
                       "): cannot mimic '" + leader.name + "' (" + std::string(toString(leader.type)) +
                       "); expected a leader of the same type, so that the multiplier is a pure number");
    m.joints_[k].mimic = resolved;
  }

  // The reduced coordinates: followers have none; everything else keeps its order.
  int iq = 0, iv = 0;
  for (int k = 1; k < n; ++k) {
    Joint& j = m.joints_[k];
    if (j.mimic) j.nq = j.nv = 0;
    j.idx_q = iq;
    j.idx_v = iv;
    iq += j.nq;
    iv += j.nv;
  }
  m.nq_ = iq;
  m.nv_ = iv;
  m.parent_dof_.assign(iv, -1);
  m.dof_body_.assign(iv, 0);
  for (int k = 1; k < n; ++k) {
    const Joint& j = m.joints_[k];
    int above = -1;
    for (int p = j.parent; p > 0 && above < 0; p = m.joints_[p].parent)
      if (m.joints_[p].nv > 0) above = m.joints_[p].idx_v + m.joints_[p].nv - 1;
    for (int d = 0; d < j.nv; ++d) {
      m.parent_dof_[j.idx_v + d] = d == 0 ? above : j.idx_v + d - 1;
      m.dof_body_[j.idx_v + d] = k;
    }
  }

  MimicMap& map = m.mimic_map_;
  for (int k = 1; k < n; ++k) {
    const Joint& j = m.joints_[k];
    const Joint& source = j.mimic ? m.joints_[j.mimic->leader] : j;
    const double factor = j.mimic ? j.mimic->multiplier : 1.0, offset = j.mimic ? j.mimic->offset : 0.0;
    for (int d = 0; d < full.joint(k).nq; ++d) {
      map.q_index.push_back(source.idx_q + d);
      map.q_factor.push_back(factor);
      map.q_offset.push_back(offset);
    }
    for (int d = 0; d < full.joint(k).nv; ++d) {
      map.v_index.push_back(source.idx_v + d);
      map.v_factor.push_back(factor);
    }
  }
  m.independent_ = std::make_shared<const Model>(std::move(full));

  // A follower's position limits bound its leader (docs/mimic.md): they must leave it room.
  for (int k = 1; k < n; ++k) {
    const Joint& j = m.joints_[k];
    if (!j.mimic) continue;
    const JointLimits limits = coupledLimits(m, j.mimic->leader);
    if (limits.lower > limits.upper)
      throw ModelError("joint '" + j.name + "': its limits [" + shown(j.limits.lower) + ", " +
                       shown(j.limits.upper) + "] at multiplier " + shown(j.mimic->multiplier) +
                       " and offset " + shown(j.mimic->offset) + " leave leader '" +
                       m.joints_[j.mimic->leader].name + "' no position within its own limits");
  }
  return m;
}

}  // namespace freefloat
