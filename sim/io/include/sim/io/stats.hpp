#pragma once
/// @file stats.hpp
/// Small order statistics for latency and iteration figures.

#include <algorithm>
#include <cmath>
#include <vector>

namespace sim {

/// Percentile by linear interpolation between closest ranks (p in [0, 100]); NaN when empty.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = p / 100.0 * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

inline double max_of(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

}  // namespace sim
