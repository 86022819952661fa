// Geometry: separating axes, footprints, polyline simplification.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/io/geometry.hpp"

namespace sim {
namespace {

using planner::kPi;

TEST(Collision, SeparatingAxes) {
  const OrientedBox a{0, 0, 0, 4, 2};
  EXPECT_TRUE(overlap(a, {3.9, 0, 0, 4, 2}));
  EXPECT_FALSE(overlap(a, {4.1, 0, 0, 4, 2}));
  // Rotated by 45 degrees: its corner reaches sqrt(2) * 1 = 1.41 from its centre.
  EXPECT_FALSE(overlap(a, {3.5, 0, kPi / 4, 2, 2}));
  EXPECT_TRUE(overlap(a, {3.3, 0, kPi / 4, 2, 2}));
  // Corner to corner along the diagonal: no overlap although the bounding circles overlap.
  EXPECT_FALSE(overlap(a, {4.2, 2.2, 0, 4, 2}));
  EXPECT_NEAR(distance(a, {6.0, 0, 0, 4, 2}), 2.0, 1e-12);
  EXPECT_NEAR(distance(a, {4.2, 2.2, 0, 4, 2}), std::hypot(0.2, 0.2), 1e-12);
  EXPECT_EQ(distance(a, {1, 1, 0.3, 4, 2}), 0.0);
}

TEST(Footprint, FromTheRearAxle) {
  planner::VehicleParams v;
  const OrientedBox b = footprint({10, 5, kPi / 2, 0, 0, 0}, v);
  EXPECT_NEAR(b.x, 10.0, 1e-12);
  EXPECT_NEAR(b.y, 5.0 + v.rear_axle_to_center(), 1e-12);
  EXPECT_DOUBLE_EQ(b.length, v.length);
}

TEST(SimplifyPolyline, DropsStraightRunsAndKeepsArcsWithinTheTolerance) {
  // A straight run of 100 points, a quarter circle of radius 3 m sampled every 0.1 m, and a
  // second straight run.
  planner::Polyline2 pts;
  for (int i = 0; i < 100; ++i) pts.push_back({0.1 * i, 0.0});
  const int arc = 47;
  for (int i = 0; i <= arc; ++i) {
    const double a = 0.5 * planner::kPi * i / arc;
    pts.push_back({10.0 + 3.0 * std::sin(a), 3.0 - 3.0 * std::cos(a)});
  }
  for (int i = 1; i <= 50; ++i) pts.push_back({13.0, 3.0 + 0.1 * i});
  const double tol = 1e-4;
  const planner::Polyline2 s = simplify_polyline(pts, tol);
  EXPECT_EQ(s.front().x, pts.front().x);
  EXPECT_EQ(s.back().y, pts.back().y);
  EXPECT_LT(s.size(), static_cast<size_t>(arc + 4));  // the straight runs went
  // The arc stays: over two of its steps it bulges 1.7 mm from the chord.
  EXPECT_GT(s.size(), static_cast<size_t>(arc / 2));
  for (const auto& p : pts) {
    double d = INFINITY;
    for (size_t i = 0; i + 1 < s.size(); ++i)
      d = std::min(d, point_segment_distance(p, s[i], s[i + 1]));
    EXPECT_LE(d, tol + 1e-12);
  }
  EXPECT_EQ(simplify_polyline({{0, 0}, {1, 1}}, tol).size(), 2u);
  EXPECT_TRUE(simplify_polyline({}, tol).empty());
}

}  // namespace
}  // namespace sim
