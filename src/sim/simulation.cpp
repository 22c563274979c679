#include "freefloat/sim/simulation.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/momentum.hpp"

namespace freefloat {

namespace {

// Property names of a joint's coordinates: the joint's name, or name/x, name/y, ... for the
// multi-DOF root.
std::vector<std::string> coordinateNames(const Model& m, bool velocity) {
  std::vector<std::string> names;
  for (int i = 1; i < m.nbodies(); ++i) {
    const Joint& j = m.joint(i);
    const int n = velocity ? j.nv : j.nq;
    if (n == 1) {
      names.push_back(j.name);
    } else if (j.type == JointType::Planar) {
      for (const char* c : {"x", "y", "psi"}) names.push_back(j.name + "/" + c);
    } else if (velocity) {
      for (const char* c : {"vx", "vy", "vz", "wx", "wy", "wz"}) names.push_back(j.name + "/" + c);
    } else {
      for (const char* c : {"x", "y", "z", "qx", "qy", "qz", "qw"}) names.push_back(j.name + "/" + c);
    }
  }
  return names;
}

std::vector<std::string> coordinateUnits(const Model& m, bool velocity) {
  std::vector<std::string> units;
  for (int i = 1; i < m.nbodies(); ++i) {
    const Joint& j = m.joint(i);
    const std::string per = velocity ? "/s" : "";
    if (j.type == JointType::Revolute) units.push_back("rad" + per);
    if (j.type == JointType::Prismatic) units.push_back("m" + per);
    if (j.type == JointType::Planar)
      for (const char* u : {"m", "m", "rad"}) units.push_back(u + per);
    if (j.type == JointType::FreeFlyer) {
      for (int k = 0; k < 3; ++k) units.push_back("m" + per);
      for (int k = 0; k < (velocity ? 3 : 4); ++k) units.push_back(velocity ? "rad/s" : "");
    }
  }
  return units;
}

}  // namespace

PropertyBlock Simulation::addBlock(const std::string& prefix, const std::vector<std::string>& names,
                                   const std::vector<std::string>& units) {
  // One add() per signal with its own unit: a group's handles are consecutive, a block.
  const PropertyBlock b{tree_.size(), static_cast<int>(names.size())};
  for (std::size_t k = 0; k < names.size(); ++k) tree_.add(prefix + "/" + names[k], units[k]);
  return b;
}

Simulation::Simulation(PlantDescription plant, RunSpec spec,
                       std::optional<InstrumentsDescription> instruments)
    : plant_(std::move(plant)), spec_(std::move(spec)) {
  const Model& m = plant_.model();
  if (spec_.inputs.empty())
    for (const std::string& name : plant_.inputNames()) spec_.inputs.push_back({.name = name});
  if (static_cast<int>(spec_.inputs.size()) != plant_.nu())
    throw std::invalid_argument("run: " + std::to_string(spec_.inputs.size()) + " inputs for a plant with " +
                                std::to_string(plant_.nu()));
  q_ = spec_.q0.size() ? spec_.q0 : m.neutralConfiguration();
  v_ = spec_.v0.size() ? spec_.v0 : VectorX::Zero(m.nv());
  u_ = VectorX::Zero(plant_.nu());
  tau_ = VectorX::Zero(m.nv());
  qdd_ = VectorX::Zero(m.nv());
  integrator_ = makeIntegrator(spec_.simulation.integrator);
  for (const std::string& name : spec_.wrapped) wrap_q_.push_back(m.joint(*m.jointId(name)).idx_q);
  if (!plant_.description().space_robot.empty()) {
    const auto sr = m.bodyId(plant_.description().space_robot);
    if (!sr)
      throw std::invalid_argument("run: no body '" + plant_.description().space_robot +
                                  "' (plant.space_robot)");
    sr_body_ = *sr;
  }

  time_ = tree_.add("/time", "s", "simulated time");
  const auto qn = coordinateNames(m, false), vn = coordinateNames(m, true);
  const auto qu = coordinateUnits(m, false), vu = coordinateUnits(m, true);
  q_block_ = addBlock("/q", qn, qu);
  v_block_ = addBlock("/v", vn, vu);
  std::vector<std::string> inputs, input_units, drives;
  for (const DriveSpec& d : plant_.description().drives) {
    inputs.push_back("voltage/" + d.joint);
    input_units.emplace_back("V");
    drives.push_back(d.joint);
  }
  for (int k = 0; k < plant_.description().thrusters.size(); ++k) {
    inputs.push_back("thrust/T" + std::to_string(k + 1));
    input_units.emplace_back("N");
  }
  u_block_ = addBlock("/u", inputs, input_units);
  current_block_ = tree_.addVector("/drive/current", drives, "A");
  if (plant_.hasSensor())
    wrench_block_ = tree_.addVector("/ft/wrench", {"fx", "fy", "fz", "tx", "ty", "tz"},
                                    {"N", "N", "N", "N m", "N m", "N m"});
  p_block_ = tree_.addVector("/sr/momentum/linear", {"x", "y", "z"}, "kg m/s");
  h_block_ = tree_.addVector("/sr/momentum/angular", {"x", "y", "z"}, "kg m^2/s");
  com_block_ = tree_.addVector("/sr/com/position", {"x", "y", "z"}, "m");
  com_velocity_block_ = tree_.addVector("/sr/com/velocity", {"x", "y", "z"}, "m/s");
  sr_mass_ = subtreeMass(m, sr_body_);
  if (instruments) {
    instruments_.emplace(plant_, *instruments);
    // What the control station reads: the sensor through its imperfections, the encoders.
    if (plant_.hasSensor())
      measured_block_ = tree_.addVector("/ft/measured", {"fx", "fy", "fz", "tx", "ty", "tz"},
                                        {"N", "N", "N", "N m", "N m", "N m"});
    if (instruments_->hasGaugePath())
      gauge_block_ = tree_.addVector("/ft/gauge", {"v0", "v1", "v2", "v3", "v4", "v5"}, "V");
    std::vector<std::string> encoders, units;
    for (const EncoderSpec& e : instruments->encoders) {
      encoders.push_back(e.joint);
      units.emplace_back(m.joint(*m.jointId(e.joint)).type == JointType::Prismatic ? "m" : "rad");
    }
    encoder_block_ = addBlock("/encoder", encoders, units);
  }
  kinetic_ = tree_.add("/energy/kinetic", "J");
  potential_ = tree_.add("/energy/potential", "J");
  total_ = tree_.add("/energy/total", "J");
  limits_.emplace(plant_, spec_);
  commanded_ = VectorX::Zero(plant_.nu());
  std::vector<std::string> input_names;
  input_names.reserve(spec_.inputs.size());
  for (const InputSpec& in : spec_.inputs) input_names.push_back(in.name);
  controllers_ = ControllerSet(std::move(input_names));
}

ControlContext controlContext(const RunSpec& spec, const InstrumentsDescription* instruments) {
  ControlContext c;
  c.period = spec.simulation.control_period;
  for (const InputSpec& in : spec.inputs) {
    c.inputs.push_back(in.name);
    c.input_min.push_back(in.min);
    c.input_max.push_back(in.max);
  }
  if (instruments != nullptr)
    for (const EncoderSpec& e : instruments->encoders) c.encoders.push_back(e.joint);
  return c;
}

ControlContext Simulation::controlContext() const {
  return freefloat::controlContext(spec_, instruments_ ? &instruments_->description() : nullptr);
}

void Simulation::addController(std::unique_ptr<Controller> controller) {
  if (!instruments_)
    throw std::invalid_argument("run: a controller needs instruments to read (the scenario's `instruments`)");
  const PropertyBlock block{tree_.size(), static_cast<int>(controller->signals().size())};
  const std::vector<ControllerSignal> signals = controller->signals();
  controllers_.add(std::move(controller));  // checks the outputs before the tree grows
  for (const ControllerSignal& s : signals) tree_.add("/controller/" + s.name, s.unit);
  controller_blocks_.push_back(block);
}

void Simulation::openLog(const std::string& file, double period, const std::vector<std::string>& signals) {
  const std::vector<std::string> all{"/**"};
  log_.emplace(tree_, file,
               signals.empty() ? std::span<const std::string>(all) : std::span<const std::string>(signals),
               CsvLoggerOptions{.period = period, .partial_until_close = true});
}

std::string Simulation::coordinateSignal(int index) const {
  if (index < 0) return "(unknown)";
  const int nq = plant_.model().nq();
  return index < nq ? tree_.path(q_block_[index]) : tree_.path(v_block_[index - nq]);
}

void Simulation::measure(double t) {
  // The sensor's true load at the sampling instant, under the input still held: all six
  // axes (a 3-axis sensor's out-of-plane ones from the accelerations, Plant::sensorWrench).
  if (plant_.hasSensor()) {
    plant_.acceleration(t, q_, v_, qdd_);
    truth_ = plant_.sensorWrench(q_, v_, qdd_);
  }
  if (instruments_) instruments_->sample(t, truth_, q_, measurement_);
}

void Simulation::publishState(double t) {
  const Model& m = plant_.model();
  tree_.set(time_, t);
  tree_.set(q_block_, q_);
  for (int k : wrap_q_) tree_.set(q_block_[k], std::remainder(q_[k], 2.0 * std::numbers::pi));
  tree_.set(v_block_, v_);
  if (plant_.hasSensor()) tree_.set(wrench_block_, truth_);
  if (instruments_) {
    if (plant_.hasSensor()) tree_.set(measured_block_, measurement_.wrench);
    if (instruments_->hasGaugePath()) tree_.set(gauge_block_, measurement_.gauge_voltages);
    tree_.set(encoder_block_, measurement_.joint_positions);
  }
  Data& data = plant_.data();
  Force h;
  Vector3 com;
  double T = 0.0, V = 0.0;
  if (m.hasMimic()) [[unlikely]] {  // each through the model's own coordinates
    h = momentum(m, data, q_, v_, sr_body_);
    com = centerOfMass(m, data, q_, sr_body_);
    T = kineticEnergy(m, data, q_, v_);
    V = potentialEnergy(m, data, q_);
  } else {  // one kinematics pass for all four
    forwardKinematics(m, data, q_, v_);
    h = momentum(m, std::as_const(data), v_, sr_body_);
    com = centerOfMass(m, std::as_const(data), sr_body_);
    T = kineticEnergy(m, std::as_const(data), v_);
    V = potentialEnergy(m, std::as_const(data), q_);
  }
  tree_.set(p_block_, h.linear);
  tree_.set(h_block_, h.angular);
  tree_.set(com_block_, com);
  tree_.set(com_velocity_block_, Vector3(h.linear / sr_mass_));  // IV.1: p = m ṙ_cm
  tree_.set(kinetic_, T);
  tree_.set(potential_, V);
  tree_.set(total_, T + V);
}

void Simulation::publishInputs() {
  tree_.set(u_block_, u_);
  plant_.driveForces(v_, tau_);  // the drives' currents at this state and input
  for (int k = 0; k < plant_.ndrives(); ++k) tree_.set(current_block_[k], plant_.driveOutputs()[k].current);
  for (int c = 0; c < controllers_.size(); ++c)
    tree_.set(controller_blocks_[c], controllers_[c].signalValues());
}

void Simulation::addHook(std::unique_ptr<RunHook> hook) { hooks_.push_back(std::move(hook)); }

void Simulation::stopHooks(const std::string& reason) noexcept {
  for (const auto& hook : hooks_) {
    try {
      hook->stop(reason);
      // The run already failed: its own error is the one to report.
      // NOLINTNEXTLINE(bugprone-empty-catch)
    } catch (...) {
    }
  }
}

namespace {

// A controller's or a hook's exception as the run's: the time it was raised at, its own message.
template <class F>
void guardedCall(double t, F&& f) {
  try {
    f();
  } catch (const SimulationError&) {
    throw;
  } catch (const std::exception& e) {
    throw CallbackError(e.what(), t);
  }
}

}  // namespace

void Simulation::start() {
  for (const auto& hook : hooks_) guardedCall(0.0, [&] { hook->start(tree_); });
}

const Measurement& Simulation::sense(double t) {
  const std::span<double> in = inputs();
  for (std::size_t k = 0; k < spec_.inputs.size(); ++k) in[k] = spec_.inputs[k].excitation.at(t);
  try {
    measure(t);
  } catch (const InstrumentRangeError& e) {  // finite, but past what an instrument can read
    throw SimulationError(
        "at t = " + std::to_string(t) + " s: /q/" + e.joint() + " ran away (" + e.what() + ")", t);
  }
  publishState(t);
  for (const auto& hook : hooks_) guardedCall(t, [&] { hook->beforeControl(t, tree_, in); });
  return measurement_;
}

int Simulation::actuate(double t) {
  const std::span<double> in = inputs();
  commanded_ = u_;
  for (std::size_t k = 0; k < spec_.inputs.size(); ++k)
    in[k] = std::clamp(in[k], spec_.inputs[k].min, spec_.inputs[k].max);
  plant_.setInput(u_);
  publishInputs();
  for (const auto& hook : hooks_) guardedCall(t, [&] { hook->afterTick(t, tree_); });
  for (int k = 0; k < tree_.size(); ++k)
    if (!std::isfinite(tree_.value({k})))
      throw SimulationError("at t = " + std::to_string(t) + " s: " + tree_.path({k}) + " is not finite", t);
  if (std::abs(tree_.value(total_)) > spec_.simulation.max_energy)
    throw SimulationError("at t = " + std::to_string(t) + " s: /energy/total = " +
                              std::to_string(tree_.value(total_)) + " J is past simulation.max_energy",
                          t);
  return limits_->check(t, q_, v_, commanded_);
}

void Simulation::advance(double t) {
  try {
    integrator_->advance(plant_, t, t + spec_.simulation.control_period, q_, v_);
  } catch (const IntegrationError& e) {
    throw SimulationError("at t = " + std::to_string(e.time()) + " s: " + coordinateSignal(e.coordinate()) +
                              " is not finite (" + e.what() + ")",
                          e.time());
  }
}

void Simulation::finish(const std::string& reason) {
  for (const auto& hook : hooks_) guardedCall(tree_.value(time_), [&] { hook->stop(reason); });
}

RunSummary Simulation::run(const std::function<void(double)>& progress) {
  const double h = spec_.simulation.control_period;
  const long ticks = std::lround(spec_.simulation.duration / h);
  const auto start_time = std::chrono::steady_clock::now();
  RunSummary summary;
  double t = 0.0;
  long n = 0;
  bool stopping = false;  // the hooks' stop() is under way
  try {
    start();
    for (;; ++n) {
      t = static_cast<double>(n) * h;  // counted, not summed
      sense(t);
      // The controllers read the sample and command their inputs; actuate() saturates.
      guardedCall(t, [&] { controllers_.update(measurement_, inputs()); });
      const int crossed = actuate(t);
      const bool stop_here = crossed > 0 && spec_.simulation.on_limit == SimulationSpec::OnLimit::Stop;
      // The tick that crossed is logged even between log times: the log ends where the error says.
      if (log_ && !log_->sample(t) && stop_here) log_->log(t);
      if (stop_here)
        throw LimitError(limits_->events()[limits_->events().size() - static_cast<std::size_t>(crossed)]);
      if (progress) progress(t);
      for (const auto& hook : hooks_)
        if (!summary.stop_reason) summary.stop_reason = hook->stopRequested();
      if (n == ticks || summary.stop_reason) break;
      advance(t);
    }
    // A hook's last word is part of the run: an error in it leaves the log partial.
    stopping = true;
    finish(summary.stop_reason ? *summary.stop_reason : "completed");
  } catch (const std::exception& e) {
    if (!stopping) stopHooks(e.what());
    throw;
  }
  if (log_) {
    summary.log_rows = log_->rows();
    log_->close();
  }
  summary.simulated = t;
  summary.ticks = n;
  summary.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  summary.integrator = integrator_->stats();
  summary.limit_events = limits_->events();
  return summary;
}

}  // namespace freefloat
