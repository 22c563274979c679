#include "mujoco_twin.hpp"

#include <array>
#include <cstring>
#include <stdexcept>

#include <Eigen/Geometry>

#include "mjcf_writer.hpp"

namespace freefloat::bench {

namespace {

// The free-flyer's world orientation R: its parent is the world, so X_PC is X_WB.
Matrix3 freeFlyerRotation(const Joint& j, ConstVectorRef q) {
  Transform X;
  jointPlacement(j, q.data() + j.idx_q, X);
  return X.rotation;
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

}  // namespace

MjModelPtr compileMjcf(const std::string& xml) {
  // mjVFS is ~2 MB (2000 names of 1000 chars): heap, not stack.
  const std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "freefloat_twin.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("compileMjcf: cannot add the MJCF to MuJoCo's VFS");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  std::array<char, 1024> error{};
  mjModel* m = mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size()));
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo rejected the MJCF: ") + error.data());
  return MjModelPtr(m);
}

MjModelPtr mujocoTwin(const Model& model) {
  MjModelPtr m = compileMjcf(writeMjcf(model));
  if (m->nbody != model.nbodies() || m->nq != model.nq() || m->nv != model.nv())
    throw std::runtime_error("mujocoTwin: MuJoCo's sizes differ from freefloat's for " + model.name());
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    const int jnt = m->body_jntadr[i];
    if (m->body_parentid[i] != j.parent || m->jnt_qposadr[jnt] != j.idx_q || m->jnt_dofadr[jnt] != j.idx_v)
      throw std::runtime_error("mujocoTwin: body " + model.bodyName(i) +
                               " is numbered differently in MuJoCo");
  }
  return m;
}

void setMujocoState(const Model& model, ConstVectorRef q, ConstVectorRef v, const mjModel* m, mjData* d) {
  Eigen::Map<VectorX>(d->qpos, m->nq) = q;
  Eigen::Map<VectorX>(d->qvel, m->nv) = v;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type != JointType::FreeFlyer) continue;
    Transform X;  // with the placement folded in: MuJoCo's free qpos is the world pose
    jointPlacement(j, q.data() + j.idx_q, X);
    const Eigen::Quaterniond quat(X.rotation);
    double* qpos = d->qpos + j.idx_q;
    Eigen::Map<Vector3>{qpos} = X.translation;
    qpos[3] = quat.w();
    qpos[4] = quat.x();
    qpos[5] = quat.y();
    qpos[6] = quat.z();
    Eigen::Map<Vector3>(d->qvel + j.idx_v) = X.rotation * v.segment<3>(j.idx_v);
  }
}

VectorX toMujocoForce(const Model& model, ConstVectorRef q, ConstVectorRef tau) {
  VectorX out = tau;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type == JointType::FreeFlyer)
      out.segment<3>(j.idx_v) = freeFlyerRotation(j, q) * tau.segment<3>(j.idx_v);
  }
  return out;
}

VectorX toMujocoAcceleration(const Model& model, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  VectorX out = a;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type != JointType::FreeFlyer) continue;
    const Vector3 v_lin = v.segment<3>(j.idx_v), w = v.segment<3>(j.idx_v + 3);
    out.segment<3>(j.idx_v) = freeFlyerRotation(j, q) * (a.segment<3>(j.idx_v) + w.cross(v_lin));
  }
  return out;
}

MatrixX toMujocoMassMatrix(const Model& model, ConstVectorRef q, const MatrixX& M) {
  MatrixX T = MatrixX::Identity(model.nv(), model.nv());
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type == JointType::FreeFlyer)
      T.block<3, 3>(j.idx_v, j.idx_v) = freeFlyerRotation(j, q).transpose();  // v_B = Rᵀ ṗ_W
  }
  return T.transpose() * M * T;
}

}  // namespace freefloat::bench
