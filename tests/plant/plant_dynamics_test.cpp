// The plant in motion: a motor's step response, the free-floating planar SR's momentum under
// its own motors and under thrust, and its energy with friction and inputs off.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <tuple>

#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "plant_support.hpp"

namespace freefloat {
namespace {

// A rotor J_m geared N:1 to a light disc: the RE 65 with 12:1 on a table.
struct MotorRig {
  double J_m = 1.34e-4, N = 12.0, C = 0.123, R = 0.365;
  double I_link = 0.005 * 1.34e-4 * 144.0;  // 0.5 % of the reflected rotor
  PlantDescription description() const {
    ModelBuilder b("motor_rig");
    JointSpec j{.name = "axis", .rotor_inertia = J_m, .gear_ratio = N};
    Matrix3 I = Matrix3::Zero();
    I.diagonal() << I_link / 2, I_link / 2, I_link;
    b.addBody("table", 0, j, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), I));
    DcDrive drive{{.torque_constant = C, .resistance = R}, gearhead(N, 1.0)};
    return {.model = b.build(), .drives = {{"axis", drive}}};
  }
};

TEST(PlantDynamics, MotorStepResponseHasTimeConstantRJOverCSquared) {
  const MotorRig rig;
  Plant plant(rig.description());
  const double V = 10.0;
  plant.setInput(VectorX::Constant(1, V));
  // J q̈ N⁻¹ ... referred to the motor: (J_m + I/N²) ω̇_m = C (V − C ω_m)/R, so
  // ω(t) = ω_ss (1 − e^{−t/τ}), ω_ss = V/(C N), τ = R (J_m + I/N²) / C².
  const double tau_exact = rig.R * (rig.J_m + rig.I_link / (rig.N * rig.N)) / (rig.C * rig.C);
  const double tau_motor = rig.R * rig.J_m / (rig.C * rig.C);  // the datasheet's 3.23 ms [H4.1]
  const double w_ss = V / (rig.C * rig.N);
  auto integrator = makeIntegrator({.kind = IntegratorKind::RungeKutta4, .step = 1e-5});
  VectorX q = VectorX::Zero(1), v = VectorX::Zero(1);
  double t = 0.0, t63 = -1.0, w_prev = 0.0, worst = 0.0;
  const double target = (1.0 - std::exp(-1.0)) * w_ss;
  while (t < 5.0 * tau_exact) {
    integrator->advance(plant, t, t + 1e-5, q, v);
    t += 1e-5;
    worst = std::max(worst, std::abs(v[0] - w_ss * (1.0 - std::exp(-t / tau_exact))));
    if (t63 < 0 && v[0] >= target) t63 = t - 1e-5 * (v[0] - target) / (v[0] - w_prev);
    w_prev = v[0];
  }
  // RK4 at h = τ/300: local error (h/τ)⁵/120 ≈ 3e-15 of ω_ss; the interpolation of t63 is
  // second order in h: (h/τ)² τ ≈ 1e-5 τ.
  EXPECT_LT(worst, 1e-9 * w_ss);
  EXPECT_NEAR(t63, tau_exact, 1e-4 * tau_exact);
  EXPECT_NEAR(t63, tau_motor, 0.02 * tau_motor);  // the issue's 2 %, with the light table on
  EXPECT_NEAR(v[0], w_ss * (1.0 - std::exp(-t / tau_exact)), 1e-9 * w_ss);
}

struct Drift {
  double linear = 0, angular = 0, energy = 0;
};

// Integrates the plant for `duration` with inputs set by `input(t)` at every control tick
// (1 ms, zero-order hold), and measures the largest drift of momentum and energy.
template <class Input>
Drift run(Plant& plant, VectorX q, VectorX v, const IntegratorOptions& options, double duration,
          Input input) {
  const Model& model = plant.model();
  Data data(model);
  auto integrator = makeIntegrator(options);
  const Force h0 = momentum(model, data, q, v);
  const double E0 = kineticEnergy(model, data, q, v) + potentialEnergy(model, data, q);
  Drift d;
  const double tick = 1e-3;
  const long ticks = std::lround(duration / tick);
  VectorX u(plant.nu());
  for (long n = 0; n < ticks; ++n) {
    const double t = static_cast<double>(n) * tick;
    input(t, u);
    plant.setInput(u);
    integrator->advance(plant, t, t + tick, q, v);
    const Force hn = momentum(model, data, q, v);
    d.linear = std::max(d.linear, (hn.linear - h0.linear).head<2>().norm());
    d.angular = std::max(d.angular, std::abs(hn.angular.z() - h0.angular.z()));
    d.energy =
        std::max(d.energy, std::abs(kineticEnergy(model, data, q, v) + potentialEnergy(model, data, q) - E0));
  }
  return d;
}

void armAndWheelVoltages(double t, VectorX& u) {
  u.setZero();
  u[0] = 12.0 * std::sin(1.5 * t);  // wheel
  for (int k = 1; k <= 4; ++k) u[k] = 4.0 * std::sin((0.5 + 0.4 * k) * t + k);
}

TEST(PlantDynamics, FreeFloatingPlanarSpaceRobotKeepsItsMomentumUnderItsMotors) {
  // The motors' torques, their rotors and the joints' friction are internal: p_x, p_y, h_z of
  // the SR stay at their initial values. Checked for RK4 and ROS2 by halving the step.
  Plant plant(test::planarSpaceRobotDescription());
  const Model& model = plant.model();
  VectorX q = model.neutralConfiguration(), v = VectorX::Zero(model.nv());
  v.head<3>() << 0.02, -0.01, 0.05;  // drifting and turning slowly at the start
  for (IntegratorKind kind : {IntegratorKind::RungeKutta4, IntegratorKind::Rosenbrock2}) {
    const Drift coarse = run(plant, q, v, {.kind = kind, .step = 1e-3}, 20.0, armAndWheelVoltages);
    const Drift fine = run(plant, q, v, {.kind = kind, .step = 5e-4}, 20.0, armAndWheelVoltages);
    const double order = kind == IntegratorKind::RungeKutta4 ? 4.0 : 2.0;
    // The drift is integration error if halving h divides it by 2^p; ask for 2^(p−1) (slack
    // for the error constant), unless both are at the rounding level of 2·10⁴ steps (1e-12).
    // That is the physics check. The bounds only say the run was resolved: at h = 0.5 ms the
    // friction zones (β/(wJ) ≈ 5e3 /s at the default 0.01 rad/s) dominate RK4's error, which
    // was measured at 1.8e-6 (2.5e-5 of |p₀| = 0.075 kg·m/s); ROS2's at 1.4e-5.
    const double bound = (kind == IntegratorKind::RungeKutta4 ? 1e-4 : 1e-3) * 0.075;
    for (auto [c, f, what] :
         {std::tuple{coarse.linear, fine.linear, "p"}, {coarse.angular, fine.angular, "h_z"}}) {
      if (c > 1e-12) EXPECT_LT(f, c / std::pow(2.0, order - 1.0)) << toString(kind) << " " << what;
      EXPECT_LT(f, bound) << toString(kind) << " " << what;
    }
  }
}

std::string withoutFriction(const std::string& urdf) {
  return std::regex_replace(urdf, std::regex(R"(<dynamics[^>]*/>)"),
                            "<dynamics damping=\"0\" friction=\"0\"/>");
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(PlantDynamics, WithoutFrictionOrInputsThePlanarSpaceRobotKeepsItsEnergy) {
  Model model = loadUrdfString(withoutFriction(readFile(test::modelPath("space_robot_planar.urdf"))),
                               {RootJoint::Planar}, "space_robot_planar.urdf");
  // No drives (an open circuit: no current, no back-EMF braking), no thrusters, and no end
  // stops: the arm swings through ±150° in 20 s, and a stop's damper takes energy.
  Plant plant(PlantDescription{.model = std::move(model), .limit_stops = {.enabled = false}});
  VectorX q = plant.model().neutralConfiguration(), v(plant.model().nv());
  v << 0.02, -0.01, 0.05, 30.0, 0.4, -0.6, 0.8, -1.0;  // the wheel spinning, the arm swinging
  auto none = [](double, VectorX& u) { u.setZero(); };
  const Drift coarse = run(plant, q, v, {.kind = IntegratorKind::RungeKutta4, .step = 1e-3}, 20.0, none);
  const Drift fine = run(plant, q, v, {.kind = IntegratorKind::RungeKutta4, .step = 5e-4}, 20.0, none);
  if (coarse.energy > 1e-12) EXPECT_LT(fine.energy, coarse.energy / 8.0);
  EXPECT_LT(fine.energy, 1e-8);  // of ≈ 0.5 J
  EXPECT_LT(fine.linear, 1e-10);
  EXPECT_LT(fine.angular, 1e-10);
}

TEST(PlantDynamics, AThrustImpulseChangesMomentumByItsIntegral) {
  // T1 and T8 fire for 0.5 s while the base turns: Δp = ∫ R(ψ) F_b dt, Δh_z = ∫ (r × F)_z dt
  // about the world origin, evaluated along the run by Simpson's rule on the same grid.
  Plant plant(test::planarSpaceRobotDescription());
  const Model& model = plant.model();
  Data data(model);
  const int base = *model.bodyId("sr_base");
  VectorX q = model.neutralConfiguration(), v = VectorX::Zero(model.nv());
  v[2] = 0.3;
  VectorX u = VectorX::Zero(plant.nu());
  u[5] = 0.8;   // T1
  u[12] = 0.5;  // T8
  const double h = 1e-4, burn = 0.5;
  auto integrator = makeIntegrator({.kind = IntegratorKind::RungeKutta4, .step = h});
  const Force h0 = momentum(model, data, q, v);
  // World wrench of the thrusters about the world origin at q.
  auto thrust = [&](const VectorX& qq) {
    forwardKinematics(model, data, qq);
    return data.X_world[base].act(plant.thrusterWrench());
  };
  plant.setInput(u);
  Force impulse = Force::Zero();
  const long n = std::lround(burn / h);  // even: Simpson's weights 1 4 2 4 ... 4 1
  for (long k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const Force f = thrust(q);
    impulse.linear += w * h / 3.0 * f.linear;
    impulse.angular += w * h / 3.0 * f.angular;
    if (k < n) integrator->advance(plant, static_cast<double>(k) * h, static_cast<double>(k + 1) * h, q, v);
  }
  const Force h1 = momentum(model, data, q, v);
  ASSERT_GT(impulse.linear.norm(), 0.3);
  // Simpson's error (h⁴/180) max|f⁗| and RK4's are both ≲ 1e-12 here: the motion is slow.
  EXPECT_LT((h1.linear - h0.linear - impulse.linear).head<2>().norm(), 1e-9);
  EXPECT_NEAR(h1.angular.z() - h0.angular.z(), impulse.angular.z(), 1e-9);
  // Then the thrusters stop and the momentum stays.
  plant.setInput(VectorX::Zero(plant.nu()));
  integrator->advance(plant, burn, burn + 0.5, q, v);
  const Force h2 = momentum(model, data, q, v);
  EXPECT_LT((h2.linear - h1.linear).head<2>().norm(), 1e-9);
  EXPECT_NEAR(h2.angular.z(), h1.angular.z(), 1e-9);
}

}  // namespace
}  // namespace freefloat
