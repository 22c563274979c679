// Each imperfection of the wrench and gauge paths, measured from the readings. Tolerances come
// from sampling statistics: N Gaussian samples give a mean within σ/√N and a sample std with
// relative std 1/√(2N); we allow 5 of those, a 1-in-3.5-million event per check.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "freefloat/sensing/gauge_decoder.hpp"
#include "freefloat/sensing/gauge_sampler.hpp"
#include "freefloat/sensing/mini40.hpp"
#include "freefloat/sensing/wrench_reading.hpp"
#include "freefloat/sensing/wrench_sampler.hpp"
#include "freefloat/spatial/transform.hpp"

namespace freefloat {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDt = 1e-3;  // 1 kHz, the thesis's control rate
constexpr int kN = 20000;
constexpr double kBand = 5.0;  // how many standard errors a statistic may stray

struct ChannelStatistics {
  Vector6 mean = Vector6::Zero();
  Vector6 std = Vector6::Zero();    // sample standard deviation (N − 1)
  Vector6 slope = Vector6::Zero();  // least-squares slope against t
};

ChannelStatistics statistics(const std::vector<double>& t, const std::vector<Vector6>& x) {
  const double n = static_cast<double>(x.size());
  ChannelStatistics s;
  double t_mean = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    s.mean += x[k];
    t_mean += t[k];
  }
  s.mean /= n;
  t_mean /= n;
  double stt = 0.0;
  Vector6 sxt = Vector6::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vector6 d = x[k] - s.mean;
    s.std += d.cwiseAbs2();
    sxt += d * (t[k] - t_mean);
    stt += (t[k] - t_mean) * (t[k] - t_mean);
  }
  s.std = (s.std / (n - 1.0)).cwiseSqrt();
  s.slope = sxt / stt;
  return s;
}

/// Samples a constant true wrench kN times at kDt with the given sampler.
template <class Sampler>
ChannelStatistics sampleConstant(Sampler& sampler, const Vector6& w, std::vector<Vector6>* keep = nullptr) {
  std::vector<double> t(kN);
  std::vector<Vector6> x(kN);
  for (int k = 0; k < kN; ++k) {
    t[k] = kDt * k;
    x[k] = sampler.sample(t[k], w);
  }
  if (keep) *keep = x;
  return statistics(t, x);
}

Vector6 sixValues(double a, double b, double c, double d, double e, double f) {
  Vector6 v;
  v << a, b, c, d, e, f;
  return v;
}

const Vector6 kLoad = sixValues(3.0, -4.0, -45.0, 0.2, -0.1, 0.05);

TEST(WrenchImperfections, AllOffReturnsTheTrueWrench) {
  WrenchSampler s(WrenchImperfections{}, 3);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(s.sample(kDt * k, kLoad), kLoad);
}

TEST(WrenchImperfections, NoiseSigmaPerChannel) {
  WrenchImperfections imp;
  imp.channels.noise_sigma = sixValues(0.01, 0.02, 0.03, 0.001, 0.002, 0.0005);
  WrenchSampler s(imp, 11);
  const ChannelStatistics st = sampleConstant(s, kLoad);
  double worst_z = 0.0;  // largest deviation of a sample std, in its standard errors
  for (int i = 0; i < 6; ++i) {
    const double sigma = imp.channels.noise_sigma[i], se = sigma / std::sqrt(2.0 * kN);
    EXPECT_NEAR(st.std[i], sigma, kBand * se) << "channel " << i;
    EXPECT_NEAR(st.mean[i], kLoad[i], kBand * sigma / std::sqrt(kN)) << "channel " << i;
    worst_z = std::max(worst_z, std::abs(st.std[i] - sigma) / se);
  }
  RecordProperty("fx_sigma_ratio", testing::PrintToString(st.std[kFx] / imp.channels.noise_sigma[kFx]));
  RecordProperty("worst_std_z", testing::PrintToString(worst_z));
}

TEST(WrenchImperfections, MeanEqualsTheBias) {
  WrenchImperfections imp;
  imp.channels.bias = sixValues(0.5, -0.25, 1.5, 0.01, -0.02, 0.003);
  imp.channels.noise_sigma = sixValues(0.01, 0.01, 0.02, 2.5e-4, 2.5e-4, 2.5e-4);
  WrenchSampler s(imp, 12);
  const ChannelStatistics st = sampleConstant(s, kLoad);
  double worst_z = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double se = imp.channels.noise_sigma[i] / std::sqrt(kN);
    EXPECT_NEAR(st.mean[i] - kLoad[i], imp.channels.bias[i], kBand * se) << "channel " << i;
    worst_z = std::max(worst_z, std::abs(st.mean[i] - kLoad[i] - imp.channels.bias[i]) / se);
  }
  RecordProperty("worst_mean_z", testing::PrintToString(worst_z));
}

TEST(WrenchImperfections, DriftIsTheLeastSquaresSlope) {
  // Slope of N samples at spacing dt with noise σ: standard error σ / √Σ(t − t̄)².
  WrenchImperfections imp;
  imp.channels.drift_rate = sixValues(0.01, -0.02, 0.05, 1e-4, -2e-4, 5e-5);
  imp.channels.noise_sigma = sixValues(0.01, 0.01, 0.02, 2.5e-4, 2.5e-4, 2.5e-4);
  WrenchSampler s(imp, 13);
  const ChannelStatistics st = sampleConstant(s, kLoad);
  const double n = kN;
  const double spread = kDt * std::sqrt(n * (n * n - 1.0) / 12.0);  // √Σ(t − t̄)²
  double worst_z = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double se = imp.channels.noise_sigma[i] / spread;
    EXPECT_NEAR(st.slope[i], imp.channels.drift_rate[i], kBand * se) << "channel " << i;
    worst_z = std::max(worst_z, std::abs(st.slope[i] - imp.channels.drift_rate[i]) / se);
  }
  RecordProperty("worst_slope_z", testing::PrintToString(worst_z));

  WrenchImperfections clean;  // without noise the drift is exact: r(t) = w + rate · t
  clean.channels.drift_rate = imp.channels.drift_rate;
  WrenchSampler d(clean, 13);
  for (double t : {0.0, 1.0, 37.5}) {
    const Vector6 r = d.sample(t, kLoad);
    EXPECT_LE((r - kLoad - clean.channels.drift_rate * t).norm(), 4 * kEps * (kLoad.norm() + 1.0));
  }
}

TEST(WrenchImperfections, QuantisationRoundsToTheNearestStep) {
  WrenchImperfections imp;
  imp.channels.resolution = toVector6(kMini40SI40_2.resolution);
  WrenchSampler s(imp, 14);
  double worst = 0.0;
  for (int k = 0; k < kN; ++k) {
    // An irrational sweep, so the inputs fall everywhere within a step.
    const double a = std::sin(0.7071 * k) + 0.3 * std::cos(1.618 * k);
    const Vector6 w = a * sixValues(40.0, -40.0, 120.0, 2.0, -2.0, 1.5);
    const Vector6 r = s.sample(kDt * k, w);
    for (int i = 0; i < 6; ++i) {
      const double step = imp.channels.resolution[i];
      const double counts = r[i] / step;
      EXPECT_NEAR(counts, std::round(counts), 1e-9) << "channel " << i;
      const double err = std::abs(r[i] - w[i]) / step;
      worst = std::max(worst, err);
      EXPECT_LE(err, 0.5 + 1e-9) << "channel " << i;
    }
  }
  RecordProperty("worst_error_in_steps", testing::PrintToString(worst));
  EXPECT_GT(worst, 0.49);  // the sweep reached the half-step bound: the check had teeth
}

TEST(WrenchImperfections, LatencyDelaysAStepByExactlyNSamples) {
  constexpr int n = 7, step_at = 30;
  WrenchImperfections imp;
  imp.channels.latency_samples = n;
  WrenchSampler s(imp, 15);
  const Vector6 before = sixValues(1, 2, 3, 0.1, 0.2, 0.3), after = sixValues(-5, 4, -30, 0.5, -0.4, 0.2);
  for (int k = 0; k < 60; ++k) {
    const Vector6 r = s.sample(kDt * k, k < step_at ? before : after);
    EXPECT_EQ(r, k < step_at + n ? before : after) << "sample " << k;
  }
}

TEST(WrenchImperfections, LatencyHoldsTheFirstReadingUntilTheLineFills) {
  constexpr int n = 5;
  WrenchImperfections imp;
  imp.channels.latency_samples = n;
  WrenchSampler s(imp, 16);
  for (int k = 0; k < 20; ++k) {
    const Vector6 r = s.sample(kDt * k, Vector6::Constant(k));
    EXPECT_EQ(r, Vector6::Constant(k < n ? 0.0 : k - n)) << "sample " << k;
  }
  s.reset();  // after a reset the first reading is held again
  EXPECT_EQ(s.sample(0.0, Vector6::Constant(100.0)), Vector6::Constant(100.0));
  EXPECT_EQ(s.sample(kDt, Vector6::Constant(101.0)), Vector6::Constant(100.0));
}

TEST(WrenchImperfections, LatencyDelaysTheFinishedReading) {
  // The reading returned at k is the one made at k − n, drift included: r_k = w + rate · t_{k−n}.
  constexpr int n = 4;
  WrenchImperfections imp;
  imp.channels.latency_samples = n;
  imp.channels.drift_rate = Vector6::Constant(2.0);
  WrenchSampler s(imp, 17);
  for (int k = 0; k < 12; ++k) {
    const Vector6 r = s.sample(kDt * k, Vector6::Zero());
    const double made_at = kDt * std::max(0, k - n);
    EXPECT_NEAR(r[0], 2.0 * made_at, 4 * kEps) << "sample " << k;
  }
}

TEST(WrenchImperfections, RollTurnsFzIntoFy) {
  // Sensor frame rolled by α about x: its y axis is (0, cos α, sin α) in e, so a load along
  // e's z reads Fy' = Fz sin α, Fz' = Fz cos α; a moment about z leaks into Ty the same way.
  const double alpha = 0.05, Fz = -49.05, Tz = 0.3;
  WrenchImperfections imp;
  imp.misalignment_rpy = Vector3(alpha, 0.0, 0.0);
  WrenchSampler s(imp, 18);
  const Vector6 r = s.sample(0.0, sixValues(0, 0, Fz, 0, 0, Tz));
  EXPECT_EQ(r[kFx], 0.0);
  EXPECT_NEAR(r[kFy], Fz * std::sin(alpha), 4 * kEps * std::abs(Fz));
  EXPECT_NEAR(r[kFz], Fz * std::cos(alpha), 4 * kEps * std::abs(Fz));
  EXPECT_EQ(r[kTx], 0.0);
  EXPECT_NEAR(r[kTy], Tz * std::sin(alpha), 4 * kEps * std::abs(Tz));
  EXPECT_NEAR(r[kTz], Tz * std::cos(alpha), 4 * kEps * std::abs(Tz));
}

TEST(WrenchImperfections, PitchTurnsFzIntoMinusFx) {
  // Pitched by β about y: the sensor's x axis is (cos β, 0, −sin β) in e, so Fx' = −Fz sin β.
  const double beta = 0.02, Fz = 30.0;
  WrenchImperfections imp;
  imp.misalignment_rpy = Vector3(0.0, beta, 0.0);
  WrenchSampler s(imp, 19);
  const Vector6 r = s.sample(0.0, sixValues(0, 0, Fz, 0, 0, 0));
  EXPECT_NEAR(r[kFx], -Fz * std::sin(beta), 4 * kEps * Fz);
  EXPECT_EQ(r[kFy], 0.0);
  EXPECT_NEAR(r[kFz], Fz * std::cos(beta), 4 * kEps * Fz);
}

TEST(WrenchImperfections, GeneralMisalignmentIsARotation) {
  WrenchImperfections imp;
  imp.misalignment_rpy = Vector3(0.03, -0.02, 0.4);
  WrenchSampler s(imp, 20);
  const Matrix3 R = rpyRotation(0.03, -0.02, 0.4);
  const Vector6 r = s.sample(0.0, kLoad);
  EXPECT_LE((r.head<3>() - R.transpose() * kLoad.head<3>()).norm(), 4 * kEps * kLoad.head<3>().norm());
  EXPECT_LE((r.tail<3>() - R.transpose() * kLoad.tail<3>()).norm(), 4 * kEps * kLoad.tail<3>().norm());
  EXPECT_NEAR(r.head<3>().norm(), kLoad.head<3>().norm(), 4 * kEps * kLoad.head<3>().norm());
}

TEST(WrenchImperfections, SaturationClampsAtTheRatedRange) {
  WrenchImperfections imp;
  imp.channels.saturation = toVector6(kMini40SI40_2.range);
  WrenchSampler s(imp, 21);
  const Vector6 over = sixValues(55.0, -41.0, 300.0, -2.5, 1.9, 7.0);
  EXPECT_EQ(s.sample(0.0, over), sixValues(40.0, -40.0, 120.0, -2.0, 1.9, 2.0));
  EXPECT_EQ(WrenchSampler(WrenchImperfections{}, 21).sample(0.0, over), over);  // off by default
}

TEST(WrenchImperfections, TypicalMini40ReadingsAreWholeCountsWithOneCountNoise) {
  WrenchSampler s(typicalWrenchImperfections(kMini40SI40_2), 22);
  std::vector<Vector6> readings;
  const ChannelStatistics st = sampleConstant(s, kLoad, &readings);
  for (const Vector6& r : readings)
    for (int i = 0; i < 6; ++i) {
      const double c = r[i] / kMini40SI40_2.resolution[i];
      ASSERT_NEAR(c, std::round(c), 1e-9);
    }
  // σ = 1 count, rounded to counts: variance 1 + 1/12 counts² (Sheppard), to within the band.
  double worst_z = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double expected = kMini40SI40_2.resolution[i] * std::sqrt(1.0 + 1.0 / 12.0);
    const double se = expected / std::sqrt(2.0 * kN);
    EXPECT_NEAR(st.std[i], expected, kBand * se) << "channel " << i;
    worst_z = std::max(worst_z, std::abs(st.std[i] - expected) / se);
  }
  RecordProperty("worst_std_z", testing::PrintToString(worst_z));
}

TEST(WrenchImperfections, SameSeedSameReadingsOtherSeedOthers) {
  const WrenchImperfections imp = typicalWrenchImperfections(kMini40SI40_2);
  WrenchSampler a(imp, 99), b(imp, 99), c(imp, 100);
  int differ = 0;
  std::vector<Vector6> first;
  for (int k = 0; k < 1000; ++k) {
    const Vector6 ra = a.sample(kDt * k, kLoad);
    first.push_back(ra);
    EXPECT_EQ(ra, b.sample(kDt * k, kLoad));
    if (ra != c.sample(kDt * k, kLoad)) ++differ;
  }
  EXPECT_GT(differ, 900);  // at σ = 1 count, two streams agree on all six channels rarely
  a.reset();
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(a.sample(kDt * k, kLoad), first[k]) << "after reset, sample " << k;
}

TEST(WrenchImperfections, BadParametersAreRefusedByName) {
  WrenchImperfections imp;
  imp.channels.noise_sigma[3] = -1.0;
  try {
    WrenchSampler s(imp, 1);
    FAIL() << "negative sigma accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("noise_sigma[3]"), std::string::npos) << e.what();
  }
  WrenchImperfections lat;
  lat.channels.latency_samples = -2;
  EXPECT_THROW(WrenchSampler(lat, 1), std::invalid_argument);
  WrenchImperfections nan;
  nan.channels.bias[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WrenchSampler(nan, 1), std::invalid_argument);
}

// The gauge path: the same chain, in volts, on C⁻¹ w + v0.

TEST(GaugeImperfections, NoiseDriftAndQuantisationInVolts) {
  const GaugeCalibration cal = GaugeCalibration::mini40();
  const Vector6 v_true = cal.voltages(kLoad);

  GaugeImperfections noisy;
  noisy.channels.noise_sigma = sixValues(1e-3, 2e-3, 0.5e-3, 1e-3, 3e-3, 1.5e-3);
  noisy.channels.drift_rate = sixValues(1e-4, -2e-4, 0.0, 5e-5, 0.0, -1e-4);
  GaugeSampler s(cal, noisy, 31);
  std::vector<double> t(kN);
  std::vector<Vector6> x(kN);
  for (int k = 0; k < kN; ++k) {
    t[k] = kDt * k;
    x[k] = s.sample(t[k], kLoad) - noisy.channels.drift_rate * t[k];  // detrended for σ and mean
  }
  const ChannelStatistics st = statistics(t, x);
  for (int i = 0; i < 6; ++i) {
    const double sigma = noisy.channels.noise_sigma[i];
    EXPECT_NEAR(st.std[i], sigma, kBand * sigma / std::sqrt(2.0 * kN)) << "gauge " << i;
    EXPECT_NEAR(st.mean[i], v_true[i], kBand * sigma / std::sqrt(kN)) << "gauge " << i;
  }
  for (int k = 0; k < kN; ++k) x[k] += noisy.channels.drift_rate * t[k];
  const ChannelStatistics trend = statistics(t, x);
  const double n = kN, spread = kDt * std::sqrt(n * (n * n - 1.0) / 12.0);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(trend.slope[i], noisy.channels.drift_rate[i], kBand * noisy.channels.noise_sigma[i] / spread)
        << "gauge " << i;

  GaugeImperfections adc;
  adc.channels.resolution.setConstant(kDaqAdcStepVolts);
  GaugeSampler q(cal, adc, 32);
  for (int k = 0; k < 2000; ++k) {
    const Vector6 w = std::sin(0.37 * k) * sixValues(40.0, 40.0, 120.0, 2.0, 2.0, 2.0);
    const Vector6 v = q.sample(kDt * k, w), exact = cal.voltages(w);
    for (int i = 0; i < 6; ++i) {
      const double c = v[i] / kDaqAdcStepVolts;
      ASSERT_NEAR(c, std::round(c), 1e-6);
      ASSERT_LE(std::abs(v[i] - exact[i]), 0.5 * kDaqAdcStepVolts * (1.0 + 1e-9));
    }
  }
}

TEST(GaugeImperfections, LatencyAndSaturationInVolts) {
  const GaugeCalibration cal = GaugeCalibration::mini40();
  GaugeImperfections imp;
  imp.channels.latency_samples = 3;
  imp.channels.saturation.setConstant(kMini40OutputRangeVolts);
  GaugeSampler s(cal, imp, 33);
  const Vector6 huge = sixValues(0, 0, -2000.0, 0, 0, 0);  // 16× rated Fz: the amplifiers clip
  for (int k = 0; k < 10; ++k) {
    const Vector6 v = s.sample(kDt * k, k < 4 ? kLoad : huge);
    if (k < 7) {
      EXPECT_LE((v - cal.voltages(kLoad)).norm(), 1e-14 * 10) << "sample " << k;
    } else {
      EXPECT_LE(v.cwiseAbs().maxCoeff(), kMini40OutputRangeVolts);
      EXPECT_EQ(v.cwiseAbs().maxCoeff(), kMini40OutputRangeVolts) << "sample " << k;
    }
  }
}

TEST(GaugeImperfections, MisalignmentSurvivesDecoding) {
  const GaugeCalibration cal = GaugeCalibration::mini40();
  GaugeImperfections imp;
  const double alpha = 0.05, Fz = -49.05;
  imp.misalignment_rpy = Vector3(alpha, 0.0, 0.0);
  GaugeSampler s(cal, imp, 34);
  GaugeDecoder station(cal);
  station.tare(s.sample(0.0, Vector6::Zero()));
  const Vector6 r = station.wrench(s.sample(kDt, sixValues(0, 0, Fz, 0, 0, 0)));
  const double tol = 10 * cal.conditionNumber() * kEps * std::abs(Fz);
  EXPECT_NEAR(r[kFy], Fz * std::sin(alpha), tol);
  EXPECT_NEAR(r[kFz], Fz * std::cos(alpha), tol);
  EXPECT_NEAR(r[kFx], 0.0, tol);
}

TEST(GaugeImperfections, SameSeedSameVoltages) {
  const GaugeCalibration cal = GaugeCalibration::mini40();
  const GaugeImperfections imp = typicalGaugeImperfections();
  GaugeSampler a(cal, imp, 5), b(cal, imp, 5), c(cal, imp, 6);
  int differ = 0;
  for (int k = 0; k < 1000; ++k) {
    const Vector6 va = a.sample(kDt * k, kLoad);
    EXPECT_EQ(va, b.sample(kDt * k, kLoad));
    if (va != c.sample(kDt * k, kLoad)) ++differ;
  }
  EXPECT_GT(differ, 900);
}

}  // namespace
}  // namespace freefloat
