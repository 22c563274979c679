// The plant against the engine and statics: inputs reach the right coordinates, thrusters
// act as III.7-III.11 say, and the sensor reads the load it carries.
#include <gtest/gtest.h>

#include <random>

#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "plant_support.hpp"

namespace freefloat {
namespace {

using test::planarSpaceRobotDescription;
using test::planarTestbedDescription;
using test::spatialTestbedDescription;

TEST(Plant, RejectsADescriptionThatDoesNotFitTheModel) {
  auto expectError = [](PlantDescription d, const std::string& fragment) {
    try {
      Plant p(std::move(d));
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const PlantError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  PlantDescription d = planarTestbedDescription();
  d.drives[0].joint = "rp_z";
  expectError(d, "drive 'rp_z': no such joint");
  d = planarTestbedDescription();
  d.drives[0].drive.transmission = gearhead(4.3, 0.9);  // the URDF's rotor says 2701.77 rad/m
  expectError(d, "differs from the joint's rotor gear_ratio");
  d = planarTestbedDescription();
  d.sensor_joints = {"ft_x", "ft_rz", "ft_y"};
  expectError(d, "sensor joint 'ft_rz': expected the child of 'ft_x'");
  d = planarTestbedDescription();
  d.sensor_joints = {"rp_x", "rp_y", "rp_psi"};
  expectError(d, "sensor joint 'rp_x': expected a compliant joint");
  d = planarSpaceRobotDescription();
  d.drives.push_back({"root", {}});
  expectError(d, "drive 'root': expected a revolute or prismatic joint, got planar");
  d = planarSpaceRobotDescription();
  d.thruster_body = "sr_basket";
  expectError(d, "thrusters: no body 'sr_basket'");
}

/// Two fingers on a fixed hand, the second a mimic (multiplier −1) of the first: a gripper.
PlantDescription mimicGripperDescription() {
  ModelBuilder b("mimic_gripper");
  const Inertia I = Inertia::fromCenterOfMass(0.1, Vector3(0.0, 0.0, 0.03), 1e-4 * Matrix3::Identity());
  JointSpec f1{.name = "finger1", .axis = Vector3::UnitX()};
  f1.placement.translation = Vector3(0.0, 0.02, 0.05);
  f1.viscous_friction = 0.01;
  b.addBody("f1", 0, f1, I);
  JointSpec f2{.name = "finger2", .axis = Vector3::UnitX()};
  f2.placement.translation = Vector3(0.0, -0.02, 0.05);
  f2.viscous_friction = 0.03;
  f2.mimic = MimicSpec{"finger1", -1.0, 0.0};
  b.addBody("f2", 0, f2, I);
  PlantDescription d{.model = b.build()};
  DcDrive drive;
  drive.motor.torque_constant = 0.02;
  drive.motor.resistance = 1.5;
  d.drives.push_back({"finger1", drive});
  return d;
}

TEST(Plant, DrivesAMimicGripperThroughItsLeaderOnly) {
  PlantDescription refused = mimicGripperDescription();
  refused.drives[0].joint = "finger2";
  try {
    Plant p(std::move(refused));
    ADD_FAILURE() << "a drive on a mimic joint was accepted";
  } catch (const PlantError& e) {
    EXPECT_STREQ(
        e.what(),
        "drive 'finger2': a mimic of 'finger1' has no coordinate of its own; expected an independent "
        "joint (the leader)");
  }
  Plant plant(mimicGripperDescription());
  const Model& model = plant.model();
  ASSERT_EQ(model.nv(), 1);
  const VectorX q = VectorX::Constant(1, 0.3), v = VectorX::Constant(1, -0.7);
  plant.setInput(VectorX::Constant(1, 2.0));
  VectorX qdd(1), tau(1), tau_drive(1);
  plant.acceleration(0.0, q, v, qdd);
  // RNEA(q, v, q̈) = drive + friction, the follower's damping reaching the leader as m² d.
  std::vector<double> widths = {plant.coulombWidth(0)};
  passiveJointForces(model, q, v, tau, widths);
  EXPECT_NEAR(tau[0], -(0.01 + 0.03) * v[0], 1e-15);
  plant.driveForces(v, tau_drive);
  Data data(model);
  EXPECT_NEAR(rnea(model, data, q, v, qdd)[0], tau[0] + tau_drive[0], 1e-12);
}

TEST(Plant, InputsAreVoltagesPerDriveThenThrusts) {
  Plant p(planarTestbedDescription());
  const auto names = p.inputNames();
  ASSERT_EQ(p.nu(), 8 + 8);
  EXPECT_EQ(names[0], "V:rp_x");
  EXPECT_EQ(names[3], "V:sr_wheel");
  EXPECT_EQ(names[7], "V:sr_joint4");
  EXPECT_EQ(names[8], "T1");
  EXPECT_THROW(p.setInput(VectorX::Zero(3)), PlantError);
}

// The generalised force that external wrenches make: −(RNEA with them − RNEA without).
VectorX externalGeneralizedForce(const Model& model, const VectorX& q, std::span<const Force> ext) {
  Data data(model);
  const VectorX zero = VectorX::Zero(model.nv());
  const VectorX with = rnea(model, data, q, zero, zero, {.gravity = Vector3::Zero(), .external = ext});
  const VectorX without = rnea(model, data, q, zero, zero, {.gravity = Vector3::Zero()});
  return without - with;
}

TEST(Plant, EachThrusterPushesTheBaseAsIII7ToIII11SayAtAnyOrientation) {
  Plant plant(planarSpaceRobotDescription());
  const Model& model = plant.model();
  const int base = *model.bodyId("sr_base");
  const auto M = planarThrusterMatrix(0.10);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(model, rng);  // any ψ, any arm pose
    for (int k = 0; k < 8; ++k) {
      VectorX u = VectorX::Zero(plant.nu());
      u[5 + k] = 0.8;
      plant.setInput(u);
      std::vector<Force> ext(model.nbodies(), Force::Zero());
      ext[base] = plant.thrusterWrench();
      const VectorX f = externalGeneralizedForce(model, q, ext);
      const Eigen::Vector3d expected = planarInertialWrench(q[2], 0.8 * M.col(k));  // III.11
      EXPECT_NEAR(f[0], expected[0], 1e-12) << "T" << k + 1;
      EXPECT_NEAR(f[1], expected[1], 1e-12) << "T" << k + 1;
      EXPECT_NEAR(f[2], expected[2], 1e-12) << "T" << k + 1;
      EXPECT_NEAR(f.tail(5).norm(), 0.0, 1e-12) << "a base thruster moves no arm joint";
    }
  }
}

TEST(Plant, AccelerationSatisfiesTheEquationsOfMotionWithEveryForce) {
  for (PlantDescription d : {planarTestbedDescription(), spatialTestbedDescription()}) {
    Plant plant(std::move(d));
    const Model& model = plant.model();
    std::mt19937 rng(3);
    VectorX q = randomConfiguration(model, rng);
    for (int k = 0; k < model.nv(); ++k)  // sensor deflections of sensor size
      if (model.joint(model.dofBody(k)).compliance) q[model.joint(model.dofBody(k)).idx_q] *= 1e-3;
    const VectorX v = VectorX::Random(model.nv());
    const VectorX u = 5.0 * VectorX::Random(plant.nu()).cwiseAbs();
    plant.setInput(u);
    VectorX qdd(model.nv());
    plant.acceleration(0.0, q, v, qdd);
    // RNEA(q, v, q̈) = drives + springs + friction + thrusters.
    VectorX tau(model.nv()), tau_drive(model.nv());
    std::vector<double> widths(model.nv());
    for (int k = 0; k < model.nv(); ++k) widths[k] = plant.coulombWidth(k);
    passiveJointForces(model, q, v, tau, widths);
    plant.driveForces(v, tau_drive);
    Data data(model);
    std::vector<Force> ext(model.nbodies(), Force::Zero());
    if (plant.description().thrusters.size() > 0) ext[*model.bodyId("sr_base")] = plant.thrusterWrench();
    const VectorX lhs = rnea(model, data, q, v, qdd, {.external = ext});
    const VectorX rhs = tau + tau_drive;
    EXPECT_LT((lhs - rhs).norm(), 1e-9 * std::max(1.0, rhs.norm())) << model.name();
    // dynamics(x, u) is the same thing as ẋ = [q̇; q̈].
    VectorX x(model.nq() + model.nv()), xdot(model.nq() + model.nv());
    x << q, v;
    plant.dynamics(x, u, xdot);
    EXPECT_EQ(xdot.tail(model.nv()), qdd);
  }
}

// Static equilibrium of the sensor under an external wrench on the SR base, the RP held
// where it is (gravity off unless asked): Newton on the sensor coordinates.
VectorX sensorEquilibrium(Plant& plant, VectorX q, std::span<const Force> ext, bool gravity = false) {
  const Model model = gravity ? plant.model() : plant.model().withGravity(Vector3::Zero());
  std::vector<int> dofs;
  for (const auto& name : plant.description().sensor_joints)
    dofs.push_back(model.joint(*model.jointId(name)).idx_v);
  const int m = static_cast<int>(dofs.size());
  Data data(model);
  const VectorX zero = VectorX::Zero(model.nv());
  auto residual = [&](const VectorX& qq) {
    VectorX passive(model.nv());
    passiveJointForces(model, qq, zero, passive);
    const VectorX& need = rnea(model, data, qq, zero, zero, {.external = ext});
    VectorX r(m);
    for (int k = 0; k < m; ++k) r[k] = passive[dofs[k]] - need[dofs[k]];
    return r;
  };
  for (int it = 0; it < 20; ++it) {
    const VectorX r = residual(q);
    if (r.norm() < 1e-11) break;
    MatrixX J(m, m);
    for (int k = 0; k < m; ++k) {
      VectorX qp = q;
      const double h = 1e-9;
      qp[dofs[k]] += h;
      J.col(k) = (residual(qp) - r) / h;
    }
    const VectorX dq = J.fullPivLu().solve(-r);
    for (int k = 0; k < m; ++k) q[dofs[k]] += dq[k];
  }
  return q;
}

TEST(Plant, RepeatsTheLastAccelerationOnlyAtTheSameStateAndInput) {
  Plant plant(planarTestbedDescription());
  const Model& model = plant.model();
  std::mt19937 rng(5);
  const VectorX q = randomConfiguration(model, rng), v = 0.1 * VectorX::Random(model.nv());
  const VectorX u = VectorX::Constant(plant.nu(), 2.0);
  plant.setInput(u);
  VectorX first(model.nv()), again(model.nv());
  plant.acceleration(0.0, q, v, first);
  const double current = plant.driveOutputs().front().current;
  plant.acceleration(0.0, q, v, again);  // the loop's sample after the integrator's last stage
  EXPECT_EQ(again, first);
  VectorX tau(model.nv());
  plant.driveForces(VectorX::Zero(model.nv()), tau);  // driveOutputs() now at another velocity
  plant.acceleration(0.0, q, v, again);
  EXPECT_EQ(again, first);
  EXPECT_EQ(plant.driveOutputs().front().current, current);
  // Another input, or another state, is evaluated anew.
  plant.setInput(-u);
  plant.acceleration(0.0, q, v, again);
  EXPECT_GT((again - first).norm(), 1e-3);
  VectorX v2 = v;
  v2[0] += 1e-3;
  plant.setInput(u);
  plant.acceleration(0.0, q, v2, again);
  EXPECT_NE(again, first);
}

TEST(Plant, SensorReadsTheStaticLoadOnTheSpaceRobotInFrameE) {
  struct Case {
    PlantDescription description;
    Force load;  // on sr_base, base coordinates
  };
  std::vector<Case> cases;
  cases.push_back({planarTestbedDescription(), Force(Vector3(0, 0, 0.35), Vector3(3.0, -2.0, 0.0))});
  cases.push_back({spatialTestbedDescription(), Force(Vector3(0.4, -0.3, 0.25), Vector3(5.0, -4.0, 30.0))});
  for (Case& c : cases) {
    Plant plant(std::move(c.description));
    const Model& model = plant.model();
    std::mt19937 rng(11);
    VectorX q = randomConfiguration(model, rng);
    for (const auto& name : plant.description().sensor_joints)
      q[model.joint(*model.jointId(name)).idx_q] = 0.0;
    const int base = *model.bodyId("sr_base");
    std::vector<Force> ext(model.nbodies(), Force::Zero());
    ext[base] = c.load;
    q = sensorEquilibrium(plant, q, ext);
    const Wrench6 reading = plant.sensorWrench(q, VectorX::Zero(model.nv()));
    // The applied load about e's origin in e: that is what the sensor carries.
    Data data(model);
    forwardKinematics(model, data, q);
    const Force in_e = (plant.sensorFrame(q).inverse() * data.X_world[base]).act(c.load);
    Wrench6 expected;
    expected << in_e.linear, in_e.angular;
    EXPECT_LT((reading - expected).norm(), 1e-8 * expected.norm()) << model.name() << "\n"
                                                                   << reading.transpose() << "\n"
                                                                   << expected.transpose();
    // And it is the spring's deflection: dx = Fx / Kx to first order (III.25).
    const Joint& ftx = model.joint(*model.jointId("ft_x"));
    EXPECT_NEAR(q[ftx.idx_q], expected[0] / ftx.compliance->stiffness, 1e-3 * std::abs(expected[0]) / 8.2e6);
  }
}

TEST(Plant, APlatformTiltLetsTheWeightIntoThePlanarSensorAxes) {
  const double alpha = 2e-3;  // 0.11° about the platform's x axis
  PlantDescription d = planarTestbedDescription();
  d.platform_tilt = Vector3(alpha, 0.0, 0.0);
  Plant plant(std::move(d));
  const Model& model = plant.model();
  EXPECT_NEAR(model.gravity().y(), -9.81 * std::sin(alpha), 1e-15);
  const VectorX q0 = model.neutralConfiguration();
  const VectorX q = sensorEquilibrium(plant, q0, {}, /*gravity=*/true);
  const Wrench6 w = plant.sensorWrench(q, VectorX::Zero(model.nv()));
  // ft_y carries the SR and the sensor body between ft_y and ft_rz: their weight along −y.
  const double m = subtreeMass(model, *model.bodyId("ft_link_y"));
  EXPECT_NEAR(m, 3.341 + 0.025, 1e-9);
  EXPECT_NEAR(w[1], -m * 9.81 * std::sin(alpha), 1e-9);
  EXPECT_NEAR(w[0], 0.0, 1e-9);
  // Untilted, the plane is horizontal and the planar axes read nothing.
  Plant level(planarTestbedDescription());
  const VectorX q_level = sensorEquilibrium(level, q0, {}, true);
  EXPECT_LT(level.sensorWrench(q_level, VectorX::Zero(model.nv())).norm(), 1e-12);
}

TEST(Plant, ModelErrorScalesTheChosenBodiesOnly) {
  const Model asr = planarSpaceRobotDescription().model;
  // The thesis's MSR: base, wheel and links (Chapter IV).
  const std::vector<std::string> bodies{"sr_base",  "sr_wheel_link", "sr_link1",
                                        "sr_link2", "sr_link3",      "sr_link4"};
  const Model msr = withScaledBodies(asr, bodies, 1.1);
  EXPECT_NEAR(msr.totalMass(), 1.1 * asr.totalMass(), 1e-12);
  for (int i = 1; i < asr.nbodies(); ++i) {
    EXPECT_NEAR(msr.inertia(i).mass, 1.1 * asr.inertia(i).mass, 1e-15);
    EXPECT_TRUE(msr.inertia(i).first_moment.isApprox(1.1 * asr.inertia(i).first_moment));
    EXPECT_TRUE(msr.inertia(i).rotational.isApprox(1.1 * asr.inertia(i).rotational));
  }
  const std::vector<std::string> unknown{"sr_link9"};
  EXPECT_THROW((void)withScaledBodies(asr, unknown, 1.1), std::invalid_argument);
}

}  // namespace
}  // namespace freefloat
