#include "freefloat/multibody/momentum.hpp"

#include <utility>

#include "freefloat/multibody/mimic.hpp"

#include "mimic_projection.hpp"
#include "rotor.hpp"

namespace freefloat {

Force momentum(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, int root,
               const Vector3& point) {
  if (model.hasMimic()) [[unlikely]] {
    Data& full = detail::expandConfiguration(model, data, q);
    expandVelocity(model, v, data.v_independent);
    const Force h =
        momentum(model.independentModel(), full, data.q_independent, data.v_independent, root, point);
    detail::copyBodies(full, data);
    return h;
  }
  forwardKinematics(model, data, q, v);
  return momentum(model, std::as_const(data), v, root, point);
}

Force momentum(const Model& model, const Data& data, ConstVectorRef v, int root, const Vector3& point) {
  Force h_O;  // spatial momentum about the world origin, world coordinates
  const int first = std::max(root, 1);
  const int last = model.subtreeEnd(root);
  for (int i = first; i <= last; ++i) {
    const Joint& j = model.joint(i);
    Force h = model.inertia(i) * data.v[i];
    const bool rotor_on_subtree = root == 0 || i != root;
    if (j.hasRotor() && rotor_on_subtree) {
      // Rotor angular momentum J_m a (a·ω_parent + N q̇), axis a in body i coordinates.
      h.angular += j.rotor_inertia * detail::rotorSpinRate(j, data.v[i], v[j.idx_v]) * j.axis;
    }
    h_O += data.X_world[i].act(h);
  }
  return {h_O.angular - point.cross(h_O.linear), h_O.linear};
}

}  // namespace freefloat
