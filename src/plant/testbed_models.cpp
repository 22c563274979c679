#include "freefloat/plant/testbed_models.hpp"

#include <numbers>

namespace freefloat {

namespace {

// Supply of the RE 65 and of the wheel motor (EST): the RE 65's nominal voltage [H4.1].
constexpr double kRe65Supply = 48.0;

DriveSpec leadScrewAxis(const std::string& joint) {
  // GP 52 C 4.3:1, η = 0.90 (1 stage, EST [H4.3]); ball screw, 10 mm lead (EST [H5]),
  // η = 0.9 [H5]: N = 4.3 · 2π / 0.010 = 2701.77 rad/m, as the URDF's rotor says.
  return {joint, {re65Motor48V(), gearhead(4.3, 0.90) * leadScrew(0.010, 0.9)}};
}

}  // namespace

DcMotorParameters re65Motor48V() {
  DcMotorParameters m;
  m.torque_constant = 0.123;  // 123 mN·m/A; the speed constant gives kE = 0.1227 V·s/rad [H4.1]
  m.resistance = 0.365;       // terminal resistance [H4.1]
  // Coulomb friction that draws the no-load current: 0.123 N·m/A · 0.289 A [H4.1].
  m.coulomb_friction = 0.123 * 0.289;
  m.voltage_limit = kRe65Supply;
  m.current_limit = 30.0;  // ESCON 70/10-class peak current (EST)
  return m;
}

DcMotorParameters mx28Motor12V() {
  // [H3.6] gives output figures at 12 V: 1.786 N·m/A through 193:1 and a 1.4 A stall, so
  // C = 1.786 / 193 (gear losses folded in: the drive's η is 1) and R = 12 V / 1.4 A.
  DcMotorParameters m;
  m.torque_constant = 1.786 / 193.0;
  m.resistance = 12.0 / 1.4;
  // Motor-side Coulomb friction for the 55 rpm no-load speed [H3.6] with the URDF's joint
  // friction (0.02 N·m + 0.01 N·m·s/rad at 5.76 rad/s): N·b_C = N·C·i_nl − 0.0776 N·m.
  const double w_nl = 55.0 * 2.0 * std::numbers::pi / 60.0;
  const double i_nl = (12.0 - m.torque_constant * 193.0 * w_nl) / m.resistance;
  m.coulomb_friction = (193.0 * m.torque_constant * i_nl - (0.02 + 0.01 * w_nl)) / 193.0;
  m.voltage_limit = 12.0;
  return m;
}

DcMotorParameters wheelMotor24V() {
  DcMotorParameters m;  // EST: a Ø40 mm, 24 V graphite-brush DC motor
  m.torque_constant = 0.030;
  m.resistance = 0.30;
  m.voltage_limit = 24.0;
  m.current_limit = 10.0;
  return m;
}

DcDrive sizedDrive(const Joint& joint, double supply_voltage) {
  const double N = joint.gear_ratio;
  DcMotorParameters m;
  m.torque_constant = supply_voltage / (1.2 * joint.limits.velocity * N);
  m.resistance = N * m.torque_constant * supply_voltage / (2.0 * joint.limits.effort);
  m.voltage_limit = supply_voltage;
  return {m, gearhead(N, 1.0)};
}

ThrusterSet planarSpaceRobotThrusters() {
  // l_T = 0.10 m inside the base's 0.26 × 0.22 m footprint, at its mid-height z = 0.04 m
  // (docs/models.md §4); 1 N cold-gas class thrust (EST).
  return planarEightThrusters(0.10, 0.04, 1.0);
}

PlantDescription planarSpaceRobot(Model model) {
  PlantDescription d{
      .model = std::move(model), .thruster_body = "sr_base", .thrusters = planarSpaceRobotThrusters()};
  d.drives.push_back({"sr_wheel", {wheelMotor24V(), gearhead(4.3, 0.90)}});
  for (const char* j : {"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"})
    d.drives.push_back({j, {mx28Motor12V(), gearhead(193.0, 1.0)}});
  return d;
}

PlantDescription planarTestbed(Model model) {
  PlantDescription sr = planarSpaceRobot(std::move(model));
  PlantDescription d{.model = std::move(sr.model),
                     .thruster_body = "sr_base",
                     .thrusters = sr.thrusters,
                     .sensor_joints = {"ft_x", "ft_y", "ft_rz"}};
  d.drives.push_back(leadScrewAxis("rp_x"));
  d.drives.push_back(leadScrewAxis("rp_y"));
  // GP 52 C 12:1 (order 223083 [H4.3]), 2 stages, η = 0.83 (EST [H4.3]).
  d.drives.push_back({"rp_psi", {re65Motor48V(), gearhead(12.0, 0.83)}});
  d.drives.insert(d.drives.end(), sr.drives.begin(), sr.drives.end());
  return d;
}

PlantDescription spatialTestbed(Model model) {
  PlantDescription d{.model = std::move(model),
                     .sensor_joints = {"ft_x", "ft_y", "ft_z", "ft_rz", "ft_ry", "ft_rx"}};
  for (int i = 1; i <= 7; ++i) d.drives.push_back({"rp_joint" + std::to_string(i), {}});
  for (int i = 1; i <= 6; ++i) d.drives.push_back({"sr_joint" + std::to_string(i), {}});
  for (DriveSpec& s : d.drives) {
    const auto id = d.model.jointId(s.joint);
    if (!id)
      throw PlantError("spatial testbed: no joint '" + s.joint + "' in model '" + d.model.name() + "'");
    s.drive = sizedDrive(d.model.joint(*id), kRe65Supply);
  }
  return d;
}

std::vector<std::string> planarSpaceRobotBodies() {
  return {"sr_base", "sr_wheel_link", "sr_link1", "sr_link2", "sr_link3", "sr_link4"};
}

}  // namespace freefloat
