// The gauge calibration (III.48-III.49): FT7928's matrix read as ATI's library reads it, the
// round trip wrench → voltages → tared decoder, and the check of a user's matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "freefloat/sensing/gauge_calibration.hpp"
#include "freefloat/sensing/gauge_decoder.hpp"
#include "freefloat/sensing/gauge_sampler.hpp"
#include "freefloat/sensing/mini40.hpp"
#include "freefloat/sensing/wrench_reading.hpp"

namespace freefloat {
namespace {

constexpr double kGaugeEps = std::numeric_limits<double>::epsilon();

Vector6 randomWrenchWithin(const Vector6& range, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6 w;
  for (int i = 0; i < 6; ++i) w[i] = range[i] * u(rng);
  return w;
}

TEST(GaugeCalibration, Ft7928RowsAreValuesOverScale) {
  // Spot entries of FT7928.cal divided by their axis's scale, as ATI's DAQ F/T C library does.
  const Matrix6 B = ft7928GaugeMatrix();
  EXPECT_NEAR(B(kFx, 3), -72.07557 / 6.10060103362181, 1e-15 * 12);
  EXPECT_NEAR(B(kFz, 0), -41.58092 / 2.09459278308425, 1e-15 * 20);
  EXPECT_NEAR(B(kTx, 4), 75.29368 / 261.233947464091, 1e-15);
  EXPECT_NEAR(B(kTz, 1), 40.72244 / 249.766888041799, 1e-15);
}

TEST(GaugeCalibration, Mini40AppliesTheBasicTransformToTorqueRowsOnly) {
  // T' = T − d × F with d = (0, 0, Dz): Tx' = Tx + Dz Fy, Ty' = Ty − Dz Fx, forces unchanged.
  const Matrix6 B = ft7928GaugeMatrix();
  const Matrix6 C = GaugeCalibration::mini40().matrix();
  const double dz = 0.0053594;
  EXPECT_EQ(C.topRows<3>(), B.topRows<3>());
  EXPECT_LE((C.row(kTx) - (B.row(kTx) + dz * B.row(kFy))).norm(), 4 * kGaugeEps * B.row(kTx).norm());
  EXPECT_LE((C.row(kTy) - (B.row(kTy) - dz * B.row(kFx))).norm(), 4 * kGaugeEps * B.row(kTy).norm());
  EXPECT_LE((C.row(kTz) - B.row(kTz)).norm(), 4 * kGaugeEps * B.row(kTz).norm());
}

TEST(GaugeCalibration, RatedLoadsUseAMeaningfulPartOfTheOutputRange) {
  // Checks the units reading of the file: in N/V, each single-axis rated load drives some
  // gauge to between 1 V and the 10 V output range. Unscaled rows (scale 2.09 to 261) would
  // leave every rated load below 1 V, a tenth of the range the amplifiers are built for.
  const GaugeCalibration cal = GaugeCalibration::mini40();
  for (int axis = 0; axis < 6; ++axis) {
    Vector6 w = Vector6::Zero();
    w[axis] = cal.ratedRange()[axis];
    const double peak = (cal.voltages(w) - cal.unloadedVoltage()).cwiseAbs().maxCoeff();
    RecordProperty("peak_volts_axis_" + std::to_string(axis), std::to_string(peak));
    EXPECT_GT(peak, 1.0) << "axis " << axis;
    EXPECT_LT(peak, cal.outputRangeVolts()) << "axis " << axis;
  }
}

TEST(GaugeCalibration, DefaultMatrixIsWellConditioned) {
  const CalibrationMatrixCheck check = checkCalibrationMatrix(GaugeCalibration::mini40().matrix());
  RecordProperty("condition_number", std::to_string(check.condition_number));
  std::printf("FT7928 working matrix: condition number %.4f\n", check.condition_number);
  EXPECT_TRUE(check.finite);
  EXPECT_TRUE(check.invertible);
  EXPECT_TRUE(check.problem.empty());
  EXPECT_GT(check.condition_number, 1.0);
  EXPECT_LT(check.condition_number, 1e3);  // a six-gauge bridge layout, not a near-singular one
  EXPECT_DOUBLE_EQ(GaugeCalibration::mini40().conditionNumber(), check.condition_number);
}

TEST(GaugeCalibration, CheckRejectsNonFiniteAndSingularMatrices) {
  EXPECT_NEAR(checkCalibrationMatrix(Matrix6::Identity()).condition_number, 1.0, 8 * kGaugeEps);

  Matrix6 nan = Matrix6::Identity();
  nan(2, 3) = std::numeric_limits<double>::quiet_NaN();
  const CalibrationMatrixCheck c1 = checkCalibrationMatrix(nan);
  EXPECT_FALSE(c1.finite);
  EXPECT_FALSE(c1.invertible);
  EXPECT_FALSE(c1.problem.empty());

  Matrix6 rank5 = GaugeCalibration::mini40().matrix();
  rank5.row(5) = 2.0 * rank5.row(0) - rank5.row(3);
  const CalibrationMatrixCheck c2 = checkCalibrationMatrix(rank5);
  EXPECT_TRUE(c2.finite);
  EXPECT_FALSE(c2.invertible);
  EXPECT_GT(c2.condition_number, kMaxCalibrationCondition);

  EXPECT_THROW(GaugeCalibration(rank5, Vector6::Zero(), Vector6::Ones(), 10.0), std::invalid_argument);
  EXPECT_THROW(GaugeCalibration(nan, Vector6::Zero(), Vector6::Ones(), 10.0), std::invalid_argument);
  EXPECT_THROW(GaugeCalibration(Matrix6::Identity(), Vector6::Zero(), -Vector6::Ones(), 10.0),
               std::invalid_argument);
}

TEST(GaugeCalibration, RoundTripThroughTaredDecoderReturnsTheWrench) {
  // Noise-free: tare on unloaded samples recovers v0 exactly, and C (C⁻¹ w + v0 − v0) = w to
  // the rounding of two 6×6 products, ≈ κ(C) ε ‖w‖.
  const GaugeCalibration cal = GaugeCalibration::mini40();
  GaugeSampler sensor(cal, GaugeImperfections{}, 1);
  GaugeDecoder station(cal);
  std::vector<Vector6> unloaded;
  unloaded.reserve(100);
  for (int k = 0; k < 100; ++k) unloaded.push_back(sensor.sample(1e-3 * k, Vector6::Zero()));
  station.tare(unloaded);
  EXPECT_LE((station.unloadedEstimate() - cal.unloadedVoltage()).norm(),
            16 * kGaugeEps * cal.unloadedVoltage().norm());

  std::mt19937_64 rng(42);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Vector6 w = randomWrenchWithin(cal.ratedRange(), rng);
    const Vector6 back = station.wrench(sensor.sample(0.1 + 1e-3 * k, w));
    const double err = (back - w).norm() / w.norm();
    worst = std::max(worst, err);
    EXPECT_LE(err, 10 * cal.conditionNumber() * kGaugeEps) << "sample " << k;
  }
  RecordProperty("worst_relative_error", testing::PrintToString(worst));
}

TEST(GaugeCalibration, UntaredDecoderCarriesTheUnloadedOffset) {
  const GaugeCalibration cal = GaugeCalibration::mini40();
  const GaugeDecoder station(cal);
  const Vector6 offset = station.wrench(cal.voltages(Vector6::Zero()));
  EXPECT_LE((offset - cal.matrix() * cal.unloadedVoltage()).norm(), 1e-12);
  EXPECT_GT(offset.norm(), 1.0);  // the EST offsets matter: a run must tare
}

TEST(GaugeCalibration, NoisyRoundTripIsUnbiasedWithinStatistics) {
  // Gauge noise σ_v and an ADC step Δ (dithered by σ_v = 2Δ) per gauge: each decoded axis i has
  // σ_i = ‖C_i‖ √(σ_v² + Δ²/12). Tare over N, mean over N loaded: error of the mean σ_i √(2/N).
  const GaugeCalibration cal = GaugeCalibration::mini40();
  const GaugeImperfections imp = typicalGaugeImperfections();
  GaugeSampler sensor(cal, imp, 7);
  GaugeDecoder station(cal);
  constexpr int N = 4000;
  std::vector<Vector6> unloaded(N);
  for (int k = 0; k < N; ++k) unloaded[k] = sensor.sample(1e-3 * k, Vector6::Zero());
  station.tare(unloaded);

  Vector6 w;
  w << 12.0, -7.5, -60.0, 0.4, -0.9, 0.25;
  Vector6 mean = Vector6::Zero(), sq = Vector6::Zero();
  for (int k = 0; k < N; ++k) {
    const Vector6 r = station.wrench(sensor.sample(4.0 + 1e-3 * k, w));
    mean += r;
    sq += (r - w).cwiseAbs2();
  }
  mean /= N;
  const double per_gauge =
      std::sqrt(kMini40GaugeNoiseVolts * kMini40GaugeNoiseVolts + kDaqAdcStepVolts * kDaqAdcStepVolts / 12.0);
  for (int i = 0; i < 6; ++i) {
    const double sigma_i = cal.matrix().row(i).norm() * per_gauge;
    EXPECT_NEAR(mean[i], w[i], 5 * sigma_i * std::sqrt(2.0 / N)) << "axis " << i;
  }
  const double fx_sigma = std::sqrt(sq[kFx] / N);
  const double fx_predicted = cal.matrix().row(kFx).norm() * per_gauge;
  RecordProperty("fx_noise_newton", testing::PrintToString(fx_sigma));
  EXPECT_NEAR(fx_sigma, fx_predicted, 5 * fx_predicted / std::sqrt(2.0 * N));
  // About one SI-40-2 count (0.01 N), as kMini40GaugeNoiseVolts was chosen to give.
  EXPECT_NEAR(fx_predicted / kMini40SI40_2.resolution[kFx], 1.0, 0.05);
}

TEST(GaugeDecoder, TareNeedsSamples) {
  GaugeDecoder station(GaugeCalibration::mini40());
  EXPECT_THROW(station.tare(std::span<const Vector6>{}), std::invalid_argument);
}

TEST(WrenchReading, PlanarSelectionPicksFxFyTz) {
  Vector6 xi;
  xi << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  EXPECT_EQ(planarWrench(xi), Vector3(1.0, 2.0, 6.0));  // III.50
  EXPECT_EQ(planarSelectionMatrix() * xi, planarWrench(xi));
}

TEST(WrenchReading, AtiOrderIsForceThenMoment) {
  const Force f(Vector3(0.1, 0.2, 0.3), Vector3(1.0, 2.0, 3.0));
  Vector6 expected;
  expected << 1.0, 2.0, 3.0, 0.1, 0.2, 0.3;
  EXPECT_EQ(atiWrench(f), expected);
  EXPECT_EQ(forceFromAtiWrench(expected).vector(), f.vector());
}

}  // namespace
}  // namespace freefloat
