#include "freefloat/station/sim_testbed.hpp"

#include <algorithm>
#include <stdexcept>

namespace freefloat::station {

namespace {

// The simulated instruments' reading, as the sensor reports it: always fresh, one per tick.
class SimSensor final : public ForceTorqueSensor {
 public:
  SimSensor(std::string name, const Simulation& sim) : ForceTorqueSensor(std::move(name)), sim_(sim) {}
  void read(Vector6& wrench) override {
    wrench = sim_.measurement().wrench;
    ++health_.sequence;
  }

 private:
  const Simulation& sim_;
};

class SimEncoders final : public JointEncoders {
 public:
  SimEncoders(std::string name, std::vector<std::string> joints, const Simulation& sim)
      : JointEncoders(std::move(name), std::move(joints)), sim_(sim) {
    const ControlContext context = sim.controlContext();
    for (const std::string& j : this->joints()) index_.push_back(context.encoder(j));
  }
  void read(std::span<double> positions) override {
    for (std::size_t k = 0; k < index_.size(); ++k)
      positions[k] = sim_.measurement().joint_positions[index_[k]];
    ++health_.sequence;
  }

 private:
  const Simulation& sim_;
  std::vector<int> index_;
};

// Drives and thrusters alike: the plant's inputs; safe is 0 V (the simulated drive has no
// brake: its back-EMF damps it) or every thruster off.
template <class Kind>
class SimInputs final : public Kind {
 public:
  SimInputs(std::string name, std::vector<std::string> inputs, Simulation& sim)
      : Kind(std::move(name), std::move(inputs)), sim_(sim) {
    const ControlContext context = sim.controlContext();
    for (const std::string& in : this->inputs()) index_.push_back(context.input(in));
  }
  void uncommanded(std::span<double> commands) override {
    for (std::size_t k = 0; k < index_.size(); ++k) commands[k] = sim_.inputs()[index_[k]];
  }
  void write(std::span<const double> commands) override {
    for (std::size_t k = 0; k < index_.size(); ++k) sim_.inputs()[index_[k]] = commands[k];
  }
  void safeStop() override {
    for (int i : index_) sim_.inputs()[i] = 0.0;
  }

 private:
  Simulation& sim_;
  std::vector<int> index_;
};

// The servo's own position loop: a PD on the simulated encoder drives the joint's voltage
// input, toward the goal, or toward where it was when it began to hold.
class SimServos final : public PositionServos {
 public:
  SimServos(std::string name, std::vector<std::string> joints, Simulation& sim, double kp, double kd)
      : PositionServos(std::move(name), std::move(joints)), sim_(sim) {
    const ControlContext c = sim.controlContext();
    for (const std::string& j : this->joints()) {
      encoder_.push_back(c.encoder(j));
      input_.push_back(c.input("V:" + j));
      loops_.push_back({.kp = kp, .kd = kd});
    }
    held_.assign(encoder_.size(), 0.0);
  }
  void read(std::span<double> positions) override {
    for (std::size_t k = 0; k < encoder_.size(); ++k) positions[k] = position(k);
    ++health_.sequence;
  }
  void write(std::span<const double> goals) override {
    holding_ = false;
    drive(goals);
  }
  void hold() override {
    if (!holding_)
      for (std::size_t k = 0; k < encoder_.size(); ++k) held_[k] = position(k);
    holding_ = true;
    drive(held_);
  }

 private:
  [[nodiscard]] double position(std::size_t k) const {
    return sim_.measurement().joint_positions[encoder_[k]];
  }
  void drive(std::span<const double> goals) {
    const double h = sim_.spec().simulation.control_period;
    for (std::size_t k = 0; k < encoder_.size(); ++k)
      sim_.inputs()[input_[k]] = loops_[k].voltage(goals[k], position(k), h);
  }

  Simulation& sim_;
  std::vector<int> encoder_, input_;
  std::vector<PositionLoop> loops_;
  std::vector<double> held_;
  bool holding_ = false;
};

}  // namespace

SimTestbed::SimTestbed(std::unique_ptr<Simulation> sim) : sim_(std::move(sim)) {
  if (sim_->controlContext().encoders.empty() && !sim_->plant().hasSensor())
    throw std::invalid_argument("sim backend: the scenario has no instruments to read (its `instruments`)");
  has_sensor_ = sim_->plant().hasSensor();
}

std::unique_ptr<ForceTorqueSensor> SimTestbed::sensor(std::string name) {
  if (!has_sensor_)
    throw std::invalid_argument("sim backend: the scenario's plant has no force-torque sensor");
  return std::make_unique<SimSensor>(std::move(name), *sim_);
}

std::unique_ptr<JointEncoders> SimTestbed::encoders(std::string name, std::vector<std::string> joints) {
  return std::make_unique<SimEncoders>(std::move(name), std::move(joints), *sim_);
}

std::unique_ptr<Actuator> SimTestbed::drives(std::string name, std::vector<std::string> inputs) {
  return std::make_unique<SimInputs<Drives>>(std::move(name), std::move(inputs), *sim_);
}

std::unique_ptr<Actuator> SimTestbed::thrusters(std::string name, std::vector<std::string> inputs) {
  return std::make_unique<SimInputs<Thrusters>>(std::move(name), std::move(inputs), *sim_);
}

std::unique_ptr<PositionServos> SimTestbed::servos(std::string name, std::vector<std::string> joints,
                                                   double kp, double kd) {
  return std::make_unique<SimServos>(std::move(name), std::move(joints), *sim_, kp, kd);
}

void SimTestbed::linkEmulatedServos(std::vector<std::string> joints, std::vector<ServoJoint> servos,
                                    dynamixel::DynamixelEmulator& emulator, double kp, double kd) {
  const ControlContext c = sim_->controlContext();
  for (std::size_t k = 0; k < joints.size(); ++k)
    links_.push_back({.encoder = c.encoder(joints[k]),
                      .input = c.input("V:" + joints[k]),
                      .servo = servos.at(k),
                      .emulator = &emulator,
                      .loop = {.kp = kp, .kd = kd}});
}

void SimTestbed::begin(double t) {
  sim_->sense(t);
  for (const ServoLink& l : links_)  // what the bus reads is where the simulated joint is
    l.emulator->drive(l.servo.id, countsFromRadians(sim_->measurement().joint_positions[l.encoder], l.servo));
  if (has_sensor_) {
    const std::lock_guard lock(wrench_mutex_);
    measured_wrench_ = sim_->measurement().wrench;
  }
}

int SimTestbed::end(double t) {
  // The emulated servos' own loops drive the simulated joints toward what the bus commanded.
  const double h = sim_->spec().simulation.control_period;
  for (ServoLink& l : links_) {
    const double q = sim_->measurement().joint_positions[l.encoder];
    const double goal = radiansFromCounts(l.emulator->goalPosition(l.servo.id), l.servo);
    const double v = l.loop.voltage(goal, q, h);
    sim_->inputs()[l.input] = l.emulator->torqueEnabled(l.servo.id) ? v : 0.0;
  }
  return sim_->actuate(t);
}

void SimTestbed::advance(double t) { sim_->advance(t); }

Vector6 SimTestbed::measuredWrench() const {
  const std::lock_guard lock(wrench_mutex_);
  return measured_wrench_;
}

}  // namespace freefloat::station
