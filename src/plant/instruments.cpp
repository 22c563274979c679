#include "freefloat/plant/instruments.hpp"

namespace freefloat {

namespace {

// The gauge path's noise stream must not repeat the wrench path's.
constexpr std::uint64_t kGaugeSeedOffset = 0x9E3779B97F4A7C15ULL;

}  // namespace

Instruments::Instruments(const Plant& plant, InstrumentsDescription description)
    : desc_(std::move(description)), has_sensor_(plant.hasSensor()), wrench_(desc_.wrench, desc_.seed) {
  if (desc_.gauge) {
    if (!has_sensor_) throw PlantError("instruments: a gauge path needs a plant with a force-torque sensor");
    gauge_.emplace(desc_.gauge->calibration, desc_.gauge->imperfections, desc_.seed + kGaugeSeedOffset);
  }
  const Model& model = plant.model();
  for (const EncoderSpec& e : desc_.encoders) {
    const auto id = model.jointId(e.joint);
    if (!id) throw PlantError("encoder '" + e.joint + "': no such joint in model '" + model.name() + "'");
    if (!model.joint(*id).isOneDof())
      throw PlantError("encoder '" + e.joint + "': expected a revolute or prismatic joint");
    encoder_q_.push_back(model.joint(*id).idx_q);
  }
}

void Instruments::sample(Plant& plant, double t, ConstVectorRef q, ConstVectorRef v, Measurement& out) {
  sample(t, has_sensor_ ? plant.sensorWrench(q, v) : Wrench6::Zero(), q, out);
}

void Instruments::sample(double t, const Wrench6& truth, ConstVectorRef q, Measurement& out) {
  out.t = t;
  if (has_sensor_) {
    out.wrench = wrench_.sample(t, truth);
    if (gauge_) out.gauge_voltages = gauge_->sample(t, truth);
  }
  out.joint_positions.resize(static_cast<Eigen::Index>(encoder_q_.size()));
  for (std::size_t k = 0; k < encoder_q_.size(); ++k) try {
      const EncoderSpec& e = desc_.encoders[k];
      const double position = q[encoder_q_[k]];
      out.joint_positions[static_cast<Eigen::Index>(k)] = e.exact ? position : e.encoder.reading(position);
    } catch (const std::domain_error& e) {
      throw InstrumentRangeError("encoder on '" + desc_.encoders[k].joint + "': " + e.what(),
                                 desc_.encoders[k].joint);
    }
}

void Instruments::reset() {
  wrench_.reset();
  if (gauge_) gauge_->reset();
}

}  // namespace freefloat
