#include "freefloat/multibody/forward_dynamics.hpp"

#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/rnea.hpp"

namespace freefloat {

const VectorX& forwardDynamicsCholesky(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                       ConstVectorRef tau) {
  crba(model, data, q);
  nonLinearEffects(model, data, q, v);
  data.llt.compute(data.M);
  data.qdd = tau - data.nle;
  data.llt.solveInPlace(data.qdd);
  return data.qdd;
}

}  // namespace freefloat
