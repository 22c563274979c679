#pragma once
// Internal: sin and cos of a whole vector at once. libm's sincos is a call per angle with
// branches on the argument's size (a sixth of CRBA's instructions); this loop vectorises.
#include <cmath>
#include <cstdint>

#include "freefloat/multibody/joint.hpp"

namespace freefloat::detail {

/// Arguments up to this size take the vector path (Cody-Waite reduction exact for |k| < 2^20).
inline constexpr double kSinCosVectorLimit = 1.0e5;

/// s_i = sin x_i, c_i = cos x_i within about an ulp: x = k π/2 + r with π/2 in three 33-bit
/// parts (fdlibm's __rem_pio2 medium case), fdlibm's kernel polynomials on |r| ≤ π/4, then the
/// quadrant k mod 4 swaps and negates. Larger or non-finite arguments go to libm.
inline void sinCosArray(const double* x, int n, double* s, double* c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00, kPio2_2 = 6.07710050630396597660e-11,
                   kPio2_3 = 2.02226624871116645580e-21;
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  bool any_large = false;
  for (int i = 0; i < n; ++i) {
    const bool large = !(std::abs(x[i]) <= kSinCosVectorLimit);  // NaN too
    any_large |= large;
    const double xi = large ? 0.0 : x[i];
    const double k = std::nearbyint(xi * kTwoOverPi);
    const double r = ((xi - k * kPio2_1) - k * kPio2_2) - k * kPio2_3;
    const double z = r * r;
    const double sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    const double cr = 1.0 - (0.5 * z - z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
    const auto quadrant = static_cast<std::int32_t>(k);
    const bool odd = (quadrant & 1) != 0;
    const double sv = odd ? cr : sr, cv = odd ? sr : cr;
    s[i] = (quadrant & 2) != 0 ? -sv : sv;
    c[i] = ((quadrant + 1) & 2) != 0 ? -cv : cv;
  }
  if (!any_large) return;
  for (int i = 0; i < n; ++i)
    if (!(std::abs(x[i]) <= kSinCosVectorLimit)) sinCos(x[i], s[i], c[i]);
}

}  // namespace freefloat::detail
