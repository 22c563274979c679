// Encoders: readings within half a count, count arithmetic through gears and lead screws.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "freefloat/sensing/encoder.hpp"

namespace freefloat {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEncoderEps = std::numeric_limits<double>::epsilon();

/// Sweeps q over [−span, span] with an irrational step; returns the worst error in counts.
double worstErrorInCounts(const Encoder& e, double span) {
  double worst = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double q = -span + 2.0 * span * std::fmod(k * 0.6180339887498949, 1.0);
    const double err = std::abs(e.reading(q) - (q + e.offset())) * e.countsPerUnit();
    worst = std::max(worst, err);
  }
  return worst;
}

TEST(Encoder, Mx28ReadsWithinHalfACount) {
  const Encoder e = mx28Encoder();
  EXPECT_NEAR(e.resolution(), 2.0 * kPi / 4096.0,
              kEncoderEps);  // 0.088°: the AS5045's 12 bits (docs/sensing.md)
  EXPECT_EQ(e.counts(2.0 * kPi), 4096);
  EXPECT_EQ(e.counts(-kPi / 2.0), -1024);
  const double worst = worstErrorInCounts(e, 10.0);
  RecordProperty("worst_error_counts", testing::PrintToString(worst));
  // Half a count, plus the rounding of q · k at |q · k| ≤ 6600 counts.
  EXPECT_LE(worst, 0.5 + 1e4 * kEncoderEps);
  EXPECT_GT(worst, 0.49);
}

TEST(Encoder, Re65CountsThroughTheGear) {
  // 500 lines × 4 edges = 2000 counts per motor turn; through 12 : 1 (GP 52 C 223083, docs/sensing.md)
  // one joint turn is 24 000 counts, one motor turn 2π/12 rad at the joint.
  const double N = 12.0;
  const Encoder e = re65JointEncoder(N);
  EXPECT_EQ(e.counts(2.0 * kPi / N), 2000);
  EXPECT_EQ(e.counts(2.0 * kPi), 24000);
  EXPECT_EQ(e.counts(-3.0 * 2.0 * kPi), -72000);
  EXPECT_NEAR(e.resolution(), 2.0 * kPi / 24000.0, kEncoderEps);
  EXPECT_LE(worstErrorInCounts(e, 4.0 * kPi), 0.5 + 1e5 * kEncoderEps);
}

TEST(Encoder, OffsetShiftsTheReading) {
  const double offset = 0.123;
  const Encoder e = mx28Encoder(offset);
  EXPECT_EQ(e.counts(0.0), std::llround(offset * 4096.0 / (2.0 * kPi)));
  EXPECT_LE(std::abs(e.reading(1.0) - (1.0 + offset)), 0.5 * e.resolution() * (1.0 + 1e-12));
  EXPECT_LE(worstErrorInCounts(e, 5.0), 0.5 + 1e4 * kEncoderEps);
}

TEST(Encoder, LinearAndLeadScrewCounts) {
  const Encoder lin = linearEncoder(1e5);  // 10 µm per count
  EXPECT_EQ(lin.counts(0.25), 25000);
  EXPECT_LE(worstErrorInCounts(lin, 0.5), 0.5 + 1e5 * kEncoderEps);

  // 2000 counts per motor turn, 4.3 : 1, 5 mm lead: one lead of travel is 8600 counts.
  const Encoder screw = leadScrewEncoder(2000.0, 4.3, 0.005);
  EXPECT_EQ(screw.counts(0.005), 8600);
  EXPECT_NEAR(screw.resolution(), 0.005 / 8600.0, 1e-18);
  EXPECT_LE(worstErrorInCounts(screw, 0.3), 0.5 + 1e6 * kEncoderEps);
}

TEST(Encoder, BadInputIsRefused) {
  EXPECT_THROW(Encoder(0.0), std::invalid_argument);
  EXPECT_THROW(Encoder(-5.0), std::invalid_argument);
  EXPECT_THROW(rotaryEncoder(4096.0, 0.0), std::invalid_argument);
  EXPECT_THROW(leadScrewEncoder(2000.0, 1.0, 0.0), std::invalid_argument);
  const Encoder e = mx28Encoder();
  EXPECT_THROW((void)e.counts(std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_THROW((void)e.counts(1e300), std::domain_error);
}

}  // namespace
}  // namespace freefloat
