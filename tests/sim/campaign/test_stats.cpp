// Campaign statistics against values computed by hand or from their textbook definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/campaign/stats.hpp"

namespace sc = sim::campaign;

TEST(Stats, PercentileInterpolatesLinearly) {
  EXPECT_DOUBLE_EQ(sc::percentile({4, 1, 3, 2}, 50), 2.5);
  EXPECT_DOUBLE_EQ(sc::percentile({4, 1, 3, 2}, 0), 1.0);
  EXPECT_DOUBLE_EQ(sc::percentile({4, 1, 3, 2}, 100), 4.0);
  EXPECT_DOUBLE_EQ(sc::percentile({10, 20}, 90), 19.0);
  EXPECT_TRUE(std::isnan(sc::percentile({}, 50)));
}

// Wilson: (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), z = 1.95996.
TEST(Stats, WilsonIntervalMatchesTheClosedForm) {
  const auto a = sc::wilson95(8, 10);
  EXPECT_NEAR(a.first, 0.4901625, 1e-6);
  EXPECT_NEAR(a.second, 0.9433178, 1e-6);
  const auto b = sc::wilson95(0, 10);
  EXPECT_NEAR(b.first, 0.0, 1e-12);
  EXPECT_NEAR(b.second, 0.2775328, 1e-6);
  const auto c = sc::wilson95(10, 10);
  EXPECT_NEAR(c.first, 0.7224672, 1e-6);
  EXPECT_NEAR(c.second, 1.0, 1e-12);
  const auto d = sc::wilson95(0, 0);
  EXPECT_EQ(d.first, 0.0);
  EXPECT_EQ(d.second, 1.0);
}

// Exact McNemar: p = 2 P(X <= min(b, c)), X ~ Bin(b + c, 1/2), capped at 1.
TEST(Stats, McNemarExactIsTheBinomialTail) {
  EXPECT_DOUBLE_EQ(sc::mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(sc::mcnemar_exact_p(0, 5), 2.0 / 32.0, 1e-12);
  EXPECT_NEAR(sc::mcnemar_exact_p(9, 1), 2.0 * (1.0 + 10.0) / 1024.0, 1e-12);
  EXPECT_NEAR(sc::mcnemar_exact_p(3, 3), 1.0, 1e-12);
  // 2 * sum_{i<=20} C(100, i) / 2^100 = 1.1159e-9 (computed independently).
  EXPECT_NEAR(sc::mcnemar_exact_p(20, 80) / 1.1159e-9, 1.0, 1e-3);
}

TEST(Stats, HistogramClampsToTheEndBins) {
  const auto h = sc::histogram({-1, 0, 0.5, 1, 2.9, 3, 10}, 0, 3, 3);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0], 3);  // -1 (clamped), 0, 0.5
  EXPECT_EQ(h[1], 1);  // 1
  EXPECT_EQ(h[2], 3);  // 2.9, 3 and 10 (clamped)
}
