#pragma once
// What a long command shows while it works: on a terminal, one line rewritten in place (at
// most five times a second); otherwise, a line to stderr every 10 s (FREEFLOAT_PROGRESS_SECONDS
// sets another period), so that a batch job's log shows it is alive; nothing with --quiet.
// Thread-safe: the campaigns report from their workers.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

#include "freefloat/io/number_text.hpp"

namespace freefloat::apps {

class ProgressLine {
 public:
  /// `what` names the work ("campaign planar"), `unit` what done and total count ("sets",
  /// "simulated s").
  ProgressLine(std::string what, std::string unit, bool quiet)
      : what_(std::move(what)),
        unit_(std::move(unit)),
        quiet_(quiet),
        tty_(isatty(STDERR_FILENO) != 0),
        period_(periodFor(tty_)) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() {
    if (shown_ && tty_) std::fputc('\n', stderr);
  }

  void operator()(double done, double total) {
    if (quiet_) return;
    const std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    const bool last = done >= total;
    if (finished_) return;  // the last line once, however many reports reach the total
    finished_ = last;
    if (now - last_ < period_ && !last) return;
    if (!tty_ && last && !shown_) return;  // a short run says nothing off a terminal
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = done > 0.0 ? elapsed * (total - done) / done : 0.0;
    std::fprintf(stderr, "%s%s: %.6g / %.6g %s, %.0f s, ETA %.0f s%s", tty_ ? "\r" : "", what_.c_str(), done,
                 total, unit_.c_str(), elapsed, eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  using Clock = std::chrono::steady_clock;
  // 0.2 s on a terminal; off one 10 s, or FREEFLOAT_PROGRESS_SECONDS (decimal, >= 0).
  static Clock::duration periodFor(bool tty) {
    if (tty) return std::chrono::milliseconds(200);
    double seconds = 0.0;
    if (const char* p = std::getenv("FREEFLOAT_PROGRESS_SECONDS");
        p != nullptr && parseDecimal(p, seconds) == NumberStatus::Ok && seconds >= 0.0)
      return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    return std::chrono::seconds(10);
  }
  std::string what_, unit_;
  bool quiet_ = false;
  bool tty_ = false;
  bool shown_ = false;
  bool finished_ = false;
  Clock::duration period_ =
      tty_ ? Clock::duration(std::chrono::milliseconds(200)) : Clock::duration(std::chrono::seconds(10));
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now();
  // The first report waits a period too: a command that ends quickly prints nothing.
  Clock::time_point last_ = Clock::now();
};

}  // namespace freefloat::apps
