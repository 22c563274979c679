#include "freefloat/plant/limit_stops.hpp"

#include <cmath>

#include "freefloat/multibody/crba.hpp"

namespace freefloat {

std::vector<LimitStop> makeLimitStops(const Model& model, Data& data, const LimitStopOptions& options) {
  std::vector<LimitStop> stops;
  if (!options.enabled) return stops;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (!j.isOneDof() || j.compliance || !std::isfinite(j.limits.lower) || !std::isfinite(j.limits.upper) ||
        !(j.limits.lower < j.limits.upper))
      continue;
    stops.push_back({.joint = j.name,
                     .idx_q = j.idx_q,
                     .idx_v = j.idx_v,
                     .lower = j.limits.lower,
                     .upper = j.limits.upper});
  }
  if (stops.empty()) return stops;
  // (M⁻¹)ᵢᵢ from one factorisation: a column of M⁻¹ per stop.
  const Eigen::LDLT<MatrixX> ldlt(crba(model, data, model.neutralConfiguration()));
  const double omega = 1.0 / options.time_constant;
  VectorX e = VectorX::Zero(model.nv());
  for (LimitStop& s : stops) {
    e[s.idx_v] = 1.0;
    const double m_eff = 1.0 / ldlt.solve(e)[s.idx_v];
    e[s.idx_v] = 0.0;
    s.stiffness = m_eff * omega * omega;
    s.damping = 2.0 * options.damping_ratio * m_eff * omega;
  }
  return stops;
}

void addLimitStopForces(std::span<const LimitStop> stops, ConstVectorRef q, ConstVectorRef v,
                        Eigen::Ref<VectorX> tau) {
  for (const LimitStop& s : stops) {
    const double x = q[s.idx_q], xd = v[s.idx_v];
    if (x > s.upper)
      tau[s.idx_v] += std::min(0.0, -s.stiffness * (x - s.upper) - s.damping * xd);
    else if (x < s.lower)
      tau[s.idx_v] += std::max(0.0, -s.stiffness * (x - s.lower) - s.damping * xd);
  }
}

void addLimitStopStiffness(std::span<const LimitStop> stops, ConstVectorRef q, Eigen::Ref<VectorX> k,
                           Eigen::Ref<VectorX> d) {
  for (const LimitStop& s : stops)
    if (s.engaged(q[s.idx_q])) {
      k[s.idx_v] += s.stiffness;
      d[s.idx_v] += s.damping;
    }
}

}  // namespace freefloat
