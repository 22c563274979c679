#include "freefloat/station/loop_timing.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace freefloat::station {

RealtimeSetup enterRealtime(int priority) {
  RealtimeSetup setup;
  sched_param param{};
  param.sched_priority = priority;
  if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); error == 0)
    setup.fifo = true;
  else
    setup.warning = std::string("SCHED_FIFO refused (") + std::strerror(error) +
                    "): the loop runs at normal priority, its jitter is measured below";
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    setup.locked = true;
  } else {
    const std::string why = std::string("mlockall refused (") + std::strerror(errno) + ")";
    setup.warning += (setup.warning.empty() ? "" : "; ") + why;
  }
  return setup;
}

namespace {

double seconds(const timespec& a) {
  return static_cast<double>(a.tv_sec) + 1e-9 * static_cast<double>(a.tv_nsec);
}

timespec plus(const timespec& a, double s) {
  const auto ns = static_cast<std::int64_t>(std::llround(s * 1e9));
  timespec r = a;
  r.tv_sec += static_cast<time_t>(ns / 1'000'000'000);
  r.tv_nsec += static_cast<long>(ns % 1'000'000'000);
  if (r.tv_nsec >= 1'000'000'000) {
    r.tv_nsec -= 1'000'000'000;
    ++r.tv_sec;
  }
  return r;
}

}  // namespace

LoopClock::LoopClock(double period, bool paced) : period_(period), paced_(paced) {}

void LoopClock::start() { clock_gettime(CLOCK_MONOTONIC, &start_); }

double LoopClock::wait(long n) {
  double late = 0.0;
  if (paced_) {
    // Each due time from the start and n (counted, not summed): one late tick shifts nothing.
    const timespec due = plus(start_, static_cast<double>(n) * period_);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &due, nullptr) == EINTR) {
    }
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    late = std::max(0.0, seconds(now) - seconds(due));
  }
  ++ticks_;
  max_ = std::max(max_, late);
  if (late >= period_) ++overruns_;
  ++histogram_[std::min<std::size_t>(static_cast<std::size_t>(late * 1e6), kBins - 1)];
  return late;
}

LatenessStats LoopClock::stats() const {
  LatenessStats s;
  s.ticks = ticks_;
  s.max = max_;
  s.overruns = overruns_;
  if (ticks_ == 0) return s;
  // The upper edge of the bin that holds the p-th fraction of the wake-ups (1 µs resolution).
  const auto percentile = [&](double p) {
    const auto rank = static_cast<long>(std::ceil(p * static_cast<double>(ticks_)));
    long seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += histogram_[b];
      if (seen >= rank) return std::min(max_, 1e-6 * (b + 1));
    }
    return max_;
  };
  s.p50 = percentile(0.50);
  s.p99 = percentile(0.99);
  return s;
}

}  // namespace freefloat::station
