#pragma once
// The fixed-rate loop's clock: absolute wake-ups on CLOCK_MONOTONIC (a late tick does not
// shift the ones after it), the real-time setup (SCHED_FIFO, mlockall) where the system
// permits it, and the lateness of every wake-up in a histogram (no allocation per tick).
#include <time.h>
#include <array>
#include <cstdint>
#include <string>

namespace freefloat::station {

/// What enterRealtime() got.
struct RealtimeSetup {
  bool fifo = false;    ///< the thread runs SCHED_FIFO
  bool locked = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) succeeded: no page faults later
  std::string warning;  ///< what was refused and why (empty when both succeeded)
};

/// Asks SCHED_FIFO at `priority` for the calling thread and locks the process's memory. Never
/// throws: a refusal (no CAP_SYS_NICE, RLIMIT_RTPRIO 0, a container) is a warning.
RealtimeSetup enterRealtime(int priority);

/// Percentiles of the wake-ups' lateness, in seconds.
struct LatenessStats {
  long ticks = 0;
  double p50 = 0.0, p99 = 0.0, max = 0.0;
  /// Ticks that began a whole period or more late: the work of one did not fit.
  long overruns = 0;
};

class LoopClock {
 public:
  /// `paced` false: wait() returns at once (as fast as the work goes), lateness 0.
  LoopClock(double period, bool paced);
  /// Tick 0 is due now.
  void start();
  /// Sleeps until tick n is due (start + n·period); returns how late it woke, s.
  double wait(long n);
  [[nodiscard]] LatenessStats stats() const;

 private:
  static constexpr int kBins = 20000;  // 1 µs each: 0..20 ms, the last bin holds the rest
  double period_;
  bool paced_;
  timespec start_{};
  std::array<std::uint32_t, kBins> histogram_{};
  long ticks_ = 0, overruns_ = 0;
  double max_ = 0.0;
};

}  // namespace freefloat::station
