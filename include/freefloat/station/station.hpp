#pragma once
// The station runtime: a fixed-rate loop on its own thread that reads every device, ticks the
// controllers (the same Controller objects as in simulation), checks the watchdogs and soft
// limits, and writes the actuators; any fault safe-stops it in the same tick. Each tick's
// record goes to the lossless log. The operator (console, signals, a test) posts commands;
// the loop applies them at the start of its next tick.
#include <atomic>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/control/controller_set.hpp"
#include "freefloat/sim/property_tree.hpp"
#include "freefloat/station/devices.hpp"
#include "freefloat/station/lifecycle.hpp"
#include "freefloat/station/loop_timing.hpp"
#include "freefloat/station/position_loop.hpp"
#include "freefloat/station/record_log.hpp"
#include "freefloat/station/safety.hpp"
#include "freefloat/station/sim_testbed.hpp"

namespace freefloat::station {

struct StationLogSpec {
  std::string file;                  ///< empty: no log
  std::vector<std::string> signals;  ///< property globs; empty: all
  std::size_t capacity = 1 << 16;    ///< records the ring holds (65 s at 1 kHz)
  /// FILE.partial until a run that ends without a fault (false: FILE from the start, for a
  /// device such as /dev/full).
  bool partial_until_close = true;
};

/// A goal configuration of the SR's servos (every servo joint, in the order of the station's
/// servo devices), reached at `t` seconds after the sequence starts; between two waypoints the
/// goals move linearly, after the last they stay.
struct ServoWaypoint {
  double t = 0.0;
  std::vector<double> q;
};

/// A platform axis the operator moves by hand (move, jog, home): a PD on its encoder commands
/// its drive's input V:<joint>, toward a reference that moves to the goal at `speed`.
struct ManualAxis {
  std::string joint;
  double kp = 0.0, kd = 0.0;  ///< V/m (V/rad), V s/m (V s/rad)
  double speed = 0.0;         ///< m/s (rad/s): the reference's rate; the speed command changes it
  double home = 0.0;          ///< m (rad): where `home` takes it
};

/// Everything a station is made of: what station_file.hpp reads from STATION.yaml, or a test
/// builds. The station takes ownership.
struct StationSetup {
  std::string name;
  /// The control period, the inputs (u order, their saturation) and the encoders (the
  /// Measurement's order) the controllers are built against.
  ControlContext context;
  std::vector<std::unique_ptr<Controller>> controllers;
  std::unique_ptr<ForceTorqueSensor> sensor;  ///< none: the wrench reads 0
  std::vector<std::unique_ptr<JointEncoders>> encoders;
  /// Every input on exactly one, but a servo joint's V:<joint> (its servo's own loop drives it).
  std::vector<std::unique_ptr<Actuator>> actuators;
  /// The SR's position servos: their joints' encoders, their goals from the station.
  std::vector<std::unique_ptr<PositionServos>> servos;
  /// The SR's motion sequence (the `sequence` command), over every servo joint.
  std::vector<ServoWaypoint> servo_motion;
  std::vector<ManualAxis> manual;
  /// The sim backend, when some device is on it: stepped once per tick.
  std::unique_ptr<SimTestbed> sim;
  std::map<std::string, WatchdogConfig> watchdogs;  ///< by device name
  SoftLimits limits;
  double duration = std::numeric_limits<double>::infinity();  ///< s, then the station finalizes
  bool paced = true;     ///< real time; false: as fast as it goes (tests, replays)
  bool realtime = true;  ///< ask SCHED_FIFO and mlockall
  int priority = 80;
  /// Arm and start (unattended runs) at the first tick every device has delivered data: tick 0
  /// on the sim backend.
  bool autostart = false;
  StationLogSpec log;
};

/// What the operator can ask. The loop applies each at its next tick, through lifecycle.hpp's
/// table; one it refuses is reported (StationStatus::refusal), not applied.
enum class OperatorCommand {
  kArm,
  kDisarm,
  kStart,
  kStop,
  kEStop,
  kReset,
  kFinalize,
  kTare,
  kServoJoints,    ///< values: a goal per servo joint (rad); running or manual
  kServoSequence,  ///< start servo_motion from its first waypoint; running
  kMove,           ///< axis, values[0]: move a manual axis to a position (armed or manual)
  kJog,            ///< axis, values[0]: move it by a step
  kHome,           ///< every manual axis to its home
  kSpeed,          ///< axis, values[0]: the axis's manual speed from now on
};

[[nodiscard]] const char* toString(OperatorCommand command);

struct OperatorRequest {
  OperatorCommand command = OperatorCommand::kEStop;
  std::string axis;            ///< kMove, kJog, kSpeed
  std::vector<double> values;  ///< kServoJoints, kMove, kJog, kSpeed
};

/// A device's health as the console shows it.
struct DeviceStatus {
  std::string name;
  DeviceHealth health;
};

/// A copy of the station's state for another thread (the console), taken every few ticks.
struct StationStatus {
  StationState state = StationState::kConfigured;
  long tick = 0;
  double t = 0.0;
  std::optional<Fault> fault;  ///< the one that safe-stopped it (until reset)
  std::vector<DeviceStatus> devices;
  std::vector<double> values;  ///< the property tree's values (properties().path(k))
  LatenessStats lateness;
  std::uint64_t logged = 0, log_lost = 0;  ///< records written / dropped or unwritten
  std::string refusal;                     ///< the last command the station refused, and why
  std::uint64_t refusals = 0;              ///< refusals so far: a new one shows even with the same text
};

struct StationSummary {
  long ticks = 0;
  double t = 0.0;  ///< s, the last tick's time
  StationState state = StationState::kFinalized;
  std::vector<Fault> faults;  ///< every fault, in order (a reset allows another)
  LatenessStats lateness;
  RealtimeSetup realtime;
  RecordLogStatus log;
  std::vector<LimitEvent> plant_limits;  ///< the simulated plant's own (sim backend)
  std::optional<std::string> error;      ///< the simulated plant diverged: the run ended there
};

class Station {
 public:
  /// Throws std::invalid_argument for an input no actuator commands (or two do), an encoder no
  /// device reads, a watchdog or limit naming nothing; LogError for a log that cannot start.
  explicit Station(StationSetup setup);
  ~Station();
  Station(const Station&) = delete;
  Station& operator=(const Station&) = delete;

  /// The tree of every signal: the simulated plant's when there is one, else the station's own
  /// (/time, /ft/measured, /encoder, /u); /controller and /station in both (docs/station.md).
  [[nodiscard]] const PropertyTree& properties() const { return *tree_; }

  /// From any thread; applied at the start of the next tick.
  void post(OperatorRequest request);
  void post(OperatorCommand command) { post(OperatorRequest{.command = command}); }

  /// Starts the loop on its own thread (paced, SCHED_FIFO where permitted); it runs until
  /// finalized: the duration, a kFinalize, or the simulated plant diverging.
  void launch();
  /// Waits for the loop to finalize, then stops the devices and closes the log.
  StationSummary join();
  /// launch() and join().
  StationSummary run();
  /// The same on the calling thread, unpaced, for at most `ticks` ticks: tests step it.
  void step(long ticks);
  /// Ends a stepped run as run() ends.
  StationSummary finish();

  /// Thread-safe snapshot (updated every few ticks and at every state change).
  [[nodiscard]] StationStatus status() const;
  [[nodiscard]] StationState state() const { return state_.load(); }

 private:
  void tick();
  void begin();
  void applyCommands();
  void apply(const OperatorRequest& request);
  void refuse(std::string why);
  void readServos();
  void servoGoals();
  void manualCommands();
  void transition(Transition t, std::optional<Fault> fault = {});
  void safeStop();
  void publish();
  void snapshot();
  [[nodiscard]] std::optional<Fault> checkDevices(long n, double t);

  StationSetup setup_;
  ControllerSet controllers_;
  std::unique_ptr<PropertyTree> own_tree_;  // hardware-only stations
  PropertyTree* tree_ = nullptr;
  std::optional<RecordLog> log_;
  LoopClock clock_;
  RealtimeSetup realtime_;
  std::atomic<StationState> state_{StationState::kConfigured};
  long tick_ = 0;
  double t_ = 0.0;
  bool started_ = false;
  bool autostart_pending_ = false;  // autostart, until every device has delivered
  bool reset_pending_ = false;      // the operator's reset, until every device is healthy
  long end_tick_ = -1;              // the duration's last tick (-1: none)
  std::optional<std::string> error_;
  std::thread thread_;
  std::vector<Fault> faults_;
  std::optional<Fault> active_fault_;
  std::string refusal_;
  std::uint64_t refusals_ = 0;

  // Operator commands: the loop only try_locks, so a console holding the lock delays a command
  // by a tick but never stalls the loop.
  mutable std::mutex command_mutex_;
  std::vector<OperatorRequest> pending_;
  std::vector<OperatorRequest> taken_;

  mutable std::mutex status_mutex_;
  StationStatus status_;

  // Per tick, preallocated: the measurement, commands, each device's channel indices.
  Measurement measurement_;
  std::vector<double> u_, commanded_, scratch_;
  std::vector<std::vector<int>> encoder_index_, actuator_index_, servo_index_;
  // The servos' goals, every servo joint end to end (servo_first_[s] is servo s's first).
  std::vector<double> goals_, present_;
  std::vector<std::size_t> servo_first_;
  long sequence_start_ = -1;  // the tick the servo sequence started at; -1: none
  // The manual axes: encoder and input indices, the moving reference, the goal, the speed, the
  // position loop that follows the reference.
  struct ManualState {
    int encoder = 0, input = 0;
    double reference = 0.0, goal = 0.0, speed = 0.0;
    PositionLoop loop;
  };
  std::vector<ManualState> manual_;
  std::vector<Device*> devices_;                    // sensor, encoders, actuators: the health panel's order
  std::vector<std::optional<Watchdog>> watchdogs_;  // one per device
  bool text_changed_ = true;  // the active fault or the refusal changed since the last snapshot
  std::optional<LimitGuard> limits_;

  // Published signals.
  Property state_p_, tick_p_, fault_p_, lateness_p_, time_p_, sim_limits_p_;
  PropertyBlock u_block_, measured_block_, encoder_block_;
  std::vector<PropertyBlock> controller_blocks_;
  std::vector<PropertyBlock> health_blocks_;  // per device: age, errors, status
};

}  // namespace freefloat::station
