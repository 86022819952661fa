#pragma once
/// @file stats.hpp
/// The statistics a campaign reports: percentiles, the Wilson score interval of a success rate,
/// McNemar's exact test on paired outcomes. Plain functions of plain numbers.

#include <utility>
#include <vector>

namespace sim::campaign {

/// Linear-interpolation percentile (p in [0, 100]) of `v` (any order); NaN for an empty vector.
double percentile(std::vector<double> v, double p);

/// The 95 % Wilson score interval of `successes` out of `n` trials: {low, high}; {0, 1} for n = 0.
std::pair<double, double> wilson95(int successes, int n);

/// Two-sided exact McNemar p-value for the discordant pairs: `b` runs where only the first
/// configuration succeeded, `c` where only the second did (binomial test of b against
/// Bin(b + c, 1/2)); 1 when b + c = 0.
double mcnemar_exact_p(int b, int c);

/// Counts of `v` in `bins` equal bins over [lo, hi); values outside land in the first or last.
std::vector<int> histogram(const std::vector<double>& v, double lo, double hi, int bins);

}  // namespace sim::campaign
