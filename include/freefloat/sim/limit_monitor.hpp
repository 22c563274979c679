#pragma once
// Limit events: a run that goes where its hardware cannot (a joint on its end stop, the
// sensor past its overload, a drive held at its rail) gives no valid emulation, so the run
// loop watches for them every control tick and stops or warns (simulation.on_limit).
#include <string>
#include <string_view>
#include <vector>

#include "freefloat/plant/plant.hpp"
#include "freefloat/sim/run_spec.hpp"

namespace freefloat {

/// One limit, crossed: when first, by how much at worst, for how long in all.
struct LimitEvent {
  enum class Kind { JointLimit, SensorOverload, DriveSaturation };
  Kind kind = Kind::JointLimit;
  std::string signal;  ///< the property path whose value crossed (/q/j1, /ft/wrench/fx, /u/voltage/j1)
  std::string unit;
  std::string limit_name;  ///< what the limit is ("upper limit", "overload", "maximum")
  double limit = 0.0;      ///< the bound crossed
  double time = 0.0;       ///< s, first tick past it (saturation: the tick it had lasted)
  double since = 0.0;      ///< s, start of that stretch past it (saturation; else = time)
  double value = 0.0;      ///< at that tick
  double worst = 0.0;      ///< the value furthest past the bound, over the run so far
  double seconds = 0.0;    ///< s, time spent past it in all (ticks × control period)

  /// "at t = 1.234 s: /q/j1 = 3.05 rad is past its upper limit 3 rad (joint j1's <limit>)".
  [[nodiscard]] std::string message() const;
  /// The same, with the worst value and the time past the bound over the whole run.
  [[nodiscard]] std::string summary() const;
};

/// "joint_limit", "sensor_overload", "drive_saturation".
std::string_view toString(LimitEvent::Kind kind);

class LimitMonitor {
 public:
  /// Watches the plant's end stops, its sensor joints' efforts (the overload) and the inputs'
  /// saturation bounds; signal names as the run loop publishes them.
  LimitMonitor(const Plant& plant, const RunSpec& spec);

  /// One control tick: the state, and the inputs as commanded before their saturation.
  /// Returns how many limits were crossed for the first time at this tick (events().back()
  /// is the last of them).
  int check(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef commanded);

  /// Every limit crossed so far, in the order first crossed.
  [[nodiscard]] const std::vector<LimitEvent>& events() const { return events_; }

 private:
  // One side of one limit: a joint's lower or upper stop, a sensor axis's ± overload, an
  // input's minimum or maximum.
  struct Bound {
    LimitEvent::Kind kind;
    std::string signal, unit, name;
    int index = 0;                                      // q index, or input
    int idx_v = 0;                                      // the sensor joint's v index
    double stiffness = 0.0, damping = 0.0, rest = 0.0;  // the sensor spring's load
    double limit = 0.0;
    bool upper = false;
    double since = -1.0;  // start of the current stretch past the bound, or −1
    int event = -1;       // this bound's event in events_, or −1
  };

  std::vector<Bound> bounds_;
  std::vector<LimitEvent> events_;
  double period_ = 0.0, saturation_time_ = 0.0;
};

}  // namespace freefloat
