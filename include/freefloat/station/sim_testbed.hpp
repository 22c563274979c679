#pragma once
// The `sim` backend: a scenario's plant and instruments (a Simulation without controllers: the
// station ticks them) behind the station's device interfaces, stepped once per station tick.
// It is `freefloat run`'s own loop, driven from outside, so a station run with every device on
// it matches `freefloat run` of the same scenario bit for bit.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "freefloat/sim/simulation.hpp"
#include "freefloat/station/devices.hpp"
#include "freefloat/station/dynamixel_emulator.hpp"
#include "freefloat/station/dynamixel_servos.hpp"
#include "freefloat/station/position_loop.hpp"

namespace freefloat::station {

class SimTestbed {
 public:
  /// `sim` must have instruments (what the devices read).
  explicit SimTestbed(std::unique_ptr<Simulation> sim);

  [[nodiscard]] Simulation& simulation() { return *sim_; }

  /// Devices over the simulated instruments and inputs; each throws std::invalid_argument
  /// naming a joint or input the scenario does not have. The testbed outlives them.
  std::unique_ptr<ForceTorqueSensor> sensor(std::string name);
  std::unique_ptr<JointEncoders> encoders(std::string name, std::vector<std::string> joints);
  std::unique_ptr<Actuator> drives(std::string name, std::vector<std::string> inputs);
  std::unique_ptr<Actuator> thrusters(std::string name, std::vector<std::string> inputs);
  /// Position servos on the SR's voltage-driven joints: each servo's own loop, a PD of gains
  /// kp (V/rad) and kd (V s/rad) on its encoder, drives V:<joint> (as an MX-28's firmware
  /// drives its motor).
  std::unique_ptr<PositionServos> servos(std::string name, std::vector<std::string> joints, double kp,
                                         double kd);

  /// Hardware in the loop through a Dynamixel bus: the emulated servos `joints` (ids and
  /// counts as `servos`) are the simulated SR's joints. Each tick the emulator's present
  /// positions are the simulated joints' and the joints are driven toward the emulator's goals
  /// by the servo's own loop (kp, kd as servos() above); a servo whose torque is off is limp.
  /// The emulator must outlive the testbed's ticks.
  void linkEmulatedServos(std::vector<std::string> joints, std::vector<ServoJoint> servos,
                          dynamixel::DynamixelEmulator& emulator, double kp, double kd);

  // The station's tick: begin(t) before the devices are read, end(t) after they are written,
  // advance(t) after the tick is logged.
  void begin(double t);
  /// Holds what the actuators wrote (Simulation::actuate); the number of plant limits crossed.
  int end(double t);
  void advance(double t);

  /// What the simulated instruments read at the last begin(), from any thread: what an
  /// emulated Net F/T box streams.
  [[nodiscard]] Vector6 measuredWrench() const;

 private:
  struct ServoLink {
    int encoder, input;
    ServoJoint servo;
    dynamixel::DynamixelEmulator* emulator;
    PositionLoop loop;
  };

  std::unique_ptr<Simulation> sim_;
  std::vector<ServoLink> links_;
  mutable std::mutex wrench_mutex_;
  Vector6 measured_wrench_ = Vector6::Zero();
  bool has_sensor_ = false;
};

}  // namespace freefloat::station
