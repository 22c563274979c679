// Scenario files: the shipped ones build the same plants as the code did, includes and
// --set overrides merge, and every malformed input gets file, line, column, key and what was
// expected (one test per kind of mistake, on the message's text).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "freefloat/io/scenario.hpp"
#include "freefloat/multibody/configuration.hpp"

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
  EXPECT_EQ(sr.run.simulation.integrator.kind, IntegratorKind::Rosenbrock2);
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
              HasSubstr("simulation.duration: 'fast' is not a finite number; expected a number"));
}

TEST(ScenarioErrors, MissingRequiredValue) {
  EXPECT_THAT(errorOf("plant: {root: planar}\n"),
              HasSubstr("bad.yaml:1:8: plant.urdf: missing required value"));
}

TEST(ScenarioErrors, RangeViolations) {
  EXPECT_THAT(
      errorOf(kBase, {"plant.bodies.sr_link2.mass=-0.2"}),
      HasSubstr("--set plant.bodies.sr_link2.mass=-0.2: plant.bodies.sr_link2.mass: -0.2 kg is out of range; "
                "expected a value > 0 kg"));
  EXPECT_THAT(errorOf(kBase, {"plant.motors.mx28_12v.resistance=0"}),
              HasSubstr("plant.motors.mx28_12v.resistance: 0 ohm is out of range; expected a value > 0 ohm"));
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

TEST(ScenarioErrors, NotYaml) {
  EXPECT_THAT(errorOf("plant: {urdf: [\n"), HasSubstr("bad.yaml:2:1: not valid YAML"));
}

}  // namespace
}  // namespace freefloat
