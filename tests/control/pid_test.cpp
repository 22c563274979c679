// The discrete PID of III.35 against its difference equations: P, backward-Euler I, filtered
// D, and the conditional integration that keeps it from winding up against the saturation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "freefloat/control/pid.hpp"

namespace freefloat {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Pid, ProportionalAndIntegralFollowTheirDifferenceEquations) {
  const double T = 1e-3;
  Pid pid({.kp = 2.0, .ki = 30.0}, T, -kInf, kInf);
  for (int k = 0; k < 100; ++k) {
    // u_k = kp e + ki T (k + 1) e for a constant error (backward Euler counts this tick).
    EXPECT_NEAR(pid.update(0.5), 2.0 * 0.5 + 30.0 * T * (k + 1) * 0.5, 1e-12);
  }
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.update(0.5), 1.0 + 30.0 * T * 0.5);
}

TEST(Pid, FilteredDerivativeOfARampApproachesKdTimesTheSlope) {
  const double T = 1e-3, Tf = 0.02, slope = 3.0;
  Pid pid({.kd = 0.4, .derivative_filter = Tf}, T, -kInf, kInf);
  double u = 0.0;
  for (int k = 0; k <= 400; ++k) u = pid.update(slope * T * k);
  // D_k = (Tf D + kd Δe)/(Tf + T): a first-order lag of pole Tf/(Tf + T) towards kd·slope;
  // no kick at k = 0, so after n steps D = kd slope (1 − r^n).
  const double r = Tf / (Tf + T);
  EXPECT_NEAR(u, 0.4 * slope * (1.0 - std::pow(r, 400)), 1e-12);
}

TEST(Pid, DoesNotWindUpAgainstTheSaturation) {
  const double T = 1e-3;
  Pid pid({.kp = 1.0, .ki = 100.0}, T, -1.0, 1.0);
  for (int k = 0; k < 5000; ++k) EXPECT_LE(pid.update(10.0), 1.0);  // saturated for 5 s
  // The integral stopped where the output met the limit: kp·10 alone saturates, so it never grew.
  EXPECT_LE(pid.integral(), 1.0 + 1e-12);
  // When the error reverses, the output leaves the limit at once instead of unwinding first.
  EXPECT_LT(pid.update(-0.5), 0.5);
}

TEST(Pid, RejectsBadParameters) {
  EXPECT_THROW(Pid({.kp = 1}, 0.0, -1, 1), std::invalid_argument);
  EXPECT_THROW(Pid({.kp = -1}, 1e-3, -1, 1), std::invalid_argument);
  EXPECT_THROW(Pid({.kp = 1}, 1e-3, 1, -1), std::invalid_argument);
}

}  // namespace
}  // namespace freefloat
