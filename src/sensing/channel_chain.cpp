#include "freefloat/sensing/channel_chain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace freefloat {
namespace {

void requireChannels(const Vector6& x, const char* field, bool non_negative) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(x[i]) || (non_negative && x[i] < 0.0))
      throw std::invalid_argument(
          "ChannelImperfections: " + std::string(field) + "[" + std::to_string(i) +
          "] = " + std::to_string(x[i]) +
          (non_negative ? ", expected a finite value >= 0" : ", expected a finite value"));
  }
}

}  // namespace

void validate(const ChannelImperfections& imp) {
  requireChannels(imp.noise_sigma, "noise_sigma", true);
  requireChannels(imp.bias, "bias", false);
  requireChannels(imp.drift_rate, "drift_rate", false);
  requireChannels(imp.saturation, "saturation", true);
  requireChannels(imp.resolution, "resolution", true);
  if (imp.latency_samples < 0 || imp.latency_samples > kMaxLatencySamples)
    throw std::invalid_argument(
        "ChannelImperfections: latency_samples = " + std::to_string(imp.latency_samples) + ", expected 0.." +
        std::to_string(kMaxLatencySamples));
}

ChannelChain::ChannelChain(const ChannelImperfections& imperfections, std::uint64_t seed)
    : imperfections_(imperfections), seed_(seed), rng_(seed) {
  validate(imperfections_);
  delay_line_.assign(static_cast<std::size_t>(imperfections_.latency_samples), Vector6::Zero());
}

void ChannelChain::reset() {
  rng_.seed(seed_);
  normal_.reset();
  head_ = 0;
  primed_ = false;
}

Vector6 ChannelChain::process(double t, const Vector6& x) {
  const ChannelImperfections& p = imperfections_;
  Vector6 r = x + p.bias + p.drift_rate * t;
  // Six draws every sample, noisy channel or not, so one channel's σ never shifts another's stream.
  for (int i = 0; i < 6; ++i) r[i] += p.noise_sigma[i] * normal_(rng_);
  for (int i = 0; i < 6; ++i) {
    if (p.saturation[i] > 0.0) r[i] = std::clamp(r[i], -p.saturation[i], p.saturation[i]);
    if (p.resolution[i] > 0.0) r[i] = p.resolution[i] * std::round(r[i] / p.resolution[i]);
  }
  if (delay_line_.empty()) return r;
  if (!primed_) {  // before n readings exist, the first one stands in for the missing ones
    for (Vector6& slot : delay_line_) slot = r;
    primed_ = true;
  }
  Vector6 out = delay_line_[head_];
  delay_line_[head_] = r;
  head_ = head_ + 1 == delay_line_.size() ? 0 : head_ + 1;
  return out;
}

}  // namespace freefloat
