// The vectorised sin/cos of CRBA's joint angles against libm.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../../src/multibody/sin_cos.hpp"

namespace freefloat {
namespace {

TEST(SinCosArray, AgreesWithLibmOnEveryQuadrantAndFallsBackBeyondItsRange) {
  std::mt19937_64 rng(3);
  std::vector<double> x;
  for (const double range : {0.5, 4.0, 40.0, 1.0e3, 9.0e4}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 20000; ++i) x.push_back(u(rng));
  }
  for (int k = -40; k <= 40; ++k) {  // quadrant boundaries, where the reduction cancels
    const double b = k * M_PI / 4.0;
    x.insert(x.end(), {b, std::nextafter(b, 1.0e9), std::nextafter(b, -1.0e9), b + 1.0e-9});
  }
  x.insert(x.end(), {0.0, -0.0, 1.0e-300, 2.0e5, -3.0e7, 1.0e300, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()});
  std::vector<double> s(x.size()), c(x.size());
  detail::sinCosArray(x.data(), static_cast<int>(x.size()), s.data(), c.data());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double S = std::sin(x[i]), C = std::cos(x[i]);
    if (std::isnan(S)) {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i])) << x[i];
      continue;
    }
    // Two ulps of 1: what a rotation built from them can tell apart.
    EXPECT_NEAR(s[i], S, 4.5e-16) << x[i];
    EXPECT_NEAR(c[i], C, 4.5e-16) << x[i];
  }
}

}  // namespace
}  // namespace freefloat
