#pragma once
// When a recorder of signals takes a row: at start + n·period, n = 0, 1, ..., counted, not
// summed. What the CSV logger and the Python module's in-memory recorder share, so that their
// rows fall on the same ticks.
#include <algorithm>
#include <cmath>

namespace freefloat {

class SampleClock {
 public:
  /// period 0: every call is due.
  explicit SampleClock(double period = 0.0, double start = 0.0) : period_(period), start_(start) {}

  /// Whether t has reached the next sample time; if so, the one after t becomes the next (a slow
  /// caller gets one row, never a burst). A time within a millionth of a period counts as
  /// reached: the caller's clock (k·dt, or a sum of dt) may land an ulp short of it.
  bool due(double t) {
    if (period_ == 0.0) return true;
    const double tolerance = 1e-6 * period_;
    if (t < start_ + static_cast<double>(next_) * period_ - tolerance) return false;
    const double periods_done = std::floor((t - start_ + tolerance) / period_);
    next_ = std::max(next_ + 1, static_cast<long>(periods_done) + 1);
    return true;
  }

 private:
  double period_, start_;
  long next_ = 0;  // index n of the next sample time start + n·period
};

}  // namespace freefloat
