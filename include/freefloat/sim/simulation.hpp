#pragma once
// The run loop: the plant integrated between control ticks (zero-order hold), its inputs
// from their excitation through their saturation, every signal published to the property
// tree at every tick, the chosen ones logged. A run that diverges stops with the time and
// the first bad signal, keeping its log up to there.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

#include "freefloat/control/controller.hpp"
#include "freefloat/control/controller_set.hpp"
#include "freefloat/plant/instruments.hpp"
#include "freefloat/plant/plant.hpp"
#include "freefloat/sim/csv_logger.hpp"
#include "freefloat/sim/limit_monitor.hpp"
#include "freefloat/sim/property_tree.hpp"
#include "freefloat/sim/run_hook.hpp"
#include "freefloat/sim/run_spec.hpp"

namespace freefloat {

/// A run that diverged: a non-finite signal, or energy past simulation.max_energy.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  [[nodiscard]] double time() const { return time_; }

 private:
  double time_;
};

/// A run stopped at a limit event (simulation.on_limit: stop): valid numbers, but not an
/// emulation any more. event() says which limit.
class LimitError : public SimulationError {
 public:
  explicit LimitError(LimitEvent event)
      : SimulationError(event.message() + " (simulation.on_limit: stop)", event.time),
        event_(std::move(event)) {}
  [[nodiscard]] const LimitEvent& event() const { return event_; }

 private:
  LimitEvent event_;
};

/// A run stopped by an exception from code it calls each tick, a controller's or a hook's (a
/// Lua script's "FILE.lua:LINE: message"); the tick it was raised in is not logged.
class CallbackError : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

/// What a finished run reports.
struct RunSummary {
  double simulated = 0.0;  ///< s
  double wall = 0.0;       ///< s
  long ticks = 0;
  IntegratorStats integrator;
  long log_rows = 0;
  /// Limits crossed (simulation.on_limit: warn), in the order first crossed.
  std::vector<LimitEvent> limit_events;
  /// Set when a hook ended the run before its duration (RunHook::stopRequested).
  std::optional<std::string> stop_reason;
};

/// What a controller of a run of `spec` is built against: the control period, the inputs with
/// their saturation, the encoders of `instruments` (none without them).
ControlContext controlContext(const RunSpec& spec, const InstrumentsDescription* instruments);

class Simulation {
 public:
  /// Builds the plant, its integrator and its property tree (docs/properties.md lists the
  /// paths). Throws PlantError or std::invalid_argument for a spec that does not fit.
  Simulation(PlantDescription plant, RunSpec spec, std::optional<InstrumentsDescription> instruments = {});

  [[nodiscard]] PropertyTree& properties() { return tree_; }
  [[nodiscard]] const Plant& plant() const { return plant_; }
  [[nodiscard]] const RunSpec& spec() const { return spec_; }

  /// What a controller of this run is built against: the control period, the inputs with
  /// their saturation, the encoders of the instruments.
  [[nodiscard]] ControlContext controlContext() const;
  /// Adds a controller, ticked at the control period after the instruments are sampled; its
  /// outputs replace those inputs' excitation, or add to it (Controller::additive). Needs
  /// instruments (what it reads); throws std::invalid_argument without them or when two
  /// controllers that are not additive command one input. Its
  /// signals are published as /controller/NAME; call before openLog.
  void addController(std::unique_ptr<Controller> controller);

  /// Adds a hook, called at every tick in the order added (sim/run_hook.hpp). Properties it
  /// registers in the tree before openLog can be logged.
  void addHook(std::unique_ptr<RunHook> hook);

  /// Starts the log: FILE.partial, renamed to FILE when the run completes. Globs that match
  /// nothing throw LogError before anything is written.
  void openLog(const std::string& file, double period, const std::vector<std::string>& signals);

  /// Runs from t = 0 to the spec's duration. `progress(t)` is called about every control tick
  /// (the caller throttles). Throws SimulationError when the run diverges, after logging the
  /// last good tick, LimitError at a limit event under on_limit: stop, after logging the tick
  /// that crossed, and CallbackError when a controller or a hook throws; the log then stays at FILE.partial.
  /// A hook's stop request ends the run after the tick it was made in, complete.
  RunSummary run(const std::function<void(double)>& progress = {});

  // The run stepped from outside, a tick at a time, instead of by run(): the control station's
  // sim backend, whose own loop keeps the time and ticks its controllers. start() once; then at
  // each t = n·period: sense(t), the caller's commands into inputs(), actuate(t), and advance(t)
  // to the next tick; finish(reason) at the end. run() is made of the same calls, so a station
  // run matches `freefloat run` bit for bit. Nothing is logged: the caller logs.

  /// The hooks' start().
  void start();
  /// Samples the instruments at t under the input held since the last tick and publishes the
  /// state; inputs() then hold the excitation's values of t, after the hooks' beforeControl.
  /// Throws SimulationError for an instrument past its range.
  const Measurement& sense(double t);
  /// This tick's inputs, u order, before saturation: what actuate() holds.
  [[nodiscard]] std::span<double> inputs() { return {u_.data(), static_cast<std::size_t>(u_.size())}; }
  /// The measurement of the last sense().
  [[nodiscard]] const Measurement& measurement() const { return measurement_; }
  /// Saturates and holds inputs(), publishes them, calls the hooks' afterTick and checks the
  /// run: SimulationError for a signal that is not finite or energy past max_energy. Returns
  /// how many limits were crossed at this tick (limitEvents() ends with them).
  int actuate(double t);
  /// Integrates from t to t + period under the held input; SimulationError if it diverges.
  void advance(double t);
  /// The hooks' stop(reason): "completed", or why the run ended.
  void finish(const std::string& reason);
  [[nodiscard]] const std::vector<LimitEvent>& limitEvents() const { return limits_->events(); }
  [[nodiscard]] IntegratorStats integratorStats() const { return integrator_->stats(); }

  /// The current state (after run(): the final one).
  [[nodiscard]] const VectorX& q() const { return q_; }
  [[nodiscard]] const VectorX& v() const { return v_; }

 private:
  PropertyBlock addBlock(const std::string& prefix, const std::vector<std::string>& names,
                         const std::vector<std::string>& units);
  void measure(double t);
  void publishState(double t);
  void publishInputs();
  // Every hook's stop(reason); what they throw is not the run's outcome.
  void stopHooks(const std::string& reason) noexcept;
  [[nodiscard]] std::string coordinateSignal(int index) const;

  Plant plant_;
  RunSpec spec_;
  std::unique_ptr<Integrator> integrator_;
  PropertyTree tree_;
  std::optional<CsvLogger> log_;
  std::optional<Instruments> instruments_;
  ControllerSet controllers_;
  std::vector<PropertyBlock> controller_blocks_;
  std::vector<std::unique_ptr<RunHook>> hooks_;
  std::optional<LimitMonitor> limits_;
  VectorX commanded_;  // the inputs before their saturation, this tick
  Wrench6 truth_ = Wrench6::Zero();
  VectorX qdd_;
  Measurement measurement_;
  PropertyBlock measured_block_, gauge_block_, encoder_block_;
  VectorX q_, v_, u_, tau_;
  std::vector<int> wrap_q_;  // q indices published wrapped
  int sr_body_ = 0;
  Property time_, kinetic_, potential_, total_;
  PropertyBlock q_block_, v_block_, u_block_, current_block_, wrench_block_, p_block_, h_block_;
  PropertyBlock com_block_, com_velocity_block_;
  double sr_mass_ = 0.0;
};

}  // namespace freefloat
