// STATION.yaml: the station on the sim backend is `freefloat run`'s loop (its log matches bit for
// bit), and every error names file, line and key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"
#include "freefloat/station/dynamixel_servos.hpp"
#include "freefloat/station/station_file.hpp"
#include "log_files.hpp"
#include "station_files.hpp"

namespace freefloat::station {
namespace {

using test::sourceDir;
using test::writeStation;

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(StationFile, TheSimBackendMatchesFreefloatRunBitForBit) {
  // The planar lab: force feedback with the CoM regulator on the Mini40 through its noise, bias,
  // quantisation and one tick of latency; DOPRI5. Every state, input and controller signal.
  const std::string scenario = sourceDir() + "/scenarios/planar_lab.yaml";
  const std::vector<std::string> signals{"/q/**",  "/v/**",       "/u/**",
                                         "/ft/**", "/encoder/**", "/controller/**"};
  const std::vector<std::string> sets{"simulation.duration=0.5"};
  const auto run_log = test::scratchFile("_run");
  {
    const Scenario s = loadScenario(scenario, sets);
    const auto sim = makeSimulation(s);
    sim->openLog(run_log.string(), 1e-3, signals);
    sim->run();
  }
  const auto station_log = test::scratchFile("_station");
  std::string list;
  for (const std::string& g : signals) list += (list.empty() ? "\"" : ", \"") + g + "\"";
  const auto file =
      writeStation("bit_for_bit", "scenario: " + scenario +
                                      "\nautostart: true\npaced: false\nrealtime: false\nlog: {file: " +
                                      station_log.string() + ", signals: [" + list + "]}\n");
  StationFile f = loadStation(file, std::vector<std::string>{"scenario.simulation.duration=0.5"});
  EXPECT_EQ(f.setup.duration, 0.5);
  Station station(std::move(f.setup));
  station.step(1'000'000);  // to the duration's last tick, which finalizes
  const StationSummary s = station.finish();
  EXPECT_TRUE(s.faults.empty());
  EXPECT_EQ(s.ticks, 501);
  EXPECT_EQ(s.log.file, station_log.string());
  const std::string a = fileText(run_log), b = fileText(station_log);
  EXPECT_GT(a.size(), 100000U);
  EXPECT_TRUE(a == b) << "the station's log differs from freefloat run's";
}

TEST(StationFile, EveryDeviceKindAndItsChannels) {
  const std::string scenario = sourceDir() + "/scenarios/planar_lab.yaml";
  const auto file = writeStation("devices", "scenario: " + scenario + R"(
duration: 0.01
devices:
  ft: {kind: force_torque, backend: sim}
  platform: {kind: encoders, backend: sim, joints: [rp_x, rp_y, rp_psi]}
  arm: {kind: encoders, backend: sim}
  rp: {kind: drives, backend: sim, inputs: ["V:rp_x", "V:rp_y", "V:rp_psi"]}
  sr: {kind: drives, backend: sim}
watchdogs:
  ft: {stale_ticks: 2}
limits:
  positions: {rp_x: [-0.1, 0.1]}
  wrench: [10, 10, 50, 1, 1, 1]
)");
  const StationFile f = loadStation(file);
  ASSERT_EQ(f.setup.encoders.size(), 2U);
  EXPECT_EQ(f.setup.encoders[1]->joints(),
            (std::vector<std::string>{"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"}));
  ASSERT_EQ(f.setup.actuators.size(), 2U);
  EXPECT_EQ(f.setup.actuators[1]->inputs().size(), 4U);  // the SR's four joints
  EXPECT_EQ(f.setup.limits.wrench.size(), 6U);
  EXPECT_EQ(f.setup.watchdogs.at("ft").stale_ticks, 2);
}

// The error of a station file, "" if it loads.
std::string errorOf(const std::string& name, const std::string& body) {
  const auto file = writeStation(name, "scenario: " + sourceDir() + "/scenarios/planar_lab.yaml\n" + body);
  try {
    (void)loadStation(file);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(StationFile, ErrorsNameFileLineAndKey) {
  EXPECT_NE(errorOf("unknown_key", "autostrat: true\n").find("freefloat_station_unknown_key.yaml:2"),
            std::string::npos);
  EXPECT_NE(errorOf("unknown_key", "autostrat: true\n").find("autostart"),
            std::string::npos);  // did you mean
  const std::string kind = errorOf("kind", "devices:\n  ft: {kind: forcetorque, backend: sim}\n");
  EXPECT_NE(kind.find("devices.ft.kind"), std::string::npos) << kind;
  EXPECT_NE(kind.find("force_torque"), std::string::npos) << kind;
  const std::string joint =
      errorOf("joint", "devices:\n  e: {kind: encoders, backend: sim, joints: [rp_z]}\n");
  EXPECT_NE(joint.find("rp_z"), std::string::npos) << joint;
  EXPECT_NE(joint.find(":3:"), std::string::npos) << joint;
  const std::string unserved = errorOf("unserved", "devices:\n  ft: {kind: force_torque, backend: sim}\n");
  EXPECT_EQ(unserved, "");  // the file loads; the Station refuses it (no encoders, no drives)
  const std::string watchdog = errorOf("watchdog", "watchdogs:\n  box: {timeout: 0.01}\n");
  EXPECT_NE(watchdog.find("box"), std::string::npos) << watchdog;
  const std::string limit = errorOf("limit", "limits:\n  positions: {rp_q: [-1, 1]}\n");
  EXPECT_NE(limit.find("rp_q"), std::string::npos) << limit;
  const std::string bounds = errorOf("bounds", "limits:\n  positions: {rp_x: [1, -1]}\n");
  EXPECT_NE(bounds.find("min < max"), std::string::npos) << bounds;
  const std::string netft = errorOf("netft", "devices:\n  ft: {kind: encoders, backend: netft}\n");
  EXPECT_NE(netft.find("netft"), std::string::npos) << netft;
}

TEST(StationFile, AStationThatLeavesAnInputUncommandedIsRefused) {
  const auto file =
      writeStation("partial_devices", "scenario: " + sourceDir() + "/scenarios/planar_lab.yaml\n" +
                                          "devices:\n  ft: {kind: force_torque, backend: sim}\n"
                                          "  enc: {kind: encoders, backend: sim}\n");
  StationFile f = loadStation(file);
  try {
    const Station st(std::move(f.setup));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no device commands input V:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace freefloat::station

namespace freefloat::station {
namespace {

using test::writeStation;

// The planar lab with the SR's joints on position servos, the platform's axes by hand.
std::string servoStation() {
  return test::planarLabStation("autostart: false\npaced: false\nrealtime: false\n") +
         R"(  sr: {kind: servos, backend: sim, joints: [sr_joint1, sr_joint2, sr_joint3, sr_joint4], kp: 100, kd: 2}
manual:
  rp_x: {kp: 5000, speed: 0.02, home: 0}
  rp_psi: {kp: 30, speed: 0.2, home: 0}
servo_motion:
  - {t: 0, q: [0, 0, 0, 0]}
  - {t: 1, q: [0.4, -0.3, 0.2, 0]}
)";
}

double encoder(const Station& st, const std::string& joint) {
  return st.properties().value(st.properties().resolve("/encoder/" + joint));
}

TEST(StationManual, AMoveRampsTheAxisToItsGoalAndHoldsIt) {
  const auto file = writeStation("manual", servoStation());
  StationFile f = loadStation(file, std::vector<std::string>{"scenario.simulation.duration=60"});
  Station st(std::move(f.setup));
  st.post(OperatorCommand::kArm);
  st.post({.command = OperatorCommand::kMove, .axis = "rp_x", .values = {0.02}});
  st.step(500);  // 0.5 s: the reference has walked 1 cm of the 2
  EXPECT_EQ(st.state(), StationState::kManual);
  EXPECT_NEAR(encoder(st, "rp_x"), 0.01, 2e-3);
  st.step(1500);  // at the goal since 1 s, holding it
  // A P loop on a screw that back-EMF makes a velocity source: 1 V is 3 mm/s, so 5000 V/m
  // leaves a steady error of a few encoder counts (5 µm each).
  EXPECT_NEAR(encoder(st, "rp_x"), 0.02, 2e-4);
  st.post({.command = OperatorCommand::kJog, .axis = "rp_x", .values = {-0.005}});
  st.post({.command = OperatorCommand::kSpeed, .axis = "rp_x", .values = {0.05}});
  st.step(1000);
  EXPECT_NEAR(encoder(st, "rp_x"), 0.015, 2e-4);
  st.post(OperatorCommand::kHome);
  st.step(2000);
  EXPECT_NEAR(encoder(st, "rp_x"), 0.0, 2e-4);
  // What the manual state refuses, and what the lifecycle does.
  st.post({.command = OperatorCommand::kMove, .axis = "rp_q", .values = {0.1}});
  st.step(1);
  EXPECT_EQ(st.status().refusal, "no manual axis 'rp_q' (the station's: rp_x, rp_psi)");
  st.post(OperatorCommand::kStart);
  st.step(1);
  EXPECT_EQ(st.status().refusal, "cannot start when manual");
  st.post(OperatorCommand::kStop);
  st.step(1);
  EXPECT_EQ(st.state(), StationState::kArmed);
  EXPECT_TRUE(st.finish().faults.empty());
}

TEST(StationServos, TheSequenceDrivesTheSrsServosWhileTheControllersRun) {
  const auto file = writeStation("servos", servoStation());
  StationFile f = loadStation(file, std::vector<std::string>{"scenario.simulation.duration=60"});
  Station st(std::move(f.setup));
  st.post(OperatorCommand::kArm);
  st.post(OperatorCommand::kStart);
  st.step(300);  // the force loop's tare (0.2 s) with the arm held
  EXPECT_NEAR(encoder(st, "sr_joint1"), 0.0, 1e-3);
  st.post(OperatorCommand::kServoSequence);
  st.step(2000);  // the last waypoint at 1 s; a second to settle
  EXPECT_EQ(st.state(), StationState::kRunning);
  // The MX-28's own loop, a PD of 12 V/rad: within a few counts (1.5 mrad each) of the goals.
  EXPECT_NEAR(encoder(st, "sr_joint1"), 0.4, 0.01);
  EXPECT_NEAR(encoder(st, "sr_joint2"), -0.3, 0.01);
  EXPECT_NEAR(encoder(st, "sr_joint3"), 0.2, 0.01);
  st.post({.command = OperatorCommand::kServoJoints, .values = {0.1, 0.1, 0.1, 0.1}});
  st.step(1500);
  EXPECT_NEAR(encoder(st, "sr_joint4"), 0.1, 0.01);
  // An e-stop holds the servos where they are.
  st.post(OperatorCommand::kEStop);
  st.step(1000);
  EXPECT_NEAR(encoder(st, "sr_joint1"), 0.1, 0.01);
  const StationSummary s = st.finish();
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kOperatorStop);
}

TEST(StationServos, AControllerOnAServosInputIsRefused) {
  // A joint servo controller on an SR joint conflicts with the servo that drives it.
  const auto file = writeStation("servo_conflict", servoStation());
  StationFile f =
      loadStation(file, std::vector<std::string>{"scenario.controller.joint_servo.kp=12",
                                                 "scenario.controller.joint_servo.kd=0.5",
                                                 "scenario.controller.joint_servo.targets.sr_joint1=0.3"});
  try {
    const Station st(std::move(f.setup));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "station: a controller commands V:sr_joint1, which its servo drives");
  }
}

}  // namespace
}  // namespace freefloat::station

namespace freefloat::station {
namespace {

using test::writeStation;

TEST(StationServos, ADynamixelHardwareErrorSafeStopsNamingTheServoAndAResetReboots) {
  // The SR's servos on an emulated Dynamixel bus (a pseudo terminal), the rest simulated.
  const auto file = writeStation("dynamixel", test::planarLabStation("paced: false\nrealtime: false\n") +
                                                  test::kEmulatedDynamixelSr + R"(watchdogs:
  sr: {timeout: 0.5}
)");
  StationFile f = loadStation(file);
  auto* servos = dynamic_cast<DynamixelServos*>(f.setup.servos.at(0).get());
  ASSERT_NE(servos, nullptr);
  Station st(std::move(f.setup));
  // The bus runs on its own thread in real time; the stepped loop waits for it where it must.
  const auto stepUntil = [&](const auto& done) {
    for (int k = 0; k < 3000 && !done(); ++k) {
      st.step(1);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return done();
  };
  st.post(OperatorCommand::kArm);  // refused: the bus has completed no cycle yet
  st.step(1);
  EXPECT_EQ(st.status().refusal, "cannot arm: sr has delivered no data yet");
  ASSERT_TRUE(stepUntil([&] { return servos->health().sequence > 2; }));
  st.post(OperatorCommand::kArm);
  st.step(1);
  EXPECT_EQ(st.state(), StationState::kArmed);
  servos->emulator()->raiseHardwareError(2, 0x20);  // overload on the elbow's servo
  ASSERT_TRUE(stepUntil([&] { return st.state() == StationState::kSafeStopped; }));
  const StationStatus status = st.status();
  ASSERT_TRUE(status.fault);
  EXPECT_EQ(status.fault->kind, FaultKind::kDeviceStatus);
  EXPECT_NE(status.fault->message.find("sr_joint2 (id 2): overload"), std::string::npos)
      << status.fault->message;
  st.post(OperatorCommand::kReset);  // reboots the servo: its error clears
  ASSERT_TRUE(stepUntil([&] { return st.state() == StationState::kArmed && servos->health().status == 0; }));
  st.step(200);
  EXPECT_EQ(st.state(), StationState::kArmed);
  EXPECT_EQ(st.finish().faults.size(), 1U);
}

}  // namespace
}  // namespace freefloat::station
