#pragma once
// MuJoCo's twin of a freefloat Model, and the conversions between the two engines' state and
// generalised vectors. They differ only at a free-flyer root:
//   freefloat q = [p; qx qy qz qw], v = [v_B; ω_B]      (linear and angular in the body frame)
//   MuJoCo qpos = [p; qw qx qy qz], qvel = [ṗ_W; ω_B]  (linear in the world frame, 2.2.2)
// With R the body's orientation: ṗ_W = R v_B, p̈_W = R (v̇_B + ω_B × v_B), and by duality of
// power the linear part of a generalised force is R f_B. Angular parts are identical.
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "freefloat/multibody/kinematics.hpp"

namespace freefloat::bench {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Compiles MJCF text through MuJoCo's in-memory VFS; throws std::runtime_error with
/// MuJoCo's message.
MjModelPtr compileMjcf(const std::string& xml);

/// writeMjcf + compileMjcf, then checks that MuJoCo's bodies, qpos and dof addresses are
/// freefloat's (the conversions below rely on it).
MjModelPtr mujocoTwin(const Model& model);

/// Writes freefloat's (q, v) into d->qpos, d->qvel.
void setMujocoState(const Model& model, ConstVectorRef q, ConstVectorRef v, const mjModel* m, mjData* d);

/// A generalised force (τ, qfrc_*) in MuJoCo's coordinates.
VectorX toMujocoForce(const Model& model, ConstVectorRef q, ConstVectorRef tau);

/// A generalised acceleration (q̈ = v̇) in MuJoCo's coordinates: needs v for the ω × v term.
VectorX toMujocoAcceleration(const Model& model, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a);

/// The mass matrix in MuJoCo's coordinates: Tᵀ M T with v_freefloat = T qvel.
MatrixX toMujocoMassMatrix(const Model& model, ConstVectorRef q, const MatrixX& M);

}  // namespace freefloat::bench
