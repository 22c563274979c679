#include "freefloat/experiment/envelope.hpp"

#include <algorithm>
#include <cmath>

namespace freefloat {

MatrixX minMaxEnvelope(const MatrixX& series, int buckets) {
  const Eigen::Index n = series.rows(), cols = series.cols();
  if (buckets < 1 || n <= 2 * static_cast<Eigen::Index>(buckets) + 2 || cols < 1) return series;
  const double t0 = series(0, 0), span = series(n - 1, 0) - t0;
  if (!(span > 0.0)) return series;
  const auto bucketOf = [&](Eigen::Index i) {
    const auto b = static_cast<int>(std::floor((series(i, 0) - t0) / span * buckets));
    return std::clamp(b, 0, buckets - 1);
  };
  MatrixX out(2 * buckets + 2, cols);
  Eigen::Index m = 0;
  out.row(m++) = series.row(0);
  // The first and last samples stand alone, so buckets cover the samples between them.
  for (Eigen::Index begin = 1; begin < n - 1;) {
    const int b = bucketOf(begin);
    Eigen::Index end = begin + 1;
    while (end < n - 1 && bucketOf(end) == b) ++end;
    out(m, 0) = series(begin, 0);
    out(m + 1, 0) = series(end - 1, 0);
    for (Eigen::Index c = 1; c < cols; ++c) {
      Eigen::Index lo = begin, hi = begin;
      for (Eigen::Index i = begin + 1; i < end; ++i) {
        if (series(i, c) < series(lo, c)) lo = i;
        if (series(i, c) > series(hi, c)) hi = i;
      }
      out(m, c) = series(std::min(lo, hi), c);
      out(m + 1, c) = series(std::max(lo, hi), c);
    }
    m += 2;
    begin = end;
  }
  out.row(m++) = series.row(n - 1);
  out.conservativeResize(m, cols);
  return out;
}

}  // namespace freefloat
