// The integrators on the planar testbed with its default (Mini40) sensor: the largest stable
// step of each, its error against a tight reference over 10 s, and its speed; then the
// Coulomb smoothing width's effect on accuracy and on RK4's stable step (docs/plant.md).
// Prints markdown tables. Run: build/release/bench/freefloat_integrator_study [--quick]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "freefloat/integrate/dormand_prince.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/urdf_loader.hpp"

namespace ff = freefloat;

namespace {

std::string modelPath(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/models/" + file; }

// Inputs held for 5 ms (so every step below divides the hold): the SR's wheel and arm driven
// by sines, the RP's axes by slower ones. No controller: this measures the integrators.
constexpr double kHold = 5e-3;
void excitation(double t, ff::VectorX& u) {
  u.setZero();
  u[0] = 2.0 * std::sin(0.7 * t);   // rp_x (V)
  u[1] = 2.0 * std::cos(0.5 * t);   // rp_y
  u[2] = 1.0 * std::sin(0.9 * t);   // rp_psi
  u[3] = 12.0 * std::sin(1.5 * t);  // wheel
  for (int k = 0; k < 4; ++k) u[4 + k] = 4.0 * std::sin((0.9 + 0.4 * k) * t + k);
}

struct Trace {
  std::vector<ff::VectorX> q;   // at every hold instant
  std::vector<double> force_x;  // sensor Fx at every hold instant (0 without a sensor)
  bool stable = false;
  double wall = 0.0;       // s
  double mean_step = 0.0;  // s
};

using Input = void (*)(double, ff::VectorX&);

// The SR alone: its wheel and arm get the testbed's SR inputs (its u has no RP entries).
void srExcitation(double t, ff::VectorX& u) {
  ff::VectorX full(16);
  excitation(t, full);
  u.setZero();
  u.head(5) = full.segment(3, 5);
}

Trace simulate(ff::Plant& plant, const ff::IntegratorOptions& options, double duration,
               Input input = excitation) {
  const ff::Model& model = plant.model();
  auto integrator = ff::makeIntegrator(options);
  ff::VectorX q = model.neutralConfiguration(), v = ff::VectorX::Zero(model.nv()), u(plant.nu());
  Trace tr;
  const long holds = std::lround(duration / kHold);
  const auto start = std::chrono::steady_clock::now();
  try {
    for (long n = 0; n < holds; ++n) {
      const double t = static_cast<double>(n) * kHold;
      input(t, u);
      plant.setInput(u);
      integrator->advance(plant, t, t + kHold, q, v);
      if (v.cwiseAbs().maxCoeff() > 1e3) return tr;  // ran away: unstable
      tr.q.push_back(q);
      tr.force_x.push_back(plant.hasSensor() ? plant.sensorWrench(q, v)[0] : 0.0);
    }
  } catch (const ff::IntegrationError&) {
    return tr;
  }
  tr.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tr.stable = true;
  tr.mean_step = duration / static_cast<double>(integrator->stats().steps);
  return tr;
}

struct Error {
  double q = 0.0, force = 0.0;  // max over the hold instants of ‖q − q_ref‖∞ and |Fx − Fx_ref|
};

// The wheel's angle is left out of ‖Δq‖: its phase at ~100 rad/s says little about the
// emulation, and it would hide every other coordinate's error.
Error compare(const Trace& a, const Trace& ref, int skip_q) {
  Error e;
  for (std::size_t k = 0; k < ref.q.size(); ++k) {
    ff::VectorX d = (a.q[k] - ref.q[k]).cwiseAbs();
    d[skip_q] = 0.0;
    e.q = std::max(e.q, d.maxCoeff());
    e.force = std::max(e.force, std::abs(a.force_x[k] - ref.force_x[k]));
  }
  return e;
}

// Best of three wall times (the machine is shared): simulated seconds per wall second.
double speed(ff::Plant& plant, const ff::IntegratorOptions& o, double duration) {
  double best = 1e300;
  for (int r = 0; r < 3; ++r) best = std::min(best, simulate(plant, o, duration).wall);
  return duration / best;
}

const std::vector<int> kDivisions = {1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30, 40, 50, 100, 200};

// Largest step kHold / k (k in kDivisions) that runs the whole duration without running away.
std::optional<double> largestStableStep(ff::Plant& plant, ff::IntegratorKind kind, double duration,
                                        Input input = excitation) {
  for (int k : kDivisions) {
    const double h = kHold / k;
    if (simulate(plant, {.kind = kind, .step = h}, duration, input).stable) return h;
  }
  return std::nullopt;
}

void integratorTable(double duration) {
  ff::Plant plant(ff::loadPlantFile(modelPath("planar_testbed.yaml")));
  const int wheel = plant.model().joint(*plant.model().jointId("sr_wheel")).idx_q;
  std::printf("## Integrators on the planar testbed (Mini40 sensor, %.0f s, inputs held %.0f ms)\n\n",
              duration, kHold * 1e3);
  const Trace ref =
      simulate(plant, {.kind = ff::IntegratorKind::DormandPrince5, .rtol = 1e-12, .atol = 1e-14}, duration);
  std::printf("reference: dopri5 rtol 1e-12 atol 1e-14, mean step %.3g s, stable %d\n\n", ref.mean_step,
              ref.stable);
  std::printf(
      "| method | step (s) | max ‖Δq‖∞ but the wheel (m, rad) | max \\|ΔFx\\| (N) | simulated s per wall s "
      "|\n");
  std::printf("|---|---|---|---|---|\n");
  auto row = [&](const char* name, const ff::IntegratorOptions& o, const char* note) {
    const Trace tr = simulate(plant, o, duration);
    if (!tr.stable) {
      std::printf("| %s | %.4g%s | unstable | | |\n", name, o.step, note);
      return;
    }
    const Error e = compare(tr, ref, wheel);
    const double sps = speed(plant, o, duration);
    std::printf("| %s | %.4g%s | %.2e | %.2e | %.0f |\n", name,
                o.kind == ff::IntegratorKind::DormandPrince5 ? tr.mean_step : o.step, note, e.q, e.force,
                sps);
  };
  for (ff::IntegratorKind kind : {ff::IntegratorKind::RungeKutta4, ff::IntegratorKind::Rosenbrock2}) {
    const auto h = largestStableStep(plant, kind, duration);
    const std::string name(ff::toString(kind));
    if (h) {
      row(name.c_str(), {.kind = kind, .step = *h}, *h == kHold ? " (largest tried)" : " (largest stable)");
    } else {
      std::printf("| %s | none stable down to %.3g | | | |\n", name.c_str(), kHold / kDivisions.back());
    }
    if (!h || *h > 1e-3) row(name.c_str(), {.kind = kind, .step = 1e-3}, " (control period)");
    row(name.c_str(), {.kind = kind, .step = 2.5e-4}, "");
  }
  for (double rtol : {1e-4, 1e-6, 1e-8})
    row("dopri5", {.kind = ff::IntegratorKind::DormandPrince5, .rtol = rtol, .atol = rtol * 1e-3},
        rtol == 1e-4 ? " mean, rtol 1e-4" : (rtol == 1e-6 ? " mean, rtol 1e-6" : " mean, rtol 1e-8"));
  std::printf("\n");
}

void coulombTable(double duration) {
  std::printf("## Coulomb smoothing width on the planar SR (free-floating, %.0f s)\n\n", duration);
  auto make = [](double w_rot) {
    ff::PlantDescription d = ff::loadPlantFile(modelPath("planar_space_robot.yaml"));
    d.coulomb_width_rotary = w_rot;
    return d;
  };
  const ff::IntegratorOptions tight{.kind = ff::IntegratorKind::DormandPrince5, .rtol = 1e-10, .atol = 1e-12};
  ff::Plant sharp_plant(make(1e-4));
  const int wheel = sharp_plant.model().joint(*sharp_plant.model().jointId("sr_wheel")).idx_q;
  const Trace sharp = simulate(sharp_plant, tight, duration, srExcitation);
  std::printf(
      "model error: against width 1e-4 rad/s (dopri5 rtol 1e-10); step error: against the same width "
      "at dopri5 rtol 1e-10. Max ‖Δq‖∞ but the wheel, rad or m.\n\n");
  std::printf(
      "| width (rad/s) | model error | rk4 5 ms | rk4 1 ms | rk4 0.25 ms | ros2 5 ms | ros2 1 ms |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto cell = [&](ff::Plant& plant, const ff::IntegratorOptions& o, const Trace& ref) {
    const Trace tr = simulate(plant, o, duration, srExcitation);
    char buf[32];
    if (tr.stable) {
      std::snprintf(buf, sizeof buf, "%.1e", compare(tr, ref, wheel).q);
    } else {
      std::snprintf(buf, sizeof buf, "unstable");
    }
    return std::string(buf);
  };
  for (double w : {0.2, 0.05, 0.01, 0.002}) {
    ff::Plant plant(make(w));
    const Trace fine = simulate(plant, tight, duration, srExcitation);
    std::printf("| %g | %.1e | %s | %s | %s | %s | %s |\n", w, compare(fine, sharp, wheel).q,
                cell(plant, {.kind = ff::IntegratorKind::RungeKutta4, .step = 5e-3}, fine).c_str(),
                cell(plant, {.kind = ff::IntegratorKind::RungeKutta4, .step = 1e-3}, fine).c_str(),
                cell(plant, {.kind = ff::IntegratorKind::RungeKutta4, .step = 2.5e-4}, fine).c_str(),
                cell(plant, {.kind = ff::IntegratorKind::Rosenbrock2, .step = 5e-3}, fine).c_str(),
                cell(plant, {.kind = ff::IntegratorKind::Rosenbrock2, .step = 1e-3}, fine).c_str());
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const double duration = quick ? 1.0 : 10.0;
  integratorTable(duration);
  coulombTable(duration);
  return 0;
}
