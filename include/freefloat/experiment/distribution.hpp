#pragma once
// The Monte Carlo campaign's random draws (docs/montecarlo.md): the distributions a testbed
// team states its uncertainties in, each sampled by its inverse CDF from one uniform number,
// and a counter-based stream, so that a draw depends on (campaign seed, run, name) only: any
// run can be re-run alone, on any machine, and adding a variable leaves the others' draws.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace freefloat {

struct Distribution {
  enum class Kind { Normal, Uniform, LogNormal };
  Kind kind = Kind::Normal;
  /// Normal: mean, standard deviation. Uniform: min, max. LogNormal: median, σ of ln x.
  double a = 0.0, b = 1.0;
  /// Truncation: draws outside [lower, upper] are not made (the CDF is renormalised on it).
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();

  /// The value at cumulative probability u in (0, 1) of the (truncated) distribution.
  [[nodiscard]] double quantile(double u) const;
  /// The untruncated distribution's probability of [lower, upper]: a file's truncation that
  /// leaves almost nothing is an error, not a run of the tails.
  [[nodiscard]] double mass() const;
  /// "normal(mean 1, std 0.05) in [0.9, 1.1]": what a report says was drawn.
  [[nodiscard]] std::string describe() const;
};

/// Φ(x), the standard normal CDF.
double normalCdf(double x);
/// Φ⁻¹(p) for p in (0, 1), to a few ulps (a rational first guess, refined by one Halley step).
double normalQuantile(double p);
/// Student's t quantile t_{p, ν} (Cornish-Fisher to 1/ν⁴ about Φ⁻¹(p); within 0.1 % for ν >= 5);
/// the confidence intervals of the means.
double studentQuantile(double p, double dof);

/// SplitMix64's finaliser: a bijection of 64-bit words that mixes every bit.
std::uint64_t mix64(std::uint64_t x);
/// FNV-1a of a name: the stream a variable's key draws from.
std::uint64_t nameHash(std::string_view name);
/// The seed of stream `stream` of run `run` of a campaign seeded `seed`.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t run, std::uint64_t stream);
/// A uniform number in (0, 1) from a stream seed: the top 53 bits, centred in their cell.
double uniformOpen(std::uint64_t stream_seed);

}  // namespace freefloat
