#pragma once
// Assembles a Model body by body; `build()` checks it and fixes the depth-first order.
#include <stdexcept>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// Thrown for a model that cannot be built (programming or input error, with the reason).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Makes a joint follow another (URDF <mimic>): q = multiplier · q_leader + offset. The joint
/// keeps its body and placement; only its coordinate goes (docs/mimic.md).
struct MimicSpec {
  std::string leader;  ///< the leader's joint name; it may be declared after the follower
  double multiplier = 1.0;
  double offset = 0.0;
};

/// What a body's joint is: kind, placement in the parent, axis, drive, passive terms.
struct JointSpec {
  std::string name;
  JointType type = JointType::Revolute;
  Transform placement;              ///< X_PJ
  Vector3 axis = Vector3::UnitZ();  ///< normalised by the builder; must not be zero
  double armature = 0.0;
  double viscous_friction = 0.0;
  double coulomb_friction = 0.0;
  double rotor_inertia = 0.0;
  double gear_ratio = 1.0;
  std::optional<JointCompliance> compliance;
  JointLimits limits;
  std::optional<MimicSpec> mimic;  ///< revolute or prismatic, following a joint of its own type
};

class ModelBuilder {
 public:
  explicit ModelBuilder(std::string name = "model");

  /// Adds a body moved by `joint` relative to body `parent` (0 = world, or an id returned
  /// earlier). Returns the new body's builder id. Its frame of the same name is added.
  int addBody(const std::string& name, int parent, const JointSpec& joint, const Inertia& inertia);

  /// Welds a body to `parent` (a URDF fixed joint): its inertia merges into the parent's,
  /// and it stays reachable as a frame. Returns the builder id to hang further bodies on.
  int addFixedBody(const std::string& name, int parent, const Transform& X_PB, const Inertia& inertia);

  /// Adds a named frame on a body.
  void addFrame(const std::string& name, int body, const Transform& X_BF);

  void setGravity(const Vector3& g) { gravity_ = g; }

  /// The inertia of the moving body that builder id `id` lives on, welded bodies merged, in
  /// that body's frame; the world's is zero. For loaders that check or repair merged bodies.
  [[nodiscard]] const Inertia& bodyInertia(int id) const;
  /// Replaces that body's inertia (not the world's).
  void setBodyInertia(int id, const Inertia& inertia);

  /// Checks and freezes the tree: bodies reordered depth-first (children in insertion
  /// order), indices assigned, mimic joints resolved to their root leader and reduced out of
  /// q and v. Throws ModelError naming the offending body or joint.
  [[nodiscard]] Model build() const;

 private:
  struct Node {
    std::string name;
    int parent = 0;  // builder id of the moving ancestor (0 = world)
    JointSpec joint;
    Inertia inertia;  // in the node's own frame
  };
  [[nodiscard]] Model buildTree(std::vector<int>& order) const;  // every joint independent
  struct Weld {  // a fixed body: builder id → (moving body, X_BF)
    int body;
    Transform X_BF;
  };
  std::string name_;
  std::vector<Node> nodes_;    // nodes_[0] = world
  std::vector<Weld> ids_;      // builder id → where it lives
  std::vector<Frame> frames_;  // body fields are builder node indices until build()
  Vector3 gravity_{0.0, 0.0, -9.81};
};

}  // namespace freefloat
