#pragma once
/// @file Order statistics and moments of plain samples (the quality report, the benchmarks,
/// the Shelf evaluation): one implementation of each.

#include <vector>

namespace tcap {

/// The q-quantile (q in [0, 1]) of `values` with linear interpolation between order
/// statistics (q = 0.5 is the median); NaN when `values` is empty.
/// @throws std::invalid_argument when q is outside [0, 1].
double Quantile(std::vector<double> values, double q);

/// The median of `values`; NaN when empty.
inline double Median(std::vector<double> values) { return Quantile(std::move(values), 0.5); }

/// The arithmetic mean; NaN when empty.
double Mean(const std::vector<double>& values);

/// The population standard deviation sqrt(mean((v - mean)^2)); NaN when empty. The
/// population form (not n - 1) so that a track sampled at a few frames reports the spread
/// of those frames, not an estimate for unseen ones.
double StandardDeviation(const std::vector<double>& values);

}  // namespace tcap
