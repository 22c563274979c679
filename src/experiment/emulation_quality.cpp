// How good an emulation is, beside Tables 4.1-4.2's errors (docs/campaign.md, "Emulation
// quality"): the errors as fractions of the free SR's own motion, the energy the interface
// exchanges, and the added mass the SR feels.
#include <cmath>

#include "freefloat/experiment/planar_campaign.hpp"

namespace freefloat {

std::array<std::optional<double>, 7> values(const EmulationQuality& q) {
  return {q.dr_frac, q.dpsi_frac, q.dtheta_frac, q.energy_net, q.energy_abs, q.added_mass, q.added_mass_frac};
}

namespace {

// Mean over the first n rows of each column's squared departure from its first row.
Eigen::ArrayXd meanSquareExcursion(const MatrixX& m, Eigen::Index n) {
  return (m.topRows(n).rowwise() - m.row(0)).colwise().squaredNorm().array().transpose() /
         static_cast<double>(n);
}

// d/dt of each column by central differences (one-sided at the ends), on the samples' own times.
MatrixX rate(const MatrixX& m, const std::vector<double>& t) {
  const Eigen::Index n = m.rows();
  MatrixX d = MatrixX::Zero(n, m.cols());
  if (n < 2) return d;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    d.row(k) = (m.row(b) - m.row(a)) / (t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)]);
  }
  return d;
}

}  // namespace

EmulationQuality emulationQuality(const SrTrajectory& run, const SrTrajectory& reference,
                                  bool identify_added_mass) {
  EmulationQuality q;
  const PlanarMetrics m = compare(run, reference);  // throws on an empty trajectory
  const Eigen::Index n = std::min(run.pose.rows(), reference.pose.rows());
  const Eigen::ArrayXd pose = meanSquareExcursion(reference.pose, n);
  q.dr_frac = excursionFraction(m.dr, std::sqrt(pose[0] + pose[1]));  // RMS |r_AT(t) − r_AT(0)|
  q.dpsi_frac = excursionFraction(m.dpsi, std::sqrt(pose[2]));
  q.dtheta_frac = excursionFraction(m.dtheta, std::sqrt(meanSquareExcursion(reference.joints, n).sum()));

  const Eigen::Index rows = run.wrench.rows();
  if (rows < 2 || static_cast<std::size_t>(rows) > run.t.size()) return q;  // a free run: no interface
  // The wrench the platform puts on the SR, −w, turned from e into the world by ψ (e and b
  // coincide but for the sensor's μm deflection); it meets b's world velocity and ψ̇.
  MatrixX force(rows, 2);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double c = std::cos(run.pose(k, 2)), s = std::sin(run.pose(k, 2));
    force.row(k) << -(c * run.wrench(k, 0) - s * run.wrench(k, 1)),
        -(s * run.wrench(k, 0) + c * run.wrench(k, 1));
  }
  const MatrixX velocity = rate(run.pose.topRows(rows), run.t);
  double net = 0.0, absolute = 0.0, previous = 0.0;
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double power = force.row(k).dot(velocity.row(k).head<2>()) - run.wrench(k, 2) * velocity(k, 2);
    if (k > 0) {  // the trapezoid rule on the ticks
      const double h = run.t[static_cast<std::size_t>(k)] - run.t[static_cast<std::size_t>(k - 1)];
      net += 0.5 * h * (previous + power);
      absolute += 0.5 * h * (std::abs(previous) + std::abs(power));
    }
    previous = power;
  }
  q.energy_net = net;
  q.energy_abs = absolute;

  // Added mass: F = −m_a a on the whole SR (Newton: a the CoM's acceleration, ṗ/m; the base's
  // also holds the arm's internal motion), fitted integrated, ∫₀ᵗF + m_a (v − v(0)) = 0 with
  // v = p/m read off the recorded momentum: differentiating p would weigh the sensor's 220 Hz
  // mode (where the spring, F = m a, accelerates the SR: the fit returns −m) Ω²/ω² = 10⁶ times
  // more than the excitation; integrating weighs it Ω/ω times less than differentiating does.
  // Identifiable only if a force besides the interface's accelerates the SR (the thrusters; in
  // FF, not HIL, whose reference's thrusts the platform supplies): where the reference's
  // momentum is constant, ṗ = F and the fit returns −m whatever the emulation.
  if (!identify_added_mass || !(run.mass > 0.0) || reference.momentum.rows() < 2) return q;
  const MatrixX reference_force = rate(reference.momentum.leftCols(2), reference.t);
  if (!(std::sqrt(reference_force.rowwise().squaredNorm().mean()) > kMinExternalForce)) return q;
  double fit = 0.0, norm = 0.0;
  Eigen::Vector2d impulse = Eigen::Vector2d::Zero();
  for (Eigen::Index k = 1; k < rows; ++k) {
    const double h = run.t[static_cast<std::size_t>(k)] - run.t[static_cast<std::size_t>(k - 1)];
    impulse += 0.5 * h * (force.row(k) + force.row(k - 1)).transpose();  // the trapezoid rule
    const Eigen::Vector2d dv =
        (run.momentum.row(k).head<2>() - run.momentum.row(0).head<2>()).transpose() / run.mass;
    fit += impulse.dot(dv);
    norm += dv.squaredNorm();
  }
  if (!(norm > 0.0)) return q;
  q.added_mass = -fit / norm;
  q.added_mass_frac = *q.added_mass / run.mass;
  return q;
}

}  // namespace freefloat
