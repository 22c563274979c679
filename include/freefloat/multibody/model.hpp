#pragma once
// The immutable description of a kinematic tree: bodies, joints, inertias, drives, frames.
// Built once by a ModelBuilder or a loader; algorithms take it by const reference.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "freefloat/multibody/joint.hpp"
#include "freefloat/spatial/inertia.hpp"

namespace freefloat {

/// A named frame rigidly attached to a body (a URDF link merged by a fixed joint, a tool
/// point, a sensor origin).
struct Frame {
  std::string name;
  int body = 0;         ///< body index (0 = world)
  Transform placement;  ///< X_BF: the frame in its body
};

class ModelBuilder;

/// How the coordinates of a model's independent tree follow its own (mimic joints):
/// entry k of the independent q is q_factor[k] · q[q_index[k]] + q_offset[k], entry k of
/// its v is v_factor[k] · v[v_index[k]]. The velocity map is the matrix G of v_full = G v.
struct MimicMap {
  std::vector<int> q_index, v_index;
  std::vector<double> q_factor, q_offset, v_factor;
};

/// Body 0 is the world. Body i (1 ≤ i < nbodies) is moved by joint i from its parent
/// body parent(i) < i; bodies are in depth-first order, so a subtree is a contiguous range.
class Model {
 public:
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int nq() const { return nq_; }
  [[nodiscard]] int nv() const { return nv_; }
  [[nodiscard]] int nbodies() const { return static_cast<int>(joints_.size()); }  ///< incl. world
  [[nodiscard]] int njoints() const { return nbodies() - 1; }

  [[nodiscard]] const Joint& joint(int i) const { return joints_[i]; }
  [[nodiscard]] int parent(int i) const { return joints_[i].parent; }
  /// Body i's inertia in its own frame (fixed children merged in).
  [[nodiscard]] const Inertia& inertia(int i) const { return inertias_[i]; }
  [[nodiscard]] const std::string& bodyName(int i) const { return body_names_[i]; }
  /// Last body of the subtree rooted at i: the subtree is [i, subtreeEnd(i)].
  [[nodiscard]] int subtreeEnd(int i) const { return subtree_end_[i]; }
  /// Number of velocity coordinates of the subtree rooted at i (joint i's own included);
  /// they are the contiguous range [joint(i).idx_v, joint(i).idx_v + nvSubtree(i)).
  [[nodiscard]] int nvSubtree(int i) const {
    const Joint& last = joints_[subtree_end_[i]];
    return last.idx_v + last.nv - joints_[i].idx_v;
  }
  /// Nearest velocity index above dof k on the path to the root, or −1 (CRBA's λ(k)).
  [[nodiscard]] int parentDof(int k) const { return parent_dof_[k]; }
  /// Body moved by velocity index k.
  [[nodiscard]] int dofBody(int k) const { return dof_body_[k]; }
  [[nodiscard]] bool hasRotors() const { return has_rotors_; }
  [[nodiscard]] const Vector3& gravity() const { return gravity_; }
  [[nodiscard]] double totalMass() const { return total_mass_; }

  [[nodiscard]] const std::vector<Frame>& frames() const { return frames_; }
  [[nodiscard]] std::optional<int> bodyId(std::string_view name) const;
  [[nodiscard]] std::optional<int> jointId(std::string_view name) const;
  [[nodiscard]] std::optional<int> frameId(std::string_view name) const;

  /// The configuration with every joint at zero (identity quaternion for a free-flyer).
  [[nodiscard]] VectorX neutralConfiguration() const;

  /// True when some joint mimics another: its coordinate is then not in q and v.
  [[nodiscard]] bool hasMimic() const { return independent_ != nullptr; }
  /// The same bodies and joints with every mimic joint given its own coordinate: the tree the
  /// algorithms run on for a mimic model before projecting through G. *this without mimic.
  [[nodiscard]] const Model& independentModel() const { return independent_ ? *independent_ : *this; }
  /// The map from this model's coordinates to independentModel()'s (empty without mimic).
  [[nodiscard]] const MimicMap& mimicMap() const { return mimic_map_; }

  /// A copy of this model under another gravity (world coordinates, m/s²).
  [[nodiscard]] Model withGravity(const Vector3& gravity) const;

  /// A copy of this model with body i's inertia replaced (i ≥ 1): a model error (MSR) or an
  /// identified value. The total mass follows.
  [[nodiscard]] Model withInertia(int body, const Inertia& inertia) const;

 private:
  friend class ModelBuilder;
  /// Name → first index, so lookups in a loop over a large model stay O(1) each.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  using NameIndex = std::unordered_map<std::string, int, NameHash, std::equal_to<>>;
  void indexNames();

  std::string name_;
  int nq_ = 0, nv_ = 0;
  std::vector<Joint> joints_;            // (nbodies), joints_[0] is the world's placeholder
  std::vector<Inertia> inertias_;        // (nbodies)
  std::vector<std::string> body_names_;  // (nbodies)
  std::vector<int> subtree_end_;         // (nbodies)
  std::vector<int> parent_dof_;          // (nv)
  std::vector<int> dof_body_;            // (nv)
  std::vector<Frame> frames_;
  NameIndex body_index_, joint_index_, frame_index_;
  Vector3 gravity_{0.0, 0.0, -9.81};
  double total_mass_ = 0.0;
  bool has_rotors_ = false;
  std::shared_ptr<const Model> independent_;  // immutable, so copies may share it
  MimicMap mimic_map_;
};

}  // namespace freefloat
