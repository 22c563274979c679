#pragma once
// The acquisition chain of six channels: what happens to a signal between the physical
// quantity and the number a control station receives. Shared by the wrench path (N, N·m)
// and the strain-gauge path (V); the unit of every field is the unit of the channels.
#include <cstdint>
#include <random>
#include <vector>

#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// Imperfections of six channels, each off (zero) by default. They act in this order on
/// the sample made at time t: bias + drift·t, then noise, then saturation, then quantisation
/// (an ADC clamps, then rounds), then latency delays the finished reading.
struct ChannelImperfections {
  Vector6 noise_sigma = Vector6::Zero();  ///< σ of white Gaussian noise, per channel
  Vector6 bias = Vector6::Zero();         ///< constant offset, per channel
  Vector6 drift_rate = Vector6::Zero();   ///< offset growth per second, per channel (unit/s)
  Vector6 saturation = Vector6::Zero();   ///< |reading| clamps at this limit; 0 = no clamp
  Vector6 resolution = Vector6::Zero();   ///< rounds to the nearest multiple; 0 = no rounding
  int latency_samples = 0;                ///< reading returned at sample k is the one made at k − n
};

/// The largest latency a chain accepts, in samples: bounds the ring buffer it allocates.
inline constexpr int kMaxLatencySamples = 1 << 20;

/// Throws std::invalid_argument naming the field and channel if a value is not finite,
/// a σ, limit or resolution is negative, or the latency is outside [0, kMaxLatencySamples].
void validate(const ChannelImperfections& imperfections);

/// One instance per sensor: its noise stream is fixed by the seed, its latency buffer is
/// allocated once here, so process() never allocates.
class ChannelChain {
 public:
  ChannelChain(const ChannelImperfections& imperfections, std::uint64_t seed);

  /// The reading of one sample of `x` made at time t (s). Call once per sample, in order.
  Vector6 process(double t, const Vector6& x);

  /// Back to the state right after construction: same seed, empty latency buffer.
  void reset();

  [[nodiscard]] const ChannelImperfections& imperfections() const { return imperfections_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

 private:
  ChannelImperfections imperfections_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Vector6> delay_line_;  // latency_samples slots; the oldest is at head_
  std::size_t head_ = 0;
  bool primed_ = false;  // the delay line has been filled with the first reading
};

}  // namespace freefloat
