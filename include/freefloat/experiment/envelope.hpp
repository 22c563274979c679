#pragma once
// A figure shows a few hundred pixel columns; a 600 s series at 100 Hz has 60 000 samples, and
// drawn whole it is a megabyte-sized solid band. The envelope keeps what a column can show:
// each bucket's least and greatest value per column, so that spikes stay visible.
#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// The buckets of the campaigns' figures' envelopes: about a pixel column each (their plot areas
/// are 87 % of 900 px wide). A trace is then at most 1602 points, 25 kB of SVG path.
inline constexpr int kFigureBuckets = 800;

/// The min/max envelope of `series` (one sample a row, column 0 the time, ascending; the other
/// columns values) over `buckets` equal spans of time: the first and the last sample, and
/// between them two rows per bucket that has samples, at the bucket's first and last time,
/// holding each column's least and greatest value over the bucket (the one reached first in
/// the first row, so that a ramp stays a ramp). At most 2 buckets + 2 rows; a series that
/// short (or with buckets < 1) is returned as it is.
MatrixX minMaxEnvelope(const MatrixX& series, int buckets = kFigureBuckets);

}  // namespace freefloat
