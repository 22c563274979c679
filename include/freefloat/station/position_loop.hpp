#pragma once
// A position loop on a voltage-driven joint, as a servo's firmware or the station's manual axes
// run it: V = kp (goal − q) − kd q̇, the rate by the difference of two ticks' encoder readings
// (none at the first).

namespace freefloat::station {

struct PositionLoop {
  double kp = 0.0;  ///< V/rad (V/m)
  double kd = 0.0;  ///< V s/rad (V s/m)
  double previous = 0.0;
  bool started = false;

  /// This tick's voltage toward `goal` from the reading `q`; `period` s between ticks.
  double voltage(double goal, double q, double period) {
    const double rate = started ? (q - previous) / period : 0.0;
    previous = q;
    started = true;
    return kp * (goal - q) - kd * rate;
  }
};

}  // namespace freefloat::station
