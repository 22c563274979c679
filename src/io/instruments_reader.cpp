#include "freefloat/io/instruments_reader.hpp"

#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace freefloat {

namespace {

Vector6 nonNegative6(const ConfigReader& r, const char* unit) {
  const auto x = r.numbers(6);
  Vector6 v;
  for (int k = 0; k < 6; ++k) {
    if (x[static_cast<std::size_t>(k)] < 0.0)
      throw r.error("has a negative entry", std::string("6 numbers >= 0 ") + unit);
    v[k] = x[static_cast<std::size_t>(k)];
  }
  return v;
}

Vector6 any6(const ConfigReader& r) {
  const auto x = r.numbers(6);
  Vector6 v;
  for (int k = 0; k < 6; ++k) v[k] = x[static_cast<std::size_t>(k)];
  return v;
}

}  // namespace

void readChannelImperfections(const ConfigReader& r, ChannelImperfections& c, Vector3& misalignment,
                              const char* unit, std::initializer_list<const char*> also) {
  std::vector<const char*> keys{"noise",      "bias",    "drift",       "saturation",
                                "resolution", "latency", "misalignment"};
  keys.insert(keys.end(), also.begin(), also.end());
  r.expectKeys(std::span<const char* const>(keys));
  if (auto x = r.optional("noise")) c.noise_sigma = nonNegative6(*x, unit);
  if (auto x = r.optional("bias")) c.bias = any6(*x);
  if (auto x = r.optional("drift")) c.drift_rate = any6(*x);
  if (auto x = r.optional("saturation")) c.saturation = nonNegative6(*x, unit);
  if (auto x = r.optional("resolution")) c.resolution = nonNegative6(*x, unit);
  if (auto x = r.optional("latency")) {
    const double n = x->number(0.0, kMaxLatencySamples, "samples");
    if (n != std::floor(n)) throw x->error("is not a whole number of samples", "an integer >= 0");
    c.latency_samples = static_cast<int>(n);
  }
  if (auto x = r.optional("misalignment")) {
    const auto rpy = x->numbers(3);
    misalignment = {rpy[0], rpy[1], rpy[2]};
  }
}

}  // namespace freefloat
