// Path geometry: the indexed projection (with and without hints) against the linear scan, arcs
// against the exact circle, degenerate input, and the safety of the corridor smoothing.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/builtin_problems.hpp"
#include "planner/corridor.hpp"
#include "planner/polyline.hpp"

namespace planner {
namespace {

using planner::kPi;

// Independent reference: distance from p to segment ab.
double seg_dist(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t =
      std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

double raw_distance(const Polyline2& pts, Point2 p) {
  double d = INFINITY;
  for (size_t k = 0; k + 1 < pts.size(); ++k) d = std::min(d, seg_dist(p, pts[k], pts[k + 1]));
  return d;
}

Polyline2 random_walk(std::mt19937& rng, int n, double step) {
  std::uniform_real_distribution<double> turn(-0.6, 0.6), len(0.2 * step, step);
  Polyline2 pts{{0.0, 0.0}};
  double h = 0.0;
  for (int k = 1; k < n; ++k) {
    h += turn(rng);
    const double l = len(rng);
    pts.push_back({pts.back().x + l * std::cos(h), pts.back().y + l * std::sin(h)});
  }
  return pts;
}

TEST(Projection, IndexAgreesWithLinearScanOnRandomPolylines) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> q(-30.0, 60.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Polyline2 pts = random_walk(rng, 200, 1.5);
    const Polyline poly(pts, true);
    ASSERT_TRUE(poly.has_index());
    for (int k = 0; k < 300; ++k) {
      const Point2 p{q(rng), q(rng)};
      const Projection a = poly.project(p, ProjectionMethod::kIndex);
      const Projection b = poly.project(p, ProjectionMethod::kLinear);
      ASSERT_NEAR(a.dist, b.dist, 1e-9) << "trial " << trial << " query " << k;
      ASSERT_NEAR(a.s, b.s, 1e-6);
      // The unsigned distance equals the distance to the nearest segment (ends extended aside).
      const double ref = raw_distance(pts, p);
      ASSERT_LE(std::abs(a.dist), ref + 1e-9);
    }
  }
}

// A hint only shortens the search: from any starting segment (the true one's neighbour, a far
// one, one out of range) the nearest segment is the linear scan's, on winding walks that come
// back near themselves (where walking downhill from the hint ends in a local minimum).
TEST(Projection, HintsNeverChangeTheNearestSegment) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> q(-30.0, 60.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Polyline2 pts = random_walk(rng, 300, 1.5);
    const Polyline poly(pts, true);
    std::uniform_int_distribution<int> any(-5, poly.num_segments() + 5);
    for (int k = 0; k < 300; ++k) {
      const Point2 p{q(rng), q(rng)};
      const int truth = poly.nearest_segment(p, ProjectionMethod::kLinear);
      const double d_truth = seg_dist(p, pts[truth], pts[truth + 1]);
      for (int hint : {any(rng), any(rng), truth + 1, truth - 3, 0, poly.num_segments() - 1}) {
        const int got = poly.nearest_segment(p, ProjectionMethod::kIndex, hint);
        ASSERT_GE(got, 0);
        ASSERT_LT(got, poly.num_segments());
        ASSERT_NEAR(seg_dist(p, pts[got], pts[got + 1]), d_truth, 1e-12)
            << "trial " << trial << " query " << k << " hint " << hint;
        ASSERT_NEAR(poly.project(p, ProjectionMethod::kIndex, hint).dist,
                    poly.project(p, ProjectionMethod::kLinear).dist, 1e-9);
      }
    }
  }
}

TEST(Projection, IndexAgreesWithLinearScanOnSmoothedPaths) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> q(-10.0, 40.0);
  for (int trial = 0; trial < 10; ++trial) {
    const Polyline2 pts = random_walk(rng, 40, 2.0);
    const SmoothedPath sp = smooth_reference(pts, SmoothingOptions{});
    const Polyline path(sp.elements, 0.1, true);
    for (int k = 0; k < 300; ++k) {
      const Point2 p{q(rng), q(rng)};
      ASSERT_NEAR(path.project(p, ProjectionMethod::kIndex).dist,
                  path.project(p, ProjectionMethod::kLinear).dist, 1e-9);
    }
  }
}

TEST(Projection, ArcDistanceIsTheCircleDistance) {
  // A quarter circle of radius 20 around the origin, as a single arc element.
  const double R = 20.0;
  PathElement arc;
  arc.a = {R, 0.0};
  arc.b = {0.0, R};
  arc.length = 0.5 * kPi * R;
  arc.kappa = 1.0 / R;
  arc.heading_a = 0.5 * kPi;
  const Polyline path({arc}, 0.1, true);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ang(0.05, 0.5 * kPi - 0.05), rad(12.0, 28.0);
  for (int k = 0; k < 200; ++k) {
    const double t = ang(rng), r = rad(rng);
    const Point2 p{r * std::cos(t), r * std::sin(t)};
    const Projection pr = path.project(p, ProjectionMethod::kIndex);
    EXPECT_NEAR(pr.dist, R - r, 1e-9);  // left of a left turn is towards the centre
    EXPECT_NEAR(pr.heading, 0.5 * kPi + t, 1e-9);
    EXPECT_NEAR(pr.s, R * t, 1e-9);
    EXPECT_NEAR(pr.curvature, 1.0 / R, 1e-12);
  }
}

TEST(Projection, ExtendsTheEndSegments) {
  const Polyline poly({{0, 0}, {10, 0}}, true);
  const Projection before = poly.project({-5.0, 2.0}, ProjectionMethod::kIndex);
  EXPECT_DOUBLE_EQ(before.dist, 2.0);
  EXPECT_DOUBLE_EQ(before.s, -5.0);
  const Projection after = poly.project({15.0, -3.0}, ProjectionMethod::kIndex);
  EXPECT_DOUBLE_EQ(after.dist, -3.0);
  EXPECT_DOUBLE_EQ(after.s, 15.0);
}

TEST(Projection, SignedDistanceAroundACorner) {
  // Left turn of 90 degrees at (10, 0). Outside the corner the nearest point is the vertex.
  const Polyline poly({{0, 0}, {10, 0}, {10, 10}}, true);
  const Projection out = poly.project({12.0, -2.0}, ProjectionMethod::kIndex);
  EXPECT_TRUE(out.at_vertex);
  EXPECT_NEAR(out.dist, -std::hypot(2.0, 2.0), 1e-12);  // right of the path
  const Projection in = poly.project({8.0, 1.0}, ProjectionMethod::kIndex);
  EXPECT_NEAR(in.dist, 1.0, 1e-12);
}

TEST(Polyline, RejectsDegenerateInput) {
  EXPECT_THROW(Polyline(Polyline2{}), std::invalid_argument);
  EXPECT_THROW(Polyline(Polyline2{{1, 1}}), std::invalid_argument);
  EXPECT_THROW(Polyline(Polyline2{{1, 1}, {1, 1}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(Polyline(Polyline2{{0, 0}, {NAN, 1}}), std::invalid_argument);
  EXPECT_THROW(Polyline(Polyline2{{0, 0}, {INFINITY, 1}}), std::invalid_argument);
}

TEST(Polyline, DropsRepeatedPointsAndSurvivesACusp) {
  const Polyline poly({{0, 0}, {5, 0}, {5, 0}, {5, 0}, {10, 0}}, true);
  EXPECT_EQ(poly.num_segments(), 2);
  EXPECT_DOUBLE_EQ(poly.length(), 10.0);
  // A path that turns back on itself: every query gives finite values.
  const Polyline cusp({{0, 0}, {10, 0}, {0, 0.001}}, true);
  for (double x = -2; x <= 12; x += 0.5) {
    for (double y = -2; y <= 2; y += 0.5) {
      const Projection p = cusp.project({x, y}, ProjectionMethod::kIndex);
      ASSERT_TRUE(std::isfinite(p.dist) && std::isfinite(p.grad[0]) && std::isfinite(p.heading));
    }
  }
}

// The smoothed boundary plus its margin never lies on the obstacle's side of the raw one.
TEST(Smoothing, NeverMovesIntoTheObstacle) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pos(5.0, 90.0), depth(0.3, 2.0), width(1.0, 6.0);
  for (int trial = 0; trial < 30; ++trial) {
    // A road edge at y = 3 with rectangular notches (parked cars) and a gentle bend.
    OffsetProfile prof{{0.0, 3.0}};
    double s = 0.0;
    std::vector<std::pair<double, double>> notches;
    for (int k = 0; k < 3; ++k) {
      const double s0 = std::max(s + 1.0, pos(rng)), s1 = s0 + width(rng);
      if (s1 > 95.0) break;
      notches.push_back({s0, s1});
      const double lvl = 3.0 - depth(rng);
      prof.push_back({s0, 3.0});
      prof.push_back({s0, lvl});
      prof.push_back({s1, lvl});
      prof.push_back({s1, 3.0});
      s = s1;
    }
    prof.push_back({100.0, 3.0});
    const Polyline2 ref =
        make_path({0, 0}, 0.0, {{40.0, 0.0}, {60.0, 0.01 * (trial % 5 - 2)}}, 1.0);
    const Polyline2 raw = offset_polyline(ref, prof, 1.0);
    SmoothingOptions round;
    round.min_radius = 1.38;  // the default car's circles
    for (const SmoothingOptions& o : {SmoothingOptions{}, round}) {
      const SmoothedPath sp = smooth_boundary(raw, CorridorSide::kRightOfBoundary, o);
      const Polyline smooth(sp.elements, 0.05, false);
      const Polyline raw_poly(raw, false);
      for (const Point2& p : smooth.points()) {
        // Corridor is to the right of the left boundary: signed distance must be <= +margin.
        const double d = raw_poly.project(p, ProjectionMethod::kLinear).dist;
        ASSERT_LE(d, sp.margin + 1e-9) << "trial " << trial << " at (" << p.x << ", " << p.y << ")";
      }
      ASSERT_LE(sp.margin, SmoothingOptions{}.max_bulge + 1e-12);
    }
  }
}

// Two parked cars (notches into the corridor below a left road edge at y = 3) with a gap
// between them: a shallow gap is bridged from car to car, a deep one is kept.
TEST(Smoothing, BridgesShallowDentsBetweenProtrudingCorners) {
  auto edge = [](double car_level) {
    return Polyline2{{0, 3},  {10, 3},         {10, car_level}, {15, car_level}, {15, 3},
                     {17, 3}, {17, car_level}, {22, car_level}, {22, 3},         {40, 3}};
  };
  auto y_at_16 = [](const SmoothedPath& sp) {
    const Polyline path(sp.elements, 0.05, false);
    double y = NAN;
    for (const Point2& p : path.points()) {
      if (std::abs(p.x - 16.0) < 0.03) y = std::isnan(y) ? p.y : std::max(y, p.y);
    }
    return y;
  };
  // 0.8 m deep, 2 m long: bridged at the cars' level.
  const SmoothedPath shallow =
      smooth_boundary(edge(2.2), CorridorSide::kRightOfBoundary, SmoothingOptions{});
  EXPECT_NEAR(y_at_16(shallow), 2.2, 1e-6);
  // 1.5 m deep: the gap stays (its fillets cut at most max_cut from the corners).
  const SmoothedPath deep =
      smooth_boundary(edge(1.5), CorridorSide::kRightOfBoundary, SmoothingOptions{});
  EXPECT_GT(y_at_16(deep), 2.9);
  // Bridging off: the shallow gap stays too.
  SmoothingOptions off;
  off.fill_span = 0.0;
  EXPECT_GT(y_at_16(smooth_boundary(edge(2.2), CorridorSide::kRightOfBoundary, off)), 2.9);
  // The other side: seen from a corridor above the edge, the cars are dents (away from the
  // corridor) and the gap is a bump, which is never bridged.
  EXPECT_GT(y_at_16(smooth_boundary(edge(2.2), CorridorSide::kLeftOfBoundary, SmoothingOptions{})),
            2.9);
}

// Jagged junction outlines: a road edge with random 0.2-0.9 m spikes every metre comes out with
// far fewer corners, never on the obstacle's side of the raw edge, and smooth bends (no
// protruding corners) come out as without bridging.
TEST(Smoothing, BridgingCleansJaggedEdgesAndLeavesBendsAlone) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> spike(0.2, 0.9);
  Polyline2 raw;
  for (int k = 0; k <= 30; ++k) {
    raw.push_back({static_cast<double>(k), 3.0});
    if (k < 30) raw.push_back({k + 0.5, 3.0 + spike(rng)});  // dents away from the corridor
  }
  SmoothingOptions off;
  off.fill_span = 0.0;
  const SmoothedPath on = smooth_boundary(raw, CorridorSide::kRightOfBoundary, SmoothingOptions{});
  const SmoothedPath no = smooth_boundary(raw, CorridorSide::kRightOfBoundary, off);
  EXPECT_LT(on.elements.size() * 5, no.elements.size());
  const Polyline smooth(on.elements, 0.05, false);
  double y_max = -INFINITY;
  for (const Point2& p : smooth.points()) y_max = std::max(y_max, p.y);
  EXPECT_NEAR(y_max, 3.0, 1e-9);  // every spike bridged: the edge is the straight line y = 3
  const Polyline raw_poly(raw, false);
  for (const Point2& p : smooth.points()) {
    ASSERT_LE(raw_poly.project(p, ProjectionMethod::kLinear).dist, on.margin + 1e-9)
        << p.x << "," << p.y;
  }
  const Polyline2 bend =
      make_path({0, 0}, 0.0, {{10.0, 0.0}, {40.0, 1.0 / 25.0}, {20.0, 0.0}}, 1.0);
  for (auto side : {CorridorSide::kRightOfBoundary, CorridorSide::kLeftOfBoundary}) {
    const SmoothedPath a = smooth_boundary(bend, side, SmoothingOptions{});
    const SmoothedPath b = smooth_boundary(bend, side, off);
    ASSERT_EQ(a.elements.size(), b.elements.size());
    for (size_t k = 0; k < a.elements.size(); ++k) {
      EXPECT_EQ(a.elements[k].a.x, b.elements[k].a.x);
      EXPECT_EQ(a.elements[k].a.y, b.elements[k].a.y);
    }
  }
}

// Where a parked car's rear face meets the road edge, the corner is rounded to the circles'
// radius (that loses nothing the circles could reach), using the whole face up to the car's
// sharp corner; without min_radius, max_cut limits it.
TEST(Smoothing, ConcaveCornersGetAtLeastTheCirclesRadius) {
  const Polyline2 edge{{0, 3}, {10, 3}, {10, 1}, {15, 1}, {15, 3}, {30, 3}};
  auto first_arc_radius = [](const SmoothedPath& sp) {
    for (const PathElement& e : sp.elements) {
      if (e.kappa != 0.0) return 1.0 / std::abs(e.kappa);
    }
    return 0.0;
  };
  SmoothingOptions o;
  o.min_radius = 1.38;
  EXPECT_NEAR(first_arc_radius(smooth_boundary(edge, CorridorSide::kRightOfBoundary, o)), 1.38,
              1e-9);
  // 90 degrees: cut = radius (sqrt 2 - 1), so max_cut 0.3 gives a radius of 0.724.
  EXPECT_NEAR(
      first_arc_radius(smooth_boundary(edge, CorridorSide::kRightOfBoundary, SmoothingOptions{})),
      0.3 / (std::sqrt(2.0) - 1.0), 1e-9);
  // A 1 m deep car: the face allows a radius of 1 m only.
  const Polyline2 shallow{{0, 3}, {10, 3}, {10, 2}, {15, 2}, {15, 3}, {30, 3}};
  EXPECT_NEAR(first_arc_radius(smooth_boundary(shallow, CorridorSide::kRightOfBoundary, o)), 1.0,
              1e-9);
}

TEST(Smoothing, MakesBendsTangentContinuous) {
  const Polyline2 raw = make_path({0, 0}, 0.0, {{10.0, 0.0}, {40.0, 1.0 / 25.0}, {20.0, 0.0}}, 1.0);
  const SmoothedPath sp = smooth_boundary(raw, CorridorSide::kRightOfBoundary, SmoothingOptions{});
  const Polyline path(sp.elements, 0.1, false);
  int arcs = 0;
  for (size_t k = 1; k < path.elements().size(); ++k) {
    const PathElement& a = path.elements()[k - 1];
    const PathElement& b = path.elements()[k];
    arcs += b.kappa != 0.0;
    EXPECT_NEAR(a.heading_a + a.kappa * a.length, b.heading_a, 1e-9) << "joint " << k;
    EXPECT_NEAR(std::hypot(a.b.x - b.a.x, a.b.y - b.a.y), 0.0, 1e-9);
  }
  EXPECT_GT(arcs, 30);
}

TEST(Corridor, RejectsCrossingSidesAndNamesTheField) {
  try {
    prepare_corridor({{0, 0}, {10, 0}}, {{0, 1}, {10, -1}}, {{0, -1}, {10, 1}}, CorridorOptions{});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("left/right"), std::string::npos);
  }
  try {
    prepare_corridor({{0, 0}}, {{0, 1}, {10, 1}}, {{0, -1}, {10, -1}}, CorridorOptions{});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reference"), std::string::npos);
  }
}

TEST(Corridor, WidthAlongTheReference) {
  const auto c = prepare_corridor({{0, 0}, {50, 0}}, {{0, 1.5}, {50, 1.5}}, {{0, -2.0}, {50, -2.0}},
                                  CorridorOptions{});
  EXPECT_NEAR(corridor_width_at(*c, 25.0), 3.5, 1e-9);
}

}  // namespace
}  // namespace planner
