#include "freefloat/station/station.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freefloat::station {

const char* toString(OperatorCommand command) {
  switch (command) {
    case OperatorCommand::kArm:
      return "arm";
    case OperatorCommand::kDisarm:
      return "disarm";
    case OperatorCommand::kStart:
      return "start";
    case OperatorCommand::kStop:
      return "stop";
    case OperatorCommand::kEStop:
      return "estop";
    case OperatorCommand::kReset:
      return "reset";
    case OperatorCommand::kFinalize:
      return "finalize";
    case OperatorCommand::kTare:
      return "tare";
    case OperatorCommand::kServoJoints:
      return "servo_joints";
    case OperatorCommand::kServoSequence:
      return "servo_sequence";
    case OperatorCommand::kMove:
      return "move";
    case OperatorCommand::kJog:
      return "jog";
    case OperatorCommand::kHome:
      return "home";
    case OperatorCommand::kSpeed:
      return "speed";
  }
  return "?";
}

namespace {

constexpr int kSnapshotTicks = 10;  // the console redraws at 20 Hz: every 10 ms is plenty
constexpr double kNeverAge = 1e9;   // s: what /station/device/NAME/age reads before the first data

}  // namespace

Station::Station(StationSetup setup)
    : setup_(std::move(setup)),
      controllers_(setup_.context.inputs),
      clock_(setup_.context.period, setup_.paced) {
  const ControlContext& c = setup_.context;
  const auto nu = static_cast<int>(c.inputs.size());
  const auto nenc = static_cast<int>(c.encoders.size());
  if (setup_.sim) {
    tree_ = &setup_.sim->simulation().properties();
  } else {
    own_tree_ = std::make_unique<PropertyTree>();
    tree_ = own_tree_.get();
    time_p_ = tree_->add("/time", "s", "the tick's time");
    if (setup_.sensor)
      measured_block_ = tree_->addVector("/ft/measured", {"fx", "fy", "fz", "tx", "ty", "tz"},
                                         {"N", "N", "N", "N m", "N m", "N m"});
    encoder_block_ = tree_->addVector("/encoder", c.encoders, "");
    std::vector<std::string> inputs;
    inputs.reserve(c.inputs.size());
    for (const std::string& in : c.inputs)
      inputs.push_back(in.substr(0, 2) == "V:" ? "voltage/" + in.substr(2) : "thrust/" + in);
    u_block_ = tree_->addVector("/u", inputs, "");
  }
  for (auto& controller : setup_.controllers) {
    const std::vector<ControllerSignal> signals = controller->signals();
    controllers_.add(std::move(controller));
    controller_blocks_.push_back({tree_->size(), static_cast<int>(signals.size())});
    for (const ControllerSignal& s : signals) tree_->add("/controller/" + s.name, s.unit);
  }
  setup_.controllers.clear();

  // Every encoder of the context on exactly one device, every input on exactly one actuator.
  std::vector<int> encoder_owner(nenc, -1), input_owner(nu, -1);
  for (std::size_t d = 0; d < setup_.encoders.size(); ++d) {
    std::vector<int>& index = encoder_index_.emplace_back();
    for (const std::string& joint : setup_.encoders[d]->joints()) {
      const int k = c.encoder(joint);
      if (encoder_owner[k] >= 0)
        throw std::invalid_argument("station: two devices read the encoder of " + joint + " (" +
                                    setup_.encoders[encoder_owner[k]]->name() + ", " +
                                    setup_.encoders[d]->name() + ")");
      encoder_owner[k] = static_cast<int>(d);
      index.push_back(k);
    }
  }
  std::vector<bool> servo_input(nu, false);
  for (std::size_t d = 0; d < setup_.servos.size(); ++d) {
    std::vector<int>& index = servo_index_.emplace_back();
    servo_first_.push_back(goals_.size());
    for (const std::string& joint : setup_.servos[d]->joints()) {
      const int k = c.encoder(joint);
      if (encoder_owner[k] >= 0)
        throw std::invalid_argument("station: the encoder of " + joint + " is read by two devices (" +
                                    setup_.servos[d]->name() + " and another)");
      encoder_owner[k] = static_cast<int>(setup_.encoders.size() + d);
      index.push_back(k);
      goals_.push_back(0.0);
      // Its servo's own position loop drives the joint: the station does not command V:<joint>.
      const auto in = std::find(c.inputs.begin(), c.inputs.end(), "V:" + joint);
      if (in != c.inputs.end()) servo_input[in - c.inputs.begin()] = true;
    }
  }
  present_.assign(goals_.size(), 0.0);
  for (int k = 0; k < nenc; ++k)
    if (encoder_owner[k] < 0)
      throw std::invalid_argument("station: no device reads the encoder of " + c.encoders[k]);
  for (const ServoWaypoint& w : setup_.servo_motion)
    if (w.q.size() != goals_.size())
      throw std::invalid_argument("station: a servo waypoint of " + std::to_string(w.q.size()) +
                                  " joints for " + std::to_string(goals_.size()) + " servo joints");
  for (std::size_t d = 0; d < setup_.actuators.size(); ++d) {
    std::vector<int>& index = actuator_index_.emplace_back();
    for (const std::string& in : setup_.actuators[d]->inputs()) {
      const int k = c.input(in);
      if (servo_input[k])
        throw std::invalid_argument("station: input " + in + " is its servo's, not " +
                                    setup_.actuators[d]->name() + "'s");
      if (input_owner[k] >= 0)
        throw std::invalid_argument("station: two devices command input " + in + " (" +
                                    setup_.actuators[input_owner[k]]->name() + ", " +
                                    setup_.actuators[d]->name() + ")");
      input_owner[k] = static_cast<int>(d);
      index.push_back(k);
    }
  }
  for (int k = 0; k < nu; ++k)
    if (input_owner[k] < 0 && !servo_input[k])
      throw std::invalid_argument("station: no device commands input " + c.inputs[k]);
  for (int k = 0; k < nu; ++k)
    if (servo_input[k] && controllers_.commands(k))
      throw std::invalid_argument("station: a controller commands " + c.inputs[k] +
                                  ", which its servo drives");
  for (const ManualAxis& a : setup_.manual) {
    const int input = c.input("V:" + a.joint);
    if (input_owner[input] < 0)
      throw std::invalid_argument("station: manual axis " + a.joint + " has no drive (input V:" + a.joint +
                                  ")");
    manual_.push_back(
        {.encoder = c.encoder(a.joint), .input = input, .speed = a.speed, .loop = {.kp = a.kp, .kd = a.kd}});
  }

  if (setup_.sensor) devices_.push_back(setup_.sensor.get());
  for (const auto& e : setup_.encoders) devices_.push_back(e.get());
  for (const auto& a : setup_.actuators) devices_.push_back(a.get());
  for (const auto& sv : setup_.servos) devices_.push_back(sv.get());
  std::map<std::string, WatchdogConfig> unused = setup_.watchdogs;
  for (Device* d : devices_) {
    std::optional<Watchdog>& w = watchdogs_.emplace_back();
    if (const auto it = setup_.watchdogs.find(d->name()); it != setup_.watchdogs.end()) {
      w.emplace(d->name(), it->second, c.period);
      unused.erase(d->name());
    }
    health_blocks_.push_back(
        tree_->addVector("/station/device/" + d->name(), {"age", "errors", "status"}, {"s", "", ""}));
  }
  if (!unused.empty())
    throw std::invalid_argument("station: a watchdog for '" + unused.begin()->first +
                                "', which is no device");
  limits_.emplace(setup_.limits, c);
  state_p_ = tree_->add("/station/state", "",
                        "0 configured, 1 armed, 2 running, 3 manual, 4 safe-stopped, 5 finalized");
  tick_p_ = tree_->add("/station/tick", "", "the loop's tick count");
  fault_p_ = tree_->add("/station/fault", "", "0 none; else 1 + the FaultKind of the active fault");
  lateness_p_ = tree_->add("/station/lateness", "s", "how late this tick woke");

  measurement_.joint_positions = VectorX::Zero(nenc);
  u_.assign(nu, 0.0);
  commanded_.assign(nu, 0.0);
  std::size_t widest = 6;
  for (const auto& e : setup_.encoders) widest = std::max(widest, e->joints().size());
  for (const auto& a : setup_.actuators) widest = std::max(widest, a->inputs().size());
  for (const auto& sv : setup_.servos) widest = std::max(widest, sv->joints().size());
  scratch_.assign(widest, 0.0);
  pending_.reserve(64);
  taken_.reserve(64);
  if (std::isfinite(setup_.duration)) end_tick_ = std::lround(setup_.duration / c.period);

  status_.devices.reserve(devices_.size());
  for (Device* d : devices_) status_.devices.push_back({d->name(), d->health()});
  status_.values.assign(tree_->values().begin(), tree_->values().end());
  if (!setup_.log.file.empty()) {
    const std::vector<std::string> all{"/**"};
    log_.emplace(*tree_, setup_.log.file, setup_.log.signals.empty() ? all : setup_.log.signals,
                 RecordLogOptions{.capacity = setup_.log.capacity,
                                  .partial_until_close = setup_.log.partial_until_close});
  }
}

Station::~Station() {
  if (thread_.joinable()) {
    post(OperatorCommand::kEStop);
    post(OperatorCommand::kFinalize);
    thread_.join();
  }
}

void Station::post(OperatorRequest request) {
  const std::lock_guard lock(command_mutex_);
  pending_.push_back(std::move(request));
}

void Station::refuse(std::string why) {
  refusal_ = std::move(why);
  ++refusals_;
  text_changed_ = true;
}

void Station::transition(Transition t, std::optional<Fault> fault) {
  const StationState from = state_.load();
  const std::optional<StationState> to = next(from, t);
  if (!to) {
    refuse(std::string("cannot ") + toString(t) + " when " + toString(from));
    return;
  }
  if (t == Transition::kArm)  // a watched device that never delivered would fault at once
    for (std::size_t d = 0; d < devices_.size(); ++d)
      if (watchdogs_[d] && !std::isfinite(devices_[d]->health().age))
        return refuse("cannot arm: " + devices_[d]->name() + " has delivered no data yet");
  if (t == Transition::kStart) {
    controllers_.reset();
    limits_->reset();
  }
  if (t == Transition::kManual)  // every manual axis holds where it is until told otherwise
    for (ManualState& m : manual_) {
      m.reference = m.goal = measurement_.joint_positions[m.encoder];
      m.loop.started = false;
    }
  if (t == Transition::kReset) {
    for (auto& w : watchdogs_)
      if (w) w->reset();
    limits_->reset();
    active_fault_.reset();
  }
  if (fault) {
    faults_.push_back(*fault);
    active_fault_ = std::move(fault);
  }
  text_changed_ = true;
  state_.store(*to);
}

void Station::apply(const OperatorRequest& request) {
  const StationState state = state_.load();
  // The manual axis a request names, or nullptr (refused, saying which axes there are).
  const auto axis = [&]() -> ManualState* {
    for (std::size_t k = 0; k < manual_.size(); ++k)
      if (setup_.manual[k].joint == request.axis) return &manual_[k];
    std::string list;
    for (const ManualAxis& a : setup_.manual) list += (list.empty() ? "" : ", ") + a.joint;
    refuse("no manual axis '" + request.axis + "' (the station's: " + (list.empty() ? "none" : list) + ")");
    return nullptr;
  };
  const auto value = [&]() -> std::optional<double> {
    if (request.values.size() == 1 && std::isfinite(request.values[0])) return request.values[0];
    refuse(std::string(toString(request.command)) + " takes one number");
    return std::nullopt;
  };
  // A move, a jog or home from armed enters manual first; running must stop first.
  const auto manual = [&] {
    if (state == StationState::kArmed) transition(Transition::kManual);
    if (state_.load() == StationState::kManual) return true;
    refuse(std::string("cannot ") + toString(request.command) + " when " + toString(state_.load()));
    return false;
  };
  switch (request.command) {
    case OperatorCommand::kArm:
      return transition(Transition::kArm);
    case OperatorCommand::kDisarm:
      return transition(Transition::kDisarm);
    case OperatorCommand::kStart:
      return transition(Transition::kStart);
    case OperatorCommand::kStop:
      return transition(Transition::kStop);
    case OperatorCommand::kEStop:
      if (state != StationState::kArmed && state != StationState::kRunning && state != StationState::kManual)
        return refuse(std::string("e-stop: already safe (") + toString(state) + ")");
      return transition(Transition::kFault, Fault{.kind = FaultKind::kOperatorStop,
                                                  .message = "operator stop",
                                                  .tick = tick_,
                                                  .t = static_cast<double>(tick_) * setup_.context.period});
    case OperatorCommand::kReset:
      // Devices clear what they latched (a servo reboots); the station re-arms at the first tick
      // every device reports healthy again.
      if (state != StationState::kSafeStopped) return transition(Transition::kReset);  // refused, said why
      for (Device* d : devices_) d->reset();
      reset_pending_ = true;
      return;
    case OperatorCommand::kFinalize:
      // Quitting a running (or moving) station stops it first, in the same tick.
      if (state == StationState::kRunning || state == StationState::kManual) transition(Transition::kStop);
      return transition(Transition::kFinalize);
    case OperatorCommand::kTare:
      if (setup_.sensor) setup_.sensor->tare();
      return;
    case OperatorCommand::kServoJoints:
      if (goals_.empty()) return refuse("the station has no servos");
      if (state != StationState::kRunning && state != StationState::kManual)
        return refuse(std::string("servo joints when ") + toString(state) + ": start or move first");
      if (request.values.size() != goals_.size() || !std::all_of(request.values.begin(), request.values.end(),
                                                                 [](double x) { return std::isfinite(x); }))
        return refuse("servo joints takes " + std::to_string(goals_.size()) + " numbers (rad)");
      std::copy(request.values.begin(), request.values.end(), goals_.begin());
      sequence_start_ = -1;
      return;
    case OperatorCommand::kServoSequence:
      if (setup_.servo_motion.empty()) return refuse("the station file has no servo_motion");
      if (state != StationState::kRunning)
        return refuse(std::string("the servo sequence when ") + toString(state));
      sequence_start_ = tick_;
      return;
    case OperatorCommand::kMove:
    case OperatorCommand::kJog: {
      ManualState* m = axis();
      const std::optional<double> x = value();
      if (m == nullptr || !x || !manual()) return;
      m->goal = request.command == OperatorCommand::kMove ? *x : m->goal + *x;
      return;
    }
    case OperatorCommand::kHome:
      if (manual_.empty()) return refuse("the station file has no manual axes");
      if (!manual()) return;
      for (std::size_t k = 0; k < manual_.size(); ++k) manual_[k].goal = setup_.manual[k].home;
      return;
    case OperatorCommand::kSpeed: {
      ManualState* m = axis();
      const std::optional<double> x = value();
      if (m == nullptr || !x) return;
      if (!(*x > 0)) return refuse("a speed must be positive");
      m->speed = *x;
      return;
    }
  }
}

void Station::applyCommands() {
  {
    const std::unique_lock lock(command_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // the console is posting: next tick
    std::swap(pending_, taken_);
  }
  for (const OperatorRequest& request : taken_) apply(request);
  taken_.clear();
}

std::optional<Fault> Station::checkDevices(long n, double t) {
  for (std::size_t d = 0; d < devices_.size(); ++d) {
    if (!watchdogs_[d]) continue;
    std::span<const double> values;
    if (devices_[d] == setup_.sensor.get()) values = {measurement_.wrench.data(), 6};
    if (auto f = watchdogs_[d]->check(devices_[d]->health(), values, n, t)) {
      if (const std::string why = devices_[d]->statusText();
          f->kind == FaultKind::kDeviceStatus && !why.empty())
        f->message += " (" + why + ")";
      return f;
    }
  }
  // The encoders' and servos' values: each device's channels in the measurement.
  for (std::size_t e = 0; e < setup_.encoders.size() + setup_.servos.size(); ++e) {
    const bool servo = e >= setup_.encoders.size();
    const Device& device =
        servo ? static_cast<const Device&>(*setup_.servos[e - setup_.encoders.size()]) : *setup_.encoders[e];
    for (int k : servo ? servo_index_[e - setup_.encoders.size()] : encoder_index_[e])
      if (!std::isfinite(measurement_.joint_positions[k]))
        return Fault{.kind = FaultKind::kNotFinite,
                     .device = device.name(),
                     .message = device.name() + ": " + setup_.context.encoders[k] + " reads not a number",
                     .tick = n,
                     .t = t};
  }
  return std::nullopt;
}

void Station::begin() {
  started_ = true;
  try {
    for (Device* d : devices_) d->start();
    if (setup_.sim) setup_.sim->simulation().start();
  } catch (const std::exception& e) {  // a device that does not answer: nothing may run
    error_ = e.what();
    safeStop();
    state_.store(StationState::kFinalized);
    return;
  }
  autostart_pending_ = setup_.autostart;
}

void Station::tick() {
  applyCommands();
  const long n = tick_;
  const double t = static_cast<double>(n) * setup_.context.period;  // counted, not summed
  t_ = t;
  const StationState before = state_.load();
  if (setup_.sim) setup_.sim->begin(t);

  // Read.
  measurement_.t = t;
  if (setup_.sensor) setup_.sensor->read(measurement_.wrench);
  for (std::size_t e = 0; e < setup_.encoders.size(); ++e) {
    const std::span<double> values(scratch_.data(), encoder_index_[e].size());
    setup_.encoders[e]->read(values);
    for (std::size_t k = 0; k < values.size(); ++k)
      measurement_.joint_positions[encoder_index_[e][k]] = values[k];
  }
  readServos();
  // An unattended run arms and starts at the first tick every watched device has delivered
  // (the sim backend's: tick 0, as `freefloat run` starts).
  if (autostart_pending_ && std::none_of(devices_.begin(), devices_.end(),
                                         [&](const Device* d) { return !std::isfinite(d->health().age); })) {
    autostart_pending_ = false;
    transition(Transition::kArm);
    transition(Transition::kStart);
  }
  if (reset_pending_ && state_.load() == StationState::kSafeStopped &&
      std::all_of(devices_.begin(), devices_.end(),
                  [](const Device* d) { return d->health().status == 0; })) {
    reset_pending_ = false;
    transition(Transition::kReset);
  }
  const StationState state = state_.load();
  const bool watching =
      state == StationState::kArmed || state == StationState::kRunning || state == StationState::kManual;
  std::optional<Fault> fault = watching ? checkDevices(n, t) : std::nullopt;

  // Running: the controllers over what the inputs get otherwise. Manual: the manual axes' PDs,
  // every other input at zero. Then the loop's saturation and the limits.
  for (std::size_t a = 0; a < setup_.actuators.size(); ++a) {
    const std::span<double> values(scratch_.data(), actuator_index_[a].size());
    setup_.actuators[a]->uncommanded(values);
    for (std::size_t k = 0; k < values.size(); ++k) u_[actuator_index_[a][k]] = values[k];
  }
  if (state == StationState::kRunning && !fault) {
    try {
      controllers_.update(measurement_, u_);
    } catch (const std::exception& e) {
      fault = Fault{.kind = FaultKind::kControllerError, .message = e.what(), .tick = n, .t = t};
    }
  }
  if (state == StationState::kManual) manualCommands();
  commanded_ = u_;
  const ControlContext& c = setup_.context;
  for (std::size_t k = 0; k < u_.size(); ++k) {
    if (!fault && watching && !std::isfinite(u_[k]))
      fault = Fault{.kind = FaultKind::kNotFinite,
                    .device = c.inputs[k],
                    .message = "the command of " + c.inputs[k] + " is not a number",
                    .tick = n,
                    .t = t};
    u_[k] = std::clamp(u_[k], c.input_min[k], c.input_max[k]);
  }
  if (!fault && watching)
    fault = limits_->check(
        {measurement_.joint_positions.data(), static_cast<std::size_t>(measurement_.joint_positions.size())},
        commanded_, measurement_.wrench, n, t);
  if (!fault && watching && log_ && log_->failed())
    fault = Fault{.kind = FaultKind::kLoggerFailed,
                  .device = "log",
                  .message = "the log writer failed: " + log_->error(),
                  .tick = n,
                  .t = t};
  if (fault) transition(Transition::kFault, std::move(fault));

  // Write: the commands when running or moving, else the safe state, in this same tick. The
  // servos follow their goals when running (or moving the platform), else they hold.
  const StationState now = state_.load();
  if (now == StationState::kRunning || now == StationState::kManual) {
    for (std::size_t a = 0; a < setup_.actuators.size(); ++a) {
      const std::span<double> values(scratch_.data(), actuator_index_[a].size());
      for (std::size_t k = 0; k < values.size(); ++k) values[k] = u_[actuator_index_[a][k]];
      setup_.actuators[a]->write(values);
    }
    servoGoals();
    for (std::size_t s = 0; s < setup_.servos.size(); ++s)
      setup_.servos[s]->write(
          std::span<const double>(goals_).subspan(servo_first_[s], servo_index_[s].size()));
  } else {
    safeStop();
  }
  publish();
  if (setup_.sim) {
    const int crossed = setup_.sim->end(t);
    // The plant's own limit (an end stop, the sensor's overload) under on_limit: stop: the
    // commands of this tick are out; the safe stop is the next tick's.
    if (crossed > 0 && setup_.sim->simulation().spec().simulation.on_limit == SimulationSpec::OnLimit::Stop) {
      const LimitEvent& e = setup_.sim->simulation().limitEvents().back();
      transition(
          Transition::kFault,
          Fault{
              .kind = FaultKind::kPlantError, .device = e.signal, .message = e.message(), .tick = n, .t = t});
    }
  }
  if (log_) log_->push(t);
  if (n % kSnapshotTicks == 0 || state_.load() != before || text_changed_) snapshot();
  if (n == end_tick_) apply({.command = OperatorCommand::kFinalize});
  if (setup_.sim && state_.load() != StationState::kFinalized) setup_.sim->advance(t);
  ++tick_;
}

void Station::readServos() {
  for (std::size_t s = 0; s < setup_.servos.size(); ++s) {
    const std::span<double> values =
        std::span<double>(present_).subspan(servo_first_[s], servo_index_[s].size());
    setup_.servos[s]->read(values);
    for (std::size_t k = 0; k < values.size(); ++k)
      measurement_.joint_positions[servo_index_[s][k]] = values[k];
  }
}

void Station::servoGoals() {
  if (sequence_start_ < 0) return;
  // The sequence's goals at this tick: linear between the waypoints around it, the last after.
  const std::vector<ServoWaypoint>& w = setup_.servo_motion;
  const double at = static_cast<double>(tick_ - sequence_start_) * setup_.context.period;
  std::size_t k = 0;
  while (k + 1 < w.size() && w[k + 1].t <= at) ++k;
  if (k + 1 == w.size() || at <= w[k].t) {
    std::copy(w[k].q.begin(), w[k].q.end(), goals_.begin());
    return;
  }
  const double f = (at - w[k].t) / (w[k + 1].t - w[k].t);
  for (std::size_t j = 0; j < goals_.size(); ++j) goals_[j] = w[k].q[j] + f * (w[k + 1].q[j] - w[k].q[j]);
}

void Station::manualCommands() {
  std::fill(u_.begin(), u_.end(), 0.0);
  const double h = setup_.context.period;
  for (ManualState& m : manual_) {
    // The reference walks to the goal at the axis's speed: a move is a ramp, never a step.
    const double step = m.speed * h;
    m.reference += std::clamp(m.goal - m.reference, -step, step);
    u_[m.input] = m.loop.voltage(m.reference, measurement_.joint_positions[m.encoder], h);
  }
}

void Station::safeStop() {
  for (const auto& a : setup_.actuators) a->safeStop();
  for (const auto& sv : setup_.servos) sv->hold();
  std::copy(present_.begin(), present_.end(), goals_.begin());  // a restart begins where they are
  sequence_start_ = -1;
  std::fill(u_.begin(), u_.end(), 0.0);
}

void Station::publish() {
  PropertyTree& tree = *tree_;
  if (own_tree_) {
    tree.set(time_p_, t_);
    if (setup_.sensor) tree.set(measured_block_, measurement_.wrench);
    tree.set(encoder_block_, measurement_.joint_positions);
    tree.set(u_block_, u_);
  }
  for (int k = 0; k < controllers_.size(); ++k)
    tree.set(controller_blocks_[k], controllers_[k].signalValues());
  for (std::size_t d = 0; d < devices_.size(); ++d) {
    const DeviceHealth& h = devices_[d]->health();
    // Capped: "never delivered" (infinity) is past any timeout, and every logged value is finite.
    tree.set(health_blocks_[d][0], std::min(h.age, kNeverAge));
    tree.set(health_blocks_[d][1], static_cast<double>(h.errors));
    tree.set(health_blocks_[d][2], static_cast<double>(h.status));
  }
  tree.set(state_p_, static_cast<double>(state_.load()));
  tree.set(tick_p_, static_cast<double>(tick_));
  tree.set(fault_p_, active_fault_ ? 1.0 + static_cast<double>(active_fault_->kind) : 0.0);
}

void Station::snapshot() {
  const std::unique_lock lock(status_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // the console is copying: the next snapshot
  status_.state = state_.load();
  status_.tick = tick_;
  status_.t = t_;
  if (text_changed_) {  // texts are copied when they change, not every snapshot
    status_.fault = active_fault_;
    status_.refusal = refusal_;
    status_.refusals = refusals_;
    text_changed_ = false;
  }
  for (std::size_t d = 0; d < devices_.size(); ++d) status_.devices[d].health = devices_[d]->health();
  std::copy(tree_->values().begin(), tree_->values().end(), status_.values.begin());
  status_.lateness = clock_.stats();
  if (log_) {
    status_.logged = log_->written();
    status_.log_lost = log_->dropped() + log_->unwritten();
  }
}

StationStatus Station::status() const {
  const std::lock_guard lock(status_mutex_);
  return status_;
}

void Station::step(long ticks) {
  if (!started_) begin();
  for (long k = 0; k < ticks && state_.load() != StationState::kFinalized; ++k) {
    try {
      tick();
    } catch (const std::exception& e) {  // the simulated plant diverged: nothing to drive any more
      error_ = e.what();
      safeStop();
      if (log_) log_->push(t_);
      state_.store(StationState::kFinalized);
    }
  }
}

void Station::launch() {
  thread_ = std::thread([this] {
    if (setup_.realtime) realtime_ = enterRealtime(setup_.priority);
    begin();
    clock_.start();
    while (state_.load() != StationState::kFinalized) {
      const double late = clock_.wait(tick_);
      tree_->set(lateness_p_, late);
      step(1);
    }
  });
}

StationSummary Station::join() {
  if (thread_.joinable()) thread_.join();
  return finish();
}

StationSummary Station::run() {
  launch();
  return join();
}

StationSummary Station::finish() {
  if (state_.load() == StationState::kRunning) transition(Transition::kStop);
  if (state_.load() != StationState::kFinalized) transition(Transition::kFinalize);
  state_.store(StationState::kFinalized);
  for (Device* d : devices_) d->stop();
  const bool clean = faults_.empty() && !error_;
  if (setup_.sim) {
    try {
      setup_.sim->simulation().finish(clean ? "completed" : (error_ ? *error_ : faults_.front().message));
    } catch (const std::exception& e) {
      if (!error_) error_ = e.what();
    }
  }
  StationSummary s;
  s.ticks = tick_;
  s.t = t_;
  s.state = state_.load();
  s.faults = faults_;
  s.lateness = clock_.stats();
  s.realtime = realtime_;
  if (log_) s.log = log_->close(clean);
  if (setup_.sim) s.plant_limits = setup_.sim->simulation().limitEvents();
  s.error = error_;
  snapshot();
  return s;
}

}  // namespace freefloat::station
