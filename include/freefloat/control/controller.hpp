#pragma once
// The Controller interface (layer control, docs/architecture.md). The loop ticks a controller at the
// control rate with what the testbed's hardware gives (plant/instruments.hpp's Measurement:
// the sensor wrench in e, encoder readings) and holds its commands until the next tick
// (zero-order hold); the loop, not the controller, decides timing and applies saturation.
// A controller never sees the true state of the SR.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "freefloat/plant/instruments.hpp"

namespace freefloat {

/// What a controller is built against; names resolve to indices once, at construction.
struct ControlContext {
  double period = 1e-3;                      ///< s, the control tick
  std::vector<std::string> inputs;           ///< the plant's inputs, u order ("V:rp_x", "T1", ...)
  std::vector<double> input_min, input_max;  ///< the loop's saturation of each input
  std::vector<std::string> encoders;         ///< the encoders' joints, in Measurement order

  /// Index of an input or encoder by name; throws std::invalid_argument naming what is missing.
  [[nodiscard]] int input(const std::string& name) const;
  [[nodiscard]] int encoder(const std::string& joint) const;
};

/// A named internal signal of a controller, published as /controller/NAME.
struct ControllerSignal {
  std::string name, unit;
};

class Controller {
 public:
  Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  virtual ~Controller() = default;

  /// The inputs it commands (indices into u), in the order update() writes them.
  [[nodiscard]] virtual std::span<const int> outputs() const = 0;
  /// True: its commands are added to what the inputs get otherwise (their excitation, or the
  /// command of a controller that is not additive), as III.81 augments the SR's own inputs
  /// with gravity torques. The loop ticks additive controllers after the others.
  [[nodiscard]] virtual bool additive() const { return false; }
  /// Internal signals (errors, estimates, integrator states) and their current values.
  [[nodiscard]] virtual std::vector<ControllerSignal> signals() const { return {}; }
  [[nodiscard]] virtual std::span<const double> signalValues() const { return {}; }
  /// Back to the state at t = 0.
  virtual void reset() = 0;
  /// One tick: the measurement taken at m.t in, one command per output out. No allocation.
  virtual void update(const Measurement& m, std::span<double> command) = 0;
};

}  // namespace freefloat
