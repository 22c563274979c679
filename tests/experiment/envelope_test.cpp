// The figures' min/max envelope (experiment/envelope.hpp): what a pixel column can show of a
// long series, its spikes kept.
#include "freefloat/experiment/envelope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace freefloat {
namespace {

// t from 0 to `seconds` at `rate` Hz; column 1 a sine of 5 Hz, column 2 a ramp.
MatrixX sineAndRamp(double seconds, double rate) {
  const auto n = static_cast<Eigen::Index>(std::lround(seconds * rate)) + 1;
  MatrixX s(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate;
    s.row(i) << t, std::sin(10.0 * std::numbers::pi * t), t;
  }
  return s;
}

TEST(MinMaxEnvelope, KeepsEachBucketsExtremesAndTheEnds) {
  // 600 s at 100 Hz, as the lab's long run: 60 001 samples into 1000 buckets of 0.6 s.
  MatrixX s = sineAndRamp(600.0, 100.0);
  s(31'234, 1) = 25.0;  // a spike, one sample wide
  s(47'000, 1) = -7.0;
  const MatrixX e = minMaxEnvelope(s, 1000);
  ASSERT_LE(e.rows(), 2 * 1000 + 2);
  ASSERT_GE(e.rows(), 2 * 1000);  // every bucket has samples
  EXPECT_EQ(e.row(0), s.row(0));
  EXPECT_EQ(e.row(e.rows() - 1), s.row(s.rows() - 1));
  EXPECT_EQ(e.col(1).maxCoeff(), 25.0);
  EXPECT_EQ(e.col(1).minCoeff(), -7.0);
  // Each 0.6 s bucket holds three periods of the 5 Hz sine, sampled at its crests: ±1 in every
  // pair but the spikes' buckets.
  int spikes = 0;
  for (Eigen::Index r = 1; r + 1 < e.rows(); r += 2) {
    const double lo = std::min(e(r, 1), e(r + 1, 1)), hi = std::max(e(r, 1), e(r + 1, 1));
    if (hi == 25.0 || lo == -7.0) {
      ++spikes;
      continue;
    }
    EXPECT_NEAR(lo, -1.0, 1e-3) << "row " << r;
    EXPECT_NEAR(hi, 1.0, 1e-3) << "row " << r;
  }
  EXPECT_EQ(spikes, 2);
  // Time ascends, and the ramp stays a ramp: its first sample, then its last, in each bucket.
  for (Eigen::Index r = 1; r < e.rows(); ++r) {
    EXPECT_LE(e(r - 1, 0), e(r, 0)) << "row " << r;
    EXPECT_LE(e(r - 1, 2), e(r, 2)) << "row " << r;
    EXPECT_EQ(e(r, 2), e(r, 0)) << "the ramp's value is its time, row " << r;
  }
}

TEST(MinMaxEnvelope, ABucketsExtremesAreItsOwnSamples) {
  // A decaying sine at 1 kHz against an analytic bound: each bucket's max is the largest of
  // the samples whose times fall in it.
  const Eigen::Index n = 20'001;
  MatrixX s(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = 1e-3 * static_cast<double>(i);
    s.row(i) << t, std::exp(-0.2 * t) * std::sin(7.0 * t);
  }
  const int buckets = 150;
  const MatrixX e = minMaxEnvelope(s, buckets);
  ASSERT_LE(e.rows(), 2 * buckets + 2);
  for (Eigen::Index r = 1; r + 1 < e.rows(); r += 2) {
    const double begin = e(r, 0), end = e(r + 1, 0);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Eigen::Index i = 0; i < n; ++i)
      if (s(i, 0) >= begin && s(i, 0) <= end) lo = std::min(lo, s(i, 1)), hi = std::max(hi, s(i, 1));
    EXPECT_EQ(std::min(e(r, 1), e(r + 1, 1)), lo) << "bucket at " << begin;
    EXPECT_EQ(std::max(e(r, 1), e(r + 1, 1)), hi) << "bucket at " << begin;
    EXPECT_LT(end - begin, 20.0 / buckets) << "one bucket's span";
  }
}

TEST(MinMaxEnvelope, ASeriesAFigureCanShowIsLeftAsItIs) {
  const MatrixX s = sineAndRamp(10.0, 100.0);  // 1001 samples
  EXPECT_EQ(minMaxEnvelope(s, 1000), s);
  EXPECT_EQ(minMaxEnvelope(s, 0), s);
  const MatrixX e = minMaxEnvelope(s, 100);
  EXPECT_EQ(e.rows(), 2 * 100 + 2);
  EXPECT_EQ(minMaxEnvelope(MatrixX(0, 3), 10).rows(), 0);
}

}  // namespace
}  // namespace freefloat
