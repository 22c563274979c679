#pragma once
// What a testbed's control station reads off the plant at a sample instant: the sensor's
// wrench (or its raw gauge voltages), the RP's encoders and the SR's joint angles, each
// through its own imperfections (sensing layer). A controller sees these, never the state.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "freefloat/plant/plant.hpp"
#include "freefloat/sensing/encoder.hpp"
#include "freefloat/sensing/gauge_sampler.hpp"
#include "freefloat/sensing/wrench_sampler.hpp"

namespace freefloat {

/// An instrument asked to read a value it cannot represent (a run that ran away).
class InstrumentRangeError : public std::domain_error {
 public:
  InstrumentRangeError(const std::string& what, std::string joint)
      : std::domain_error(what), joint_(std::move(joint)) {}
  [[nodiscard]] const std::string& joint() const { return joint_; }

 private:
  std::string joint_;
};

/// An encoder on a 1-DOF joint.
struct EncoderSpec {
  std::string joint;
  Encoder encoder;
  bool exact = false;  ///< reads q itself, unquantised: an ideal sensor for simulation studies
};

/// The raw-gauge path: the sensor's calibration and the electronics' imperfections (volts).
struct GaugePathSpec {
  GaugeCalibration calibration;
  GaugeImperfections imperfections;
};

struct InstrumentsDescription {
  WrenchImperfections wrench;          ///< the wrench path; perfect by default
  std::optional<GaugePathSpec> gauge;  ///< set: gauge voltages are sampled too
  std::vector<EncoderSpec> encoders;   ///< RP axes and SR joints, in reading order
  std::uint64_t seed = 1;              ///< one seed per run: wrench and gauge draws derive from it
};

/// One sample of every instrument.
struct Measurement {
  double t = 0.0;
  Wrench6 wrench = Wrench6::Zero();          ///< ATI order, frame e (wrench path)
  Vector6 gauge_voltages = Vector6::Zero();  ///< when the gauge path is on
  VectorX joint_positions;                   ///< one per encoder, joint units
};

class Instruments {
 public:
  /// Throws PlantError for an encoder on an unknown or multi-DOF joint, or a sensor path
  /// asked of a plant without a sensor.
  Instruments(const Plant& plant, InstrumentsDescription description);

  /// Samples every instrument at time t and state (q, v). Call once per sample period:
  /// latencies count calls.
  void sample(Plant& plant, double t, ConstVectorRef q, ConstVectorRef v, Measurement& out);
  /// The same when the caller has the sensor's true wrench at (q, v) already (the run loop
  /// publishes it): the kinematics are not run twice.
  void sample(double t, const Wrench6& true_wrench, ConstVectorRef q, Measurement& out);
  void reset();

  [[nodiscard]] const InstrumentsDescription& description() const { return desc_; }
  [[nodiscard]] bool hasGaugePath() const { return gauge_.has_value(); }

 private:
  InstrumentsDescription desc_;
  bool has_sensor_;
  WrenchSampler wrench_;
  std::optional<GaugeSampler> gauge_;
  std::vector<int> encoder_q_;  // q index of each encoder's joint
};

}  // namespace freefloat
