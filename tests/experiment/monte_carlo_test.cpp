// The Monte Carlo campaign's pieces (docs/montecarlo.md): the normal and Student quantiles
// against tabulated values, the distributions' truncation, the streams' statistics, the
// summary statistics, and which runs a shard holds.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "freefloat/experiment/distribution.hpp"
#include "freefloat/experiment/monte_carlo.hpp"
#include "freefloat/experiment/monte_carlo_report.hpp"

namespace freefloat {
namespace {

// Φ⁻¹ inverts Φ to rounding over the whole range, the tails included (Φ is evaluated by erfc,
// good to a few ulps; one Halley step from a 1e-9 guess leaves ~1e-16 relative).
TEST(MonteCarloDistribution, NormalQuantileInvertsTheCdf) {
  for (const double p : {1e-15, 1e-9, 1e-4, 0.02, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97575, 0.999})
    EXPECT_NEAR(normalCdf(normalQuantile(p)), p, 1e-14 * p) << p;
  // The upper tail on the complement: 1 − Φ(x) of the quantile of 1 − 1e-12.
  EXPECT_NEAR(0.5 * std::erfc(normalQuantile(1.0 - 1e-12) / std::sqrt(2.0)), 1e-12, 1e-4 * 1e-12);
  EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-16);
  EXPECT_THROW(static_cast<void>(normalQuantile(0.0)), std::invalid_argument);
}

// Student's t_{0.975, ν} from the tables (to 7 digits): Cornish-Fisher's series is within 0.1 %
// from ν = 5 and converges as 1/ν⁵.
TEST(MonteCarloDistribution, StudentQuantileMatchesTables) {
  EXPECT_NEAR(studentQuantile(0.975, 5), 2.570582, 2.570582 * 1e-3);
  EXPECT_NEAR(studentQuantile(0.975, 10), 2.228139, 2.228139 * 1e-4);
  EXPECT_NEAR(studentQuantile(0.975, 30), 2.042272, 2.042272 * 1e-6);
  EXPECT_NEAR(studentQuantile(0.975, 999), 1.962341, 1e-6);
}

TEST(MonteCarloDistribution, QuantilesStayInTheirTruncation) {
  const Distribution n{.kind = Distribution::Kind::Normal, .a = 1.0, .b = 0.05, .lower = 0.95, .upper = 1.2};
  EXPECT_NEAR(n.quantile(1e-12), 0.95, 1e-9);
  EXPECT_NEAR(n.quantile(1.0 - 1e-12), 1.2, 1e-6);
  // The median of the truncated normal: Φ at it is halfway between Φ(lower) and Φ(upper).
  const double lo = normalCdf(-1.0), hi = normalCdf(4.0);
  EXPECT_NEAR(normalCdf((n.quantile(0.5) - 1.0) / 0.05), 0.5 * (lo + hi), 1e-14);
  EXPECT_NEAR(n.mass(), hi - lo, 1e-15);
  const Distribution u{.kind = Distribution::Kind::Uniform, .a = -2.0, .b = 2.0};
  EXPECT_DOUBLE_EQ(u.quantile(0.25), -1.0);
  const Distribution l{.kind = Distribution::Kind::LogNormal, .a = 2.0, .b = 0.3};
  EXPECT_NEAR(l.quantile(0.5), 2.0, 1e-15);
  EXPECT_NEAR(l.quantile(normalCdf(1.0)), 2.0 * std::exp(0.3), 1e-13);
}

// Draws from different streams are independent uniforms: over n = 20000 streams the mean is
// 1/2 and the variance 1/12 within 5 standard errors (σ/√n; the variance's via its 4th moment,
// 1/80 − 1/144), and neighbouring runs are uncorrelated (|r| < 5/√n).
TEST(MonteCarloDistribution, StreamsAreUniformAndIndependent) {
  constexpr int n = 20000;
  double sum = 0.0, sq = 0.0, cross = 0.0;
  std::vector<double> u(n);
  for (int k = 0; k < n; ++k) u[k] = uniformOpen(streamSeed(7, static_cast<std::uint64_t>(k), nameHash("x")));
  for (int k = 0; k < n; ++k) {
    ASSERT_GT(u[k], 0.0);
    ASSERT_LT(u[k], 1.0);
    sum += u[k];
    sq += (u[k] - 0.5) * (u[k] - 0.5);
    if (k > 0) cross += (u[k] - 0.5) * (u[k - 1] - 0.5);
  }
  EXPECT_NEAR(sum / n, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(sq / n, 1.0 / 12.0, 5.0 * std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / n));
  EXPECT_LT(std::abs(cross / (n - 1) * 12.0), 5.0 / std::sqrt(n));
  // Another name, or another seed, is another stream.
  EXPECT_NE(uniformOpen(streamSeed(7, 3, nameHash("x"))), uniformOpen(streamSeed(7, 3, nameHash("y"))));
  EXPECT_NE(uniformOpen(streamSeed(7, 3, nameHash("x"))), uniformOpen(streamSeed(8, 3, nameHash("x"))));
}

TEST(MonteCarloStatistics, MomentsPercentilesAndInterval) {
  const ValueStats s = valueStats({5, 1, 4, 2, 3});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.p50, 3.0);
  EXPECT_NEAR(s.p05, 1.2, 1e-15);  // type 7: 1 + 0.05·4·(2 − 1)
  EXPECT_NEAR(s.p95, 4.8, 1e-15);
  EXPECT_NEAR(s.ci95, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 2e-3);  // t_{0.975, 4}
  EXPECT_EQ(valueStats({}).n, 0);
  EXPECT_DOUBLE_EQ(valueStats({2.0}).ci95, 0.0);
}

TEST(MonteCarloShards, EveryRunInExactlyOneShard) {
  EXPECT_EQ(shardRuns(10, 2, 3), (std::vector<int>{2, 5, 8}));
  std::multiset<int> all;
  for (int i = 1; i <= 7; ++i)
    for (int k : shardRuns(23, i, 7)) all.insert(k);
  ASSERT_EQ(all.size(), 23U);
  for (int k = 1; k <= 23; ++k) EXPECT_EQ(all.count(k), 1U) << k;
  EXPECT_TRUE(shardRuns(2, 3, 3).empty());
  EXPECT_THROW(static_cast<void>(shardRuns(5, 0, 3)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(shardRuns(5, 4, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace freefloat
