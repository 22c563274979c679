// The sensing hot path does not allocate: once a sampler exists, sampling, decoding and
// encoder reads make no call to operator new. This executable replaces the global allocator.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <vector>

#include "freefloat/sensing/encoder.hpp"
#include "freefloat/sensing/gauge_decoder.hpp"
#include "freefloat/sensing/gauge_sampler.hpp"
#include "freefloat/sensing/mini40.hpp"
#include "freefloat/sensing/wrench_reading.hpp"
#include "freefloat/sensing/wrench_sampler.hpp"

namespace freefloat {
namespace {

TEST(SensingNoAllocation, SamplingDecodingAndEncodersRunWithoutOperatorNew) {
  WrenchImperfections wi = typicalWrenchImperfections(kMini40SI40_2);
  wi.channels.bias.setConstant(0.1);
  wi.channels.drift_rate.setConstant(0.01);
  wi.channels.latency_samples = 10;
  wi.misalignment_rpy = Vector3(0.01, -0.02, 0.03);
  WrenchSampler wrench_sensor(wi, 1);
  GaugeImperfections gi = typicalGaugeImperfections();
  gi.channels.latency_samples = 5;
  const GaugeCalibration cal = GaugeCalibration::mini40();
  GaugeSampler gauge_sensor(cal, gi, 2);
  GaugeDecoder station(cal);
  std::vector<Vector6> unloaded(100);
  const Encoder joint = re65JointEncoder(12.0);
  Vector6 w;
  w << 1.0, -2.0, -30.0, 0.1, 0.05, -0.02;

  const long before = test::allocationCount();
  for (Vector6& v : unloaded) v = gauge_sensor.sample(0.0, Vector6::Zero());
  station.tare(unloaded);
  double sink = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 1e-3 * k;
    sink += wrench_sensor.sample(t, w).sum();
    sink += planarWrench(station.wrench(gauge_sensor.sample(t, w))).sum();
    sink += joint.reading(0.001 * k);
  }
  wrench_sensor.reset();
  gauge_sensor.reset();
  sink += wrench_sensor.sample(0.0, w).sum();
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace freefloat
