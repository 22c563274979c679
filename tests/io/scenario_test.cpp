// Scenario files: the shipped ones build the same plants as the code did, includes and
// --set overrides merge, and every malformed input gets file, line, column, key and what was
// expected (one test per kind of mistake, on the message's text).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/urdf_writer.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/data.hpp"
#include "freefloat/multibody/passive_forces.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;

std::filesystem::path source(const std::string& rel) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::filesystem::path(dir ? dir : ".") / rel;
}

const DcDrive& driveOf(const PlantDescription& d, const std::string& joint) {
  for (const DriveSpec& s : d.drives)
    if (s.joint == joint) return s.drive;
  throw std::runtime_error("no drive on " + joint);
}

TEST(Scenario, ShippedScenariosBuildTheShippedPlants) {
  const Scenario sr = loadScenario(source("scenarios/planar_space_robot.yaml"));
  // The MX-28's numbers reproduce its datasheet [H3.6]: 55 rpm no-load at 12 V against the
  // URDF's joint friction, and 1.786 N·m/A × 1.4 A = 2.5 N·m at stall.
  const DcDrive& mx28 = driveOf(sr.plant, "sr_joint1");
  const double w_nl = 55.0 * 2.0 * M_PI / 60.0;
  const Joint& j1 = sr.plant.model.joint(*sr.plant.model.jointId("sr_joint1"));
  EXPECT_NEAR(evaluateDrive(mx28, 12.0, w_nl, 0.0).joint_force,
              j1.coulomb_friction + j1.viscous_friction * w_nl, 1e-12);
  EXPECT_NEAR(evaluateDrive(mx28, 12.0, 0.0, 0.0).current, 1.4, 1e-12);
  EXPECT_NEAR(193.0 * mx28.motor.torque_constant * 1.4, 2.5, 1e-3);
  EXPECT_EQ(sr.plant.thrusters.size(), 8);
  EXPECT_EQ(sr.root, RootJoint::Planar);
  ASSERT_EQ(sr.run.inputs.size(), 13u);
  EXPECT_EQ(sr.run.inputs[1].name, "V:sr_joint1");
  EXPECT_EQ(sr.run.inputs[1].max, 12.0);
  EXPECT_NEAR(sr.run.inputs[1].excitation.at(1.25), 4.0 * std::sin(2 * M_PI * 0.2 * 1.25), 1e-15);
  EXPECT_EQ(sr.run.inputs[4].excitation.at(1.9), 0.0);
  EXPECT_EQ(sr.run.inputs[4].excitation.at(2.0), 2.0);
  EXPECT_EQ(sr.run.simulation.integrator.kind, IntegratorKind::DormandPrince5);
  EXPECT_EQ(sr.run.log.period, 0.01);
  EXPECT_EQ(sr.run.wrapped, std::vector<std::string>{"sr_wheel"});
  ASSERT_EQ(sr.visuals.size(), 2u);

  const Scenario tb = loadScenario(source("scenarios/planar_testbed.yaml"));
  // The RE 65 on the Cartesian axes [H4.1] through 4.3:1 and the 10 mm screw.
  const DcDrive& re65 = driveOf(tb.plant, "rp_x");
  EXPECT_NEAR(re65.transmission.ratio, 4.3 * 2 * M_PI / 0.010, 1e-9);
  EXPECT_NEAR(re65.transmission.efficiency, 0.81, 1e-15);
  EXPECT_NEAR(re65.motor.coulomb_friction, 0.123 * 0.289, 1e-15);  // the 0.289 A no-load current
  EXPECT_EQ(tb.plant.sensor_joints, (std::vector<std::string>{"ft_x", "ft_y", "ft_rz"}));
  EXPECT_EQ(tb.run.inputs[0].name, "V:rp_x");  // the URDF's order, whatever the include order
}

// A sine that starts late is 0 before its start and begins at its phase (the lab's arm, after the tare).
TEST(Scenario, ASineStartsAtItsStart) {
  const Scenario s = loadScenarioString(
      "include: planar_testbed.yaml\n"
      "inputs: {V:sr_joint3: {excitation: {sine: {amplitude: 3, omega: 2, phase: 0.5, offset: 1, start: "
      "0.3}}}}\n",
      "inline.yaml", source("scenarios"));
  const auto input = std::find_if(s.run.inputs.begin(), s.run.inputs.end(),
                                  [](const InputSpec& in) { return in.name == "V:sr_joint3"; });
  ASSERT_NE(input, s.run.inputs.end());
  const Excitation& e = input->excitation;
  EXPECT_EQ(e.at(0.0), 0.0);
  EXPECT_EQ(e.at(0.2999), 0.0);
  EXPECT_DOUBLE_EQ(e.at(0.3), 1.0 + 3.0 * std::sin(0.5));
  EXPECT_NEAR(e.at(1.3), 1.0 + 3.0 * std::sin(2.0 * 1.0 + 0.5), 1e-14);
  EXPECT_THROW((void)loadScenarioString(
                   "include: planar_testbed.yaml\n"
                   "inputs: {V:sr_joint3: {excitation: {sine: {amplitude: 3, omega: 2, start: -1}}}}\n",
                   "inline.yaml", source("scenarios")),
               ConfigError);
}

TEST(Scenario, TheSpatialPlantFileBuildsTheSpatialTestbed) {
  const std::string text = "include: ../models/spatial_testbed.yaml\n";
  const Scenario s = loadScenarioString(text, "inline.yaml", source("scenarios"));
  EXPECT_EQ(s.plant.drives.size(), 13u);
  EXPECT_EQ(s.plant.sensor_joints.size(), 6u);
  // The sized drives (EST): no-load speed 1.2 × the velocity limit, stall 2 × the effort.
  const Joint& j = s.plant.model.joint(*s.plant.model.jointId("rp_joint1"));
  const DcDrive& d = driveOf(s.plant, "rp_joint1");
  EXPECT_NEAR(48.0 / (d.motor.torque_constant * d.transmission.ratio), 1.2 * j.limits.velocity, 1e-12);
  EXPECT_NEAR(evaluateDrive(d, 48.0, 0.0, 0.0).joint_force, 2.0 * j.limits.effort, 1e-9);
}

TEST(Scenario, OverridesReplaceMergeAndCreateValues) {
  const std::vector<std::string> sets{"simulation.duration=2.5", "inputs.V:sr_joint1.max=6",
                                      "plant.bodies.sr_link2.mass=0.21", "simulation={integrator: rk4}"};
  const Scenario s = loadScenario(source("scenarios/planar_space_robot.yaml"), sets);
  EXPECT_EQ(s.run.simulation.duration, 2.5);
  EXPECT_EQ(s.run.simulation.integrator.kind, IntegratorKind::RungeKutta4);  // a map merges
  EXPECT_EQ(s.run.simulation.control_period, 0.001);                         // and keeps the rest
  EXPECT_EQ(s.run.inputs[1].max, 6.0);
  EXPECT_EQ(s.run.inputs[1].min, -12.0);
  const Model& m = s.plant.model;
  EXPECT_NEAR(m.inertia(*m.bodyId("sr_link2")).mass, 0.21, 1e-15);
}

TEST(Scenario, LimitKeysReachThePlantAndTheRun) {
  const Scenario shipped = loadScenario(source("scenarios/planar_testbed.yaml"));
  EXPECT_TRUE(shipped.plant.limit_stops.enabled);
  EXPECT_EQ(shipped.run.simulation.on_limit, SimulationSpec::OnLimit::Stop);
  const std::vector<std::string> sets{"plant.limit_stops={time_constant: 0.01, damping_ratio: 0.5}",
                                      "simulation.on_limit=warn", "simulation.saturation_time=2"};
  const Scenario s = loadScenario(source("scenarios/planar_testbed.yaml"), sets);
  EXPECT_EQ(s.plant.limit_stops.time_constant, 0.01);
  EXPECT_EQ(s.plant.limit_stops.damping_ratio, 0.5);
  EXPECT_EQ(s.run.simulation.on_limit, SimulationSpec::OnLimit::Warn);
  EXPECT_EQ(s.run.simulation.saturation_time, 2.0);
  EXPECT_FALSE(loadScenario(source("scenarios/planar_testbed.yaml"), {{"plant.limit_stops.enabled=false"}})
                   .plant.limit_stops.enabled);
}

// `~` drops a value an included file set, in a file or on the command line.
TEST(Scenario, NullDropsAnIncludedValue) {
  const Scenario lab = loadScenario(source("scenarios/planar_lab.yaml"));
  EXPECT_EQ(lab.plant.thrusters.size(), 0);  // models/planar_testbed_lab.yaml: `thrusters: ~`
  for (const DriveSpec& d : lab.plant.drives) EXPECT_NE(d.joint, "sr_wheel");  // `drives: {sr_wheel: ~}`
  ASSERT_EQ(lab.controllers.size(), 1u);
  const auto* ff = lab.controllers[0].configAs<ForceFeedbackConfig>();
  ASSERT_TRUE(ff && ff->com);
  const std::vector<std::string> drop{"controller.force_feedback.com=~"};
  const Scenario pure = loadScenario(source("scenarios/planar_lab.yaml"), drop);
  ASSERT_EQ(pure.controllers.size(), 1u);
  const auto* pure_ff = pure.controllers[0].configAs<ForceFeedbackConfig>();
  ASSERT_TRUE(pure_ff);
  EXPECT_FALSE(pure_ff->com);
  EXPECT_EQ(pure_ff->force.ki, ff->force.ki);  // the rest stays
}

// III.47's static model as the CoM regulator's estimate: a plant file and the joints it reads;
// a joint without an encoder is an error at the controller's key.
TEST(Scenario, ComRegulatorFromAStaticModel) {
  const std::vector<std::string> model{"controller.force_feedback.com.static_model={plant: " +
                                       source("models/planar_space_robot.yaml").string() +
                                       ", joints: [sr_joint1, sr_joint2, sr_joint3, sr_joint4]}"};
  const Scenario s = loadScenario(source("scenarios/planar_lab.yaml"), model);
  ASSERT_EQ(s.controllers.size(), 1u);
  const auto* ff = s.controllers[0].configAs<ForceFeedbackConfig>();
  ASSERT_TRUE(ff && ff->com && ff->com->static_model);
  EXPECT_EQ(ff->com->static_model_joints.size(), 4u);
  const std::vector<std::string> wheel{"controller.force_feedback.com.static_model={plant: " +
                                       source("models/planar_space_robot.yaml").string() +
                                       ", joints: [sr_wheel]}"};
  try {
    (void)loadScenario(source("scenarios/planar_lab.yaml"), wheel);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("controller.force_feedback: no encoder on 'sr_wheel'"));
  }
}

TEST(Scenario, ForceFeedbackReadsEveryKeyItAccepts) {
  // The lab's 0.2 s tare at 1 kHz: a key accepted and documented must reach the controller.
  const Scenario s = loadScenario(source("scenarios/planar_lab.yaml"));
  ASSERT_EQ(s.controllers.size(), 1u);
  const auto* ff = s.controllers[0].configAs<ForceFeedbackConfig>();
  ASSERT_NE(ff, nullptr);
  EXPECT_EQ(ff->tare_samples, 200);
  const Scenario none =
      loadScenario(source("scenarios/planar_lab.yaml"), {{"controller.force_feedback.tare=0"}});
  EXPECT_EQ(none.controllers[0].configAs<ForceFeedbackConfig>()->tare_samples, 0);
}

// Every malformed input: the error's text names where and what.
std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    (void)loadScenarioString(text, "bad.yaml", source("scenarios"), sets);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kBase = "include: ../models/planar_space_robot.yaml\n";

TEST(ScenarioErrors, UnknownKeyGetsDidYouMean) {
  EXPECT_THAT(
      errorOf(std::string(kBase) + "simulation:\n  duraton: 3\n"),
      HasSubstr("bad.yaml:3:12: simulation.duraton: unknown key (did you mean 'duration'?); expected one of "
                "duration, control_period"));
}

TEST(ScenarioErrors, WrongType) {
  EXPECT_THAT(errorOf(std::string(kBase) + "simulation: {duration: [1, 2]}\n"),
              HasSubstr("bad.yaml:2:24: simulation.duration: is a list; expected a number"));
  EXPECT_THAT(errorOf(std::string(kBase) + "simulation: {duration: fast}\n"),
              HasSubstr("simulation.duration: 'fast' is not a finite number; expected a decimal number"));
  EXPECT_THAT(errorOf(kBase, {"simulation.duration=0x10"}),
              HasSubstr("simulation.duration: '0x10' is not a finite number; expected a decimal number"));
}

TEST(ScenarioErrors, MissingRequiredValue) {
  EXPECT_THAT(errorOf("plant: {root: planar}\n"),
              HasSubstr("bad.yaml:1:8: plant.urdf: missing required value"));
}

// A file the scenario names but that is not there is the scenario's error, at its key.
TEST(ScenarioErrors, AMissingFileIsNamedAtItsKey) {
  const std::string missing = errorOf("plant: {urdf: no_such_robot.urdf, root: planar}\n");
  EXPECT_THAT(missing,
              HasSubstr("bad.yaml:1:15: plant.urdf: cannot open 'no_such_robot.urdf' (resolved to "));
  EXPECT_THAT(missing, HasSubstr((source("scenarios") / "no_such_robot.urdf").lexically_normal().string()));
  EXPECT_THAT(errorOf("plant: {urdf: ../models, root: planar}\n"),
              HasSubstr("plant.urdf: is a directory, not a file: '../models'"));
  EXPECT_THAT(errorOf(std::string(kBase) + "visual: {sr_base: {mesh: base.stl}}\n"),
              HasSubstr("visual.sr_base.mesh: cannot open 'base.stl'"));
}

TEST(ScenarioErrors, RangeViolations) {
  EXPECT_THAT(
      errorOf(kBase, {"plant.bodies.sr_link2.mass=-0.2"}),
      HasSubstr("--set plant.bodies.sr_link2.mass=-0.2: plant.bodies.sr_link2.mass: -0.2 kg is out of range; "
                "expected a value > 0 kg"));
  EXPECT_THAT(errorOf(kBase, {"plant.motors.mx28_12v.resistance=0"}),
              HasSubstr("plant.motors.mx28_12v.resistance: 0 ohm is out of range; expected a value > 0 ohm"));
  EXPECT_THAT(errorOf(kBase, {"simulation.on_limit=halt"}),
              HasSubstr("simulation.on_limit: 'halt' is not a valid choice; expected one of stop, warn"));
  EXPECT_THAT(errorOf(kBase, {"plant.limit_stops.time_constant=0"}),
              HasSubstr("plant.limit_stops.time_constant: 0 s is out of range; expected a value > 0 s"));
  EXPECT_THAT(
      errorOf(kBase, {"plant.drives.sr_wheel.gearhead.efficiency=1.2"}),
      HasSubstr("plant.drives.sr_wheel.gearhead.efficiency: 1.2  is out of range; expected a value (0, 1]"));
}

// The URDF's own checks (stiffness > 0, the triangle inequality) name the URDF file and line.
std::string errorOfEditedUrdf(const std::string& model, const std::string& from, const std::string& to,
                              const std::string& root) {
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_scenario_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(source("models/" + model));
  std::string urdf((std::istreambuf_iterator<char>(in)), {});
  const auto at = urdf.find(from);
  if (at == std::string::npos) return "(" + from + " not found)";
  urdf.replace(at, from.size(), to);
  std::ofstream(dir / "bad.urdf") << urdf;
  try {
    (void)loadScenarioString("plant: {urdf: bad.urdf, root: " + root + "}\n", (dir / "s.yaml").string(), dir);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioErrors, ANonPositiveStiffnessOrAnImpossibleInertiaInTheUrdfIsNamedThere) {
  const std::string inertia =
      errorOfEditedUrdf("space_robot_planar.urdf", "ixx=\"2.4552e-5\"", "ixx=\"2.4552\"", "planar");
  EXPECT_THAT(inertia, HasSubstr("bad.urdf:52:"));
  EXPECT_THAT(inertia, HasSubstr("triangle inequality"));
  const std::string stiffness =
      errorOfEditedUrdf("planar_testbed.urdf", "stiffness=\"8.2e6\"", "stiffness=\"-8.2e6\"", "fixed");
  EXPECT_THAT(stiffness, HasSubstr("bad.urdf:78:"));
  EXPECT_THAT(stiffness, HasSubstr("stiffness"));
}

TEST(ScenarioErrors, AnActuatorOnAJointThatDoesNotExist) {
  EXPECT_THAT(
      errorOf(std::string(kBase) + "plant:\n  drives:\n    sr_joint5: {motor: mx28_12v}\n"),
      HasSubstr("bad.yaml:4:16: plant.drives.sr_joint5: no joint 'sr_joint5' in space_robot_planar.urdf (did "
                "you mean 'sr_joint1'?); expected a joint of the URDF"));
}

TEST(ScenarioErrors, CyclicInclude) {
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_cycle_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "include: b.yaml\n";
  std::ofstream(dir / "b.yaml") << "include: [a.yaml]\n";
  try {
    (void)loadScenario(dir / "a.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("b.yaml:1:11: include: cyclic include: a.yaml -> b.yaml -> a.yaml"));
  }
}

TEST(ScenarioErrors, BadSetPathOrValue) {
  EXPECT_THAT(errorOf(kBase, {"simulation.duration"}),
              HasSubstr("--set simulation.duration: not an assignment; expected KEY.PATH=VALUE"));
  EXPECT_THAT(errorOf(kBase, {"plant.urdf.x=1"}),
              HasSubstr("plant.urdf: is not a map, so it has no key 'x'"));
  EXPECT_THAT(errorOf(kBase, {"simulation.steps=4"}),
              HasSubstr("--set simulation.steps=4: simulation.steps: unknown key (did you mean 'step'?)"));
  EXPECT_THAT(errorOf(kBase, {"simulation.duration=[1"}), HasSubstr("--set simulation.duration=[1"));
}

TEST(ScenarioErrors, UnknownInputAndBody) {
  EXPECT_THAT(
      errorOf(std::string(kBase) + "inputs:\n  V:sr_joint9: {max: 1}\n"),
      HasSubstr("inputs.V:sr_joint9: no input 'V:sr_joint9' on this plant (did you mean 'V:sr_joint1'?)"));
  EXPECT_THAT(
      errorOf(std::string(kBase) + "visual:\n  sr_bas: {primitive: sphere, size: [0.1]}\n"),
      HasSubstr("visual.sr_bas: no link 'sr_bas' in space_robot_planar.urdf (did you mean 'sr_base'?)"));
}

TEST(Scenario, InstrumentsAreReadWithTheirImperfections) {
  const std::string text = R"(include: ../models/planar_testbed.yaml
instruments:
  seed: 7
  wrench: {noise: [0.01, 0.01, 0.02, 2.5e-4, 2.5e-4, 2.5e-4], resolution: [0.01, 0.01, 0.02, 2.5e-4, 2.5e-4, 2.5e-4], latency: 2}
  gauge: {noise: [6e-4, 6e-4, 6e-4, 6e-4, 6e-4, 6e-4], misalignment: [0.01, 0, 0]}
  encoders:
    rp_x: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    sr_joint1: {counts_per_revolution: 4096}
)";
  const Scenario s = loadScenarioString(text, "inst.yaml", source("scenarios"));
  ASSERT_TRUE(s.instruments);
  EXPECT_EQ(s.instruments->seed, 7u);
  EXPECT_EQ(s.instruments->wrench.channels.latency_samples, 2);
  EXPECT_EQ(s.instruments->wrench.channels.resolution[2], 0.02);
  ASSERT_TRUE(s.instruments->gauge);
  EXPECT_EQ(s.instruments->gauge->imperfections.misalignment_rpy.x(), 0.01);
  ASSERT_EQ(s.instruments->encoders.size(), 2u);
  EXPECT_NEAR(s.instruments->encoders[0].encoder.resolution(), 0.010 / (4.3 * 2000), 1e-18);
  EXPECT_NEAR(s.instruments->encoders[1].encoder.resolution(), 2 * M_PI / 4096, 1e-18);
  EXPECT_THAT(errorOf(std::string(kBase) + "instruments: {wrench: {noise: [1, 1, 1, 1, 1, 1]}}\n"),
              HasSubstr("instruments: has a sensor path but plant.sensor lists no joints"));
  EXPECT_THAT(
      errorOf(std::string(kBase) + "instruments: {encoders: {sr_joint1: {counts_per_revolutions: 4096}}}\n"),
      HasSubstr("instruments.encoders.sr_joint1.counts_per_revolutions: unknown key (did you mean "
                "'counts_per_revolution'?); expected one of counts_per_unit, counts_per_revolution"));
}

// ---- plant.parts: a plant composed from URDF files and a generated sensor ------------------

/// ‖a − b‖∞ / ‖b‖∞, the measure the agreement tests report.
double relativeDifference(const MatrixX& a, const MatrixX& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  return (a - b).cwiseAbs().maxCoeff() / (scale > 0.0 ? scale : 1.0);
}

struct Agreement {
  double mass_matrix = 0.0, aba = 0.0, passive = 0.0;
};

/// The two models' structure must be the same, and their dynamics at random states.
Agreement compareModels(const Model& a, const Model& b) {
  Agreement worst;
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.nq(), b.nq());
  EXPECT_EQ(a.nv(), b.nv());
  EXPECT_EQ(a.gravity(), b.gravity());
  EXPECT_EQ(a.nbodies(), b.nbodies());
  if (a.nbodies() != b.nbodies() || a.nv() != b.nv()) return {1.0, 1.0, 1.0};
  for (int i = 1; i < a.nbodies(); ++i) {
    const Joint &ja = a.joint(i), &jb = b.joint(i);
    EXPECT_EQ(ja.name, jb.name) << "body " << i;
    EXPECT_EQ(ja.type, jb.type) << ja.name;
    EXPECT_EQ(ja.parent, jb.parent) << ja.name;
    EXPECT_EQ(ja.idx_q, jb.idx_q) << ja.name;
    EXPECT_EQ(ja.idx_v, jb.idx_v) << ja.name;
    EXPECT_EQ(ja.axis, jb.axis) << ja.name;
    EXPECT_EQ(ja.placement.rotation, jb.placement.rotation) << ja.name;
    EXPECT_EQ(ja.placement.translation, jb.placement.translation) << ja.name;
    EXPECT_EQ(ja.limits.lower, jb.limits.lower) << ja.name;
    EXPECT_EQ(ja.limits.upper, jb.limits.upper) << ja.name;
    EXPECT_EQ(ja.limits.effort, jb.limits.effort) << ja.name;
    EXPECT_EQ(ja.limits.velocity, jb.limits.velocity) << ja.name;
    EXPECT_EQ(ja.viscous_friction, jb.viscous_friction) << ja.name;
    EXPECT_EQ(ja.coulomb_friction, jb.coulomb_friction) << ja.name;
    EXPECT_EQ(ja.rotor_inertia, jb.rotor_inertia) << ja.name;
    EXPECT_EQ(ja.gear_ratio, jb.gear_ratio) << ja.name;
    EXPECT_EQ(ja.compliance.has_value(), jb.compliance.has_value()) << ja.name;
    if (ja.compliance && jb.compliance) {
      EXPECT_EQ(ja.compliance->stiffness, jb.compliance->stiffness) << ja.name;
      EXPECT_EQ(ja.compliance->damping, jb.compliance->damping) << ja.name;
      EXPECT_EQ(ja.compliance->rest, jb.compliance->rest) << ja.name;
    }
    EXPECT_LE(relativeDifference(a.inertia(i).matrix(), b.inertia(i).matrix()), 1e-12) << ja.name;
  }
  EXPECT_EQ(a.frames().size(), b.frames().size());
  for (std::size_t f = 0; f < std::min(a.frames().size(), b.frames().size()); ++f) {
    EXPECT_EQ(a.frames()[f].name, b.frames()[f].name);
    EXPECT_EQ(a.frames()[f].body, b.frames()[f].body) << a.frames()[f].name;
  }

  Data da(a), db(b);
  std::mt19937 rng(20240611);
  std::normal_distribution<double> normal;
  VectorX pa(a.nv()), pb(b.nv());
  for (int trial = 0; trial < 50; ++trial) {
    const VectorX q = randomConfiguration(b, rng);
    VectorX v(b.nv()), tau(b.nv());
    for (int k = 0; k < b.nv(); ++k) {
      v[k] = normal(rng);
      tau[k] = 10.0 * normal(rng);
    }
    worst.mass_matrix = std::max(worst.mass_matrix, relativeDifference(crba(a, da, q), crba(b, db, q)));
    worst.aba = std::max(worst.aba, relativeDifference(aba(a, da, q, v, tau), aba(b, db, q, v, tau)));
    passiveJointForces(a, q, v, pa, 0.01);
    passiveJointForces(b, q, v, pb, 0.01);
    worst.passive = std::max(worst.passive, relativeDifference(pa, pb));
  }
  return worst;
}

// III.28 assembled from models/planar_platform.urdf, the generated Mini40 and
// models/space_robot_planar.urdf is the hand-written planar_testbed.urdf. The parts' numbers
// are the same text and the generated ones are written in round-trip form, so every double
// should match exactly; 1e-12 relative is the bound the issue asks for.
TEST(ScenarioParts, TheComposedPlanarTestbedIsTheSingleUrdfTestbed) {
  const Scenario composed = loadScenario(source("models/planar_testbed_composed.yaml"));
  const Scenario single = loadScenario(source("models/planar_testbed.yaml"));
  EXPECT_EQ(composed.urdf, "planar_platform.urdf+space_robot_planar.urdf");
  const Agreement d = compareModels(composed.plant.model, single.plant.model);
  std::printf("composed vs single planar testbed, max relative difference: M %.3g, ABA %.3g, passive %.3g\n",
              d.mass_matrix, d.aba, d.passive);
  EXPECT_LE(d.mass_matrix, 1e-12);
  EXPECT_LE(d.aba, 1e-12);
  EXPECT_LE(d.passive, 1e-12);

  EXPECT_EQ(composed.plant.sensor_joints, single.plant.sensor_joints);
  ASSERT_EQ(composed.plant.drives.size(), single.plant.drives.size());
  for (std::size_t k = 0; k < single.plant.drives.size(); ++k)
    EXPECT_EQ(composed.plant.drives[k].joint, single.plant.drives[k].joint);
  ASSERT_EQ(composed.run.inputs.size(), single.run.inputs.size());
  for (std::size_t k = 0; k < single.run.inputs.size(); ++k)
    EXPECT_EQ(composed.run.inputs[k].name, single.run.inputs[k].name);
}

// export-urdf's path: the composed plant exports as one URDF, the same text as the single
// file's export, which loads back into the same dynamics.
TEST(ScenarioParts, TheComposedPlantExportsAsOneUrdfWithTheSameDynamics) {
  const Scenario composed = loadScenario(source("models/planar_testbed_composed.yaml"));
  const Scenario single = loadScenario(source("models/planar_testbed.yaml"));
  const std::string urdf = toUrdf(composed.plant.model);
  EXPECT_EQ(urdf, toUrdf(single.plant.model));
  EXPECT_EQ(urdfRootJoint(composed.plant.model), RootJoint::Fixed);
  const Model reloaded = loadUrdfString(urdf, {RootJoint::Fixed}, "exported.urdf");
  const Agreement d = compareModels(reloaded, single.plant.model);
  std::printf("exported composed vs single planar testbed: M %.3g, ABA %.3g, passive %.3g\n", d.mass_matrix,
              d.aba, d.passive);
  EXPECT_LE(d.mass_matrix, 1e-12);
  EXPECT_LE(d.aba, 1e-12);
  EXPECT_LE(d.passive, 1e-12);
}

// The six-axis generator against the hand-written spatial testbed (III.71): its iiwa part cut
// out of spatial_testbed.urdf, the Mini40's six joints generated (ᵉT_b = R_z R_y R_x, so the
// axes run x, y, z, rz, ry, rx), and space_robot_spatial.urdf on them.
TEST(ScenarioParts, TheSixAxisSensorRebuildsTheSpatialTestbed) {
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_parts_spatial";
  std::filesystem::create_directories(dir);
  std::ifstream in(source("models/spatial_testbed.urdf"));
  std::string urdf((std::istreambuf_iterator<char>(in)), {});
  urdf = urdf.substr(0, urdf.find("  <!-- ==== Force-torque sensor")) + "</robot>\n";
  std::ofstream(dir / "iiwa.urdf") << urdf;
  const std::string text = "plant:\n  name: spatial_testbed\n  parts:\n    - urdf: iiwa.urdf\n    - urdf: " +
                           source("models/space_robot_spatial.urdf").string() + R"(
      attach:
        parent: rp_flange
        origin: {xyz: [0, 0, 0.0122]}
        sensor:
          axes: [x, y, z, rz, ry, rx]
          stiffness: [8.2e6, 8.2e6, 1.1e7, 2700, 1700, 1700]
          damping: [1.24e3, 1.24e3, 1.44e3, 2.24, 9.97, 9.95]
          deflection: [0.001, 0.001, 0.001, 0.05, 0.05, 0.05]
          load: [800, 800, 2400, 12, 10, 10]
          velocity: [1, 1, 1, 10, 10, 10]
          body: {mass: 0.01, center_of_mass: [0, 0, -0.0061], inertia: [1.124e-6, 1.124e-6, 2e-6]}
)";
  const Scenario s = loadScenarioString(text, (dir / "spatial.yaml").string(), dir);
  EXPECT_EQ(s.plant.sensor_joints,
            (std::vector<std::string>{"ft_x", "ft_y", "ft_z", "ft_rz", "ft_ry", "ft_rx"}));
  const Agreement d = compareModels(s.plant.model, loadUrdf(source("models/spatial_testbed.urdf").string()));
  std::printf("composed vs single spatial testbed, max relative difference: M %.3g, ABA %.3g, passive %.3g\n",
              d.mass_matrix, d.aba, d.passive);
  EXPECT_LE(d.mass_matrix, 1e-12);
  EXPECT_LE(d.aba, 1e-12);
  EXPECT_LE(d.passive, 1e-12);
}

// A file's paths resolve beside it: the parts' tests' text lives in scenarios/.
std::string partsErrorOf(const std::string& text) {
  try {
    (void)loadScenarioString(text, source("scenarios/bad.yaml").string(), source("scenarios"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kPlatform = R"(plant:
  root: fixed
  parts:
    - urdf: ../models/planar_platform.urdf
)";

// Without plant.sensor the generated joints are the sensor; welds hang parts rigidly; a prefix
// keeps two copies of one URDF apart, and the q order follows the parts.
TEST(ScenarioParts, WeldsPrefixesAndTheGeneratedSensor) {
  const std::string text = std::string(kPlatform) + R"(    - urdf: ../models/space_robot_planar.urdf
      attach:
        parent: rp_psi_link
        origin: {xyz: [0, 0, 0.0122]}
        sensor: {axes: [x, y, rz], stiffness: [1e6, 1e6, 1e3], damping: [1, 1, 0.1], deflection: [0.001, 0.001, 0.05],
                 load: [800, 800, 12], velocity: [1, 1, 10], body: {mass: 0.025, inertia: [3e-6, 3e-6, 5e-6]}}
    - urdf: ../models/space_robot_planar.urdf
      prefix: b_
      attach: {parent: sr_link4, origin: {xyz: [0.1, 0, 0], rpy: [0, 0, 1.5]}}
)";
  const Scenario s = loadScenarioString(text, source("scenarios/parts.yaml").string(), source("scenarios"));
  EXPECT_EQ(s.plant.sensor_joints, (std::vector<std::string>{"ft_x", "ft_y", "ft_rz"}));
  const Model& m = s.plant.model;
  EXPECT_EQ(m.nv(), 3 + 3 + 5 + 5);
  EXPECT_EQ(m.name(), "planar_platform");
  EXPECT_EQ(m.joint(*m.jointId("b_sr_wheel")).idx_v, 11);  // after the first SR's joints
  // The second SR's base is welded to sr_link4, 0.1 m along it and turned by 1.5 rad.
  const auto base = m.frameId("b_sr_base");
  ASSERT_TRUE(base);
  const Frame& f = m.frames()[static_cast<std::size_t>(*base)];
  EXPECT_EQ(f.body, *m.bodyId("sr_link4"));
  EXPECT_NEAR(f.placement.translation.x(), 0.1, 1e-15);
  EXPECT_NEAR(f.placement.rotation(1, 0), std::sin(1.5), 1e-15);
  EXPECT_NEAR(m.inertia(*m.bodyId("ft_link_x")).mass, 0.025, 1e-15);
  EXPECT_EQ(m.joint(*m.jointId("ft_rz")).compliance->stiffness, 1e3);
}

const char* kSr = "    - urdf: ../models/space_robot_planar.urdf\n";

TEST(ScenarioPartsErrors, UnknownParentLinkGetsDidYouMean) {
  EXPECT_THAT(
      partsErrorOf(std::string(kPlatform) + kSr + "      attach: {parent: rp_psi_lnk}\n"),
      HasSubstr("bad.yaml:6:24: plant.parts[1].attach.parent: no link 'rp_psi_lnk' in the earlier parts "
                "(did you mean 'rp_psi_link'?); expected a link of an earlier part"));
}

TEST(ScenarioPartsErrors, DuplicateLinkNamesAcrossParts) {
  const std::string text = "plant:\n  parts:\n    - urdf: ../models/planar_testbed.urdf\n" +
                           std::string(kSr) + "      attach: {parent: sr_link4}\n";
  EXPECT_THAT(partsErrorOf(text),
              HasSubstr("bad.yaml:4:13: plant.parts[1].urdf: link 'sr_base' is also a link of part "
                        "0 (planar_testbed.urdf); expected link names unique across the parts (a "
                        "prefix for one of them)"));
}

TEST(ScenarioPartsErrors, DuplicateJointNamesAcrossParts) {
  // A prefix on the links only would not do: the weld's own name collides with a part's joint.
  const std::string text =
      std::string(kPlatform) + kSr + "      attach: {parent: rp_psi_link, joint: rp_x}\n";
  EXPECT_THAT(partsErrorOf(text),
              HasSubstr("plant.parts[1].attach.joint: joint 'rp_x' is also a joint of part 0 "
                        "(planar_platform.urdf); expected joint names unique across the parts"));
}

TEST(ScenarioPartsErrors, APartThatFailsToLoadPassesItsErrorThrough) {
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_parts_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(source("models/space_robot_planar.urdf"));
  std::string urdf((std::istreambuf_iterator<char>(in)), {});
  urdf.replace(urdf.find("ixx=\"2.4552e-5\""), 15, "ixx=\"2.4552\"");
  std::ofstream(dir / "bad.urdf") << urdf;
  std::ofstream(dir / "platform.urdf") << std::ifstream(source("models/planar_platform.urdf")).rdbuf();
  const std::string text =
      "plant:\n  parts:\n    - urdf: platform.urdf\n    - urdf: bad.urdf\n      attach: {parent: "
      "rp_psi_link}\n";
  std::string error = "(no error)";
  try {
    (void)loadScenarioString(text, (dir / "s.yaml").string(), dir);
  } catch (const ConfigError& e) {
    error = e.what();
  }
  EXPECT_THAT(error, HasSubstr("s.yaml:4:13: plant.parts[1].urdf: cannot be loaded: "));
  EXPECT_THAT(error,
              HasSubstr("bad.urdf:52: <link 'sr_link1'>: the body of link 'sr_link1' has principal moments"));
  EXPECT_THAT(error, HasSubstr("violate the triangle inequality"));
}

std::string sensorPart(const std::string& axes, const std::string& stiffness) {
  return std::string(kPlatform) + kSr +
         "      attach:\n        parent: rp_psi_link\n        sensor:\n          axes: " + axes +
         "\n          stiffness: " + stiffness +
         "\n          damping: [1, 1, 1]\n          deflection: [0.001, 0.001, 0.05]\n"
         "          load: [800, 800, 12]\n          velocity: [1, 1, 10]\n"
         "          body: {mass: 0.025, inertia: [3e-6, 3e-6, 5e-6]}\n";
}

TEST(ScenarioPartsErrors, WrongSensorAxisCount) {
  EXPECT_THAT(
      partsErrorOf(sensorPart("[x, y]", "[1e6, 1e6]")),
      HasSubstr(
          "bad.yaml:9:17: plant.parts[1].attach.sensor.axes: has 2 axes; expected 3 axes (planar: x, y, "
          "rz) or 6 (x, y, z and rx, ry, rz in any order)"));
  EXPECT_THAT(
      partsErrorOf(sensorPart("[x, y, rz]", "[1e6, 1e6]")),
      HasSubstr("bad.yaml:10:22: plant.parts[1].attach.sensor.stiffness: has 2 values for 3 axes; expected "
                "one value per axis, in the order of axes"));
  EXPECT_THAT(partsErrorOf(sensorPart("[x, y, rw]", "[1e6, 1e6, 1e3]")),
              HasSubstr("plant.parts[1].attach.sensor.axes[2]: 'rw' is not a valid choice; expected one of "
                        "x, y, z, rx, ry, rz"));
}

TEST(ScenarioPartsErrors, ASecondSensor) {
  const std::string sensor =
      "        sensor: {axes: [x, y, rz], stiffness: [1, 1, 1], damping: [1, 1, 1], deflection: [1, 1, 1], "
      "load: [1, "
      "1, 1],\n                 velocity: [1, 1, 1], body: {mass: 1, inertia: [1, 1, 1]}}\n";
  const std::string text = std::string(kPlatform) + kSr + "      attach:\n        parent: rp_psi_link\n" +
                           sensor + kSr + "      prefix: b_\n      attach:\n        parent: sr_link4\n" +
                           sensor;
  EXPECT_THAT(partsErrorOf(text),
              HasSubstr("bad.yaml:14:17: plant.parts[2].attach.sensor: a second sensor (part 1 "
                        "(space_robot_planar.urdf) has one); expected at most one sensor in a plant"));
}

TEST(ScenarioPartsErrors, UrdfAndPartsTogetherOrAttachOnTheFirstPart) {
  EXPECT_THAT(
      partsErrorOf(std::string(kBase) + "plant:\n  parts:\n    - urdf: ../models/planar_platform.urdf\n"),
      HasSubstr("plant: sets both urdf and parts; expected one of them (urdf: ~ drops an included urdf)"));
  EXPECT_THAT(partsErrorOf(std::string(kPlatform) + "      attach: {parent: rp_base}\n"),
              HasSubstr("plant.parts[0].attach: is set on the first part"));
}

TEST(ScenarioErrors, NotYaml) {
  EXPECT_THAT(partsErrorOf("plant: {urdf: [\n"), HasSubstr("bad.yaml:2:1: not valid YAML"));
}

}  // namespace
}  // namespace freefloat
