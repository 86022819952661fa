#include "sim/campaign/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim::campaign {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double r = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(r));
  const size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (r - static_cast<double>(i)) * (v[j] - v[i]);
}

std::pair<double, double> wilson95(int successes, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054;  // the 97.5 % quantile of the standard normal
  const double p = static_cast<double>(successes) / n;
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mcnemar_exact_p(int b, int c) {
  const int n = b + c;
  if (n <= 0) return 1.0;
  const int k = std::min(b, c);
  // P(X <= k) for X ~ Bin(n, 1/2), summed in log space so that large n do not overflow.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    const double log_term =
        std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0);
    tail += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * tail);
}

std::vector<int> histogram(const std::vector<double>& v, double lo, double hi, int bins) {
  std::vector<int> h(std::max(bins, 1), 0);
  const double w = (hi - lo) / h.size();
  for (double x : v) {
    int b = w > 0 ? static_cast<int>(std::floor((x - lo) / w)) : 0;
    b = std::clamp(b, 0, static_cast<int>(h.size()) - 1);
    ++h[b];
  }
  return h;
}

}  // namespace sim::campaign
