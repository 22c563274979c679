#pragma once
// The shipped systems as plants: the URDFs of models/ plus their drives, thrusters and
// sensor (docs/models.md §6-7 gives every number and its source). The scenario files of a
// later issue will carry these parameters; until then they are built here.
#include <string>
#include <vector>

#include "freefloat/plant/plant.hpp"

namespace freefloat {

/// maxon RE 65, 48 V winding [H4.1], friction from its no-load current; ESCON-class 30 A
/// amplifier (EST).
DcMotorParameters re65Motor48V();
/// ROBOTIS MX-28AT at 12 V [H3.6]: motor constants referred from its output figures.
DcMotorParameters mx28Motor12V();
/// The momentum wheel's motor: a Ø40 mm-class DC motor at 24 V (EST).
DcMotorParameters wheelMotor24V();
/// A motor sized for a joint of unknown drive (EST): no-load speed 1.2 × the joint's
/// velocity limit and stall torque 2 × its effort limit at `supply_voltage`, through the
/// joint's rotor gear ratio.
DcDrive sizedDrive(const Joint& joint, double supply_voltage);

/// The planar SR's eight thrusters (III.6-III.10): l_T = 0.10 m, 1 N each (EST).
ThrusterSet planarSpaceRobotThrusters();

/// The planar SR (III.1) from space_robot_planar.urdf loaded with a planar root: drives on
/// the wheel and the four MX-28 joints (u = [V_MW V1..V4 T1..T8], III.14 with thrust).
PlantDescription planarSpaceRobot(Model model);

/// The planar testbed (III.28) from planar_testbed.urdf with a fixed root: RE 65 drives on
/// rp_x, rp_y (GP 52 C 4.3:1 and a 10 mm ball screw) and rp_psi (12:1), the 3-axis sensor,
/// and the SR's drives and thrusters. u = [V_x V_y V_ψ V_MW V1..V4 T1..T8].
PlantDescription planarTestbed(Model model);

/// The spatial testbed chain (III.71) from spatial_testbed.urdf, fixed root: sized drives
/// (EST) on the seven RP joints and six SR joints at 48 V, the 6-axis sensor.
PlantDescription spatialTestbed(Model model);

/// The SR bodies whose mass moments the thesis's MSR scales: base, wheel, links (Chapter IV).
std::vector<std::string> planarSpaceRobotBodies();

}  // namespace freefloat
