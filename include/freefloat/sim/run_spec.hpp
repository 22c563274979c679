#pragma once
// What a run is, apart from its plant: inputs with saturation and excitation, the initial
// state, timing and integrator, and what to log. Scenario files fill it (io/scenario.hpp).
#include <limits>
#include <string>
#include <vector>

#include "freefloat/integrate/integrator.hpp"

namespace freefloat {

/// An input's excitation: u(t) = offset + amplitude sin(2π f (t − start) + phase) from `start`
/// on and 0 before it (sine), value for t ≥ time else initial (step), or value (constant).
struct Excitation {
  enum class Kind { Constant, Sine, Step };
  Kind kind = Kind::Constant;
  double value = 0.0, amplitude = 0.0, frequency = 0.0, phase = 0.0, offset = 0.0, time = 0.0, initial = 0.0;
  double start = 0.0;  ///< s: a sine's first instant (a lab tares the sensor before the SR moves)
  [[nodiscard]] double at(double t) const;
};

/// One plant input (u order): its saturation and excitation.
struct InputSpec {
  std::string name;  ///< "V:<joint>" or "T<k>"
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  Excitation excitation;
};

struct SimulationSpec {
  double duration = 1.0;         ///< s
  double control_period = 1e-3;  ///< s: inputs held, instruments sampled, properties published
  IntegratorOptions integrator{.kind = IntegratorKind::Rosenbrock2, .step = 1e-3};
  /// J: a run whose total energy leaves [−max_energy, max_energy] stops as diverged.
  double max_energy = std::numeric_limits<double>::infinity();
  /// What a limit event does (sim/limit_monitor.hpp): a joint on its end stop, the sensor
  /// past its overload, an input held at its saturation for saturation_time.
  enum class OnLimit { Stop, Warn };
  OnLimit on_limit = OnLimit::Stop;
  double saturation_time = 0.5;  ///< s
};

struct LogSpec {
  std::string file;                  ///< empty: no log
  double period = 1e-3;              ///< s, a whole multiple of the control period
  std::vector<std::string> signals;  ///< property globs (docs/properties.md); empty: all
};

/// Everything but the plant.
struct RunSpec {
  std::vector<InputSpec> inputs;     ///< one per plant input, in u order
  VectorX q0, v0;                    ///< initial state (empty: neutral, at rest)
  std::vector<std::string> wrapped;  ///< revolute joints published in [−π, π)
  SimulationSpec simulation;
  LogSpec log;
};

}  // namespace freefloat
