// The instruments read the plant: the wrench path and the gauge path give the sensor's true
// wrench when perfect, and encoders quantise the joints they sit on.
#include <gtest/gtest.h>

#include <random>

#include "freefloat/multibody/configuration.hpp"
#include "freefloat/plant/instruments.hpp"
#include "freefloat/sensing/gauge_decoder.hpp"
#include "freefloat/sensing/mini40.hpp"
#include "plant_support.hpp"

namespace freefloat {
namespace {

struct Sample {
  VectorX q, v;
};

Sample deflectedState(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  Sample s{randomConfiguration(model, rng), VectorX::Random(model.nv())};
  for (int i = 1; i < model.nbodies(); ++i)
    if (model.joint(i).compliance) s.q[model.joint(i).idx_q] *= 1e-4;  // tenths of a mm
  return s;
}

TEST(Instruments, PerfectPathsReadTheTrueWrenchAndEncodersQuantise) {
  Plant plant(test::planarTestbedDescription());
  InstrumentsDescription desc = test::planarTestbedInstruments();
  desc.gauge = GaugePathSpec{GaugeCalibration::mini40(), {}};
  Instruments instruments(plant, desc);
  const GaugeDecoder decoder = [&] {
    GaugeDecoder d(GaugeCalibration::mini40());
    d.tare(GaugeCalibration::mini40().unloadedVoltage());
    return d;
  }();
  Measurement m;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Sample s = deflectedState(plant.model(), seed);
    instruments.sample(plant, 0.001 * seed, s.q, s.v, m);
    const Wrench6 truth = plant.sensorWrench(s.q, s.v);
    ASSERT_GT(truth.norm(), 1.0);
    EXPECT_EQ(m.wrench, truth);
    // III.48-49 undo the gauge path: C (v − v0) = w, to the calibration's conditioning.
    EXPECT_LT((decoder.wrench(m.gauge_voltages) - truth).norm(), 1e-12 * 127 * truth.norm());
    ASSERT_EQ(m.joint_positions.size(), 7);
    for (int k = 0; k < 7; ++k) {
      const EncoderSpec& e = desc.encoders[k];
      const double q = s.q[plant.model().joint(*plant.model().jointId(e.joint)).idx_q];
      EXPECT_LE(std::abs(m.joint_positions[k] - q), 0.5 * e.encoder.resolution() * (1 + 1e-9)) << e.joint;
    }
  }
}

TEST(Instruments, ImperfectionsAreSetPerRunAndSeeded) {
  Plant plant(test::planarTestbedDescription());
  InstrumentsDescription desc = test::planarTestbedInstruments();
  desc.wrench = typicalWrenchImperfections(kMini40SI40_2);
  desc.seed = 42;
  Instruments a(plant, desc), b(plant, desc);
  desc.seed = 43;
  Instruments c(plant, desc);
  const Sample s = deflectedState(plant.model(), 3);
  Measurement ma, mb, mc;
  a.sample(plant, 0.0, s.q, s.v, ma);
  b.sample(plant, 0.0, s.q, s.v, mb);
  c.sample(plant, 0.0, s.q, s.v, mc);
  EXPECT_EQ(ma.wrench, mb.wrench);
  EXPECT_NE(ma.wrench, mc.wrench);
  // Noise of one count and quantisation to one count: within a few counts of the truth
  // (where the SI-40-2 range does not clamp it).
  const Wrench6 truth = plant.sensorWrench(s.q, s.v);
  for (int k : {0, 1, 5})
    if (std::abs(truth[k]) < kMini40SI40_2.range[k])
      EXPECT_LT(std::abs(ma.wrench[k] - truth[k]), 6.0 * kMini40SI40_2.resolution[k]) << k;
}

TEST(Instruments, RejectsAnEncoderOnAJointThatIsNotThere) {
  Plant plant(test::planarTestbedDescription());
  InstrumentsDescription desc;
  desc.encoders.push_back({"rp_q", mx28Encoder()});
  EXPECT_THROW(Instruments(plant, desc), PlantError);
  Plant sr(test::planarSpaceRobotDescription());
  desc.encoders.clear();
  desc.gauge = GaugePathSpec{GaugeCalibration::mini40(), {}};
  EXPECT_THROW(Instruments(sr, desc), PlantError);
}

}  // namespace
}  // namespace freefloat
