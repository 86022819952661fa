// The projection's search with what the last search for a point nearby found (NearbySegments,
// as the NLP's evaluation keeps one per projection): along moving query points it gives the
// linear scan's nearest segment and the projection of the search without it, on winding and
// folded paths, around sharp corners, and for points that jump far away and back.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "planner/corridor.hpp"
#include "planner/polyline.hpp"

namespace planner {
namespace {

// Independent reference: distance from p to segment ab.
double seg_dist(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t =
      std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

// The paper's naive search, written out here: the smallest distance to any sample segment.
double nearest_distance(const Polyline& path, Point2 p) {
  const Polyline2& pts = path.points();
  double d = INFINITY;
  for (size_t k = 0; k + 1 < pts.size(); ++k) d = std::min(d, seg_dist(p, pts[k], pts[k + 1]));
  return d;
}

// A path with sharp corners (turns up to max_turn between pieces of 0.3..len m), offset to map
// coordinates as the real maps' (where rounding is coarser).
Polyline2 zigzag(std::mt19937& rng, int n, double len, double max_turn) {
  std::uniform_real_distribution<double> turn(-max_turn, max_turn), piece(0.3, len);
  Polyline2 pts{{4.1e3, 2.7e3}};
  double h = 0.4;
  for (int k = 1; k < n; ++k) {
    h += turn(rng);
    const double l = piece(rng);
    pts.push_back({pts.back().x + l * std::cos(h), pts.back().y + l * std::sin(h)});
  }
  return pts;
}

// Out along x and back 0.3 m beside itself, twice: a folded path whose far parts are nearer to
// a query than the path's own neighbours of its foot.
Polyline2 folded() {
  return {{0, 0}, {20, 0}, {20.15, 0.15}, {0, 0.3}, {0, 0.6}, {20, 0.6}, {20, 3}, {-5, 3}};
}

// A query point that wanders (steps of 1 cm to 1 m) and now and then jumps (to a corner of the
// path, 200 m away, or back near the path), as a collision circle's centre does over Ipopt's
// iterates and cycles.
class Wanderer {
 public:
  Wanderer(const Polyline& path, std::mt19937& rng) : path_(path), rng_(rng) { p_ = near_path(); }
  Point2 next() {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double r = u(rng_);
    if (r < 0.03) {
      p_ = {p_.x + 200.0, p_.y - 150.0};
    } else if (r < 0.08) {
      p_ = near_corner();
    } else if (r < 0.12) {
      p_ = near_path();
    } else {
      std::normal_distribution<double> step(0.0, r < 0.5 ? 0.01 : (r < 0.9 ? 0.1 : 1.0));
      p_ = {p_.x + step(rng_), p_.y + step(rng_)};
    }
    return p_;
  }

 private:
  Point2 near_path() {
    std::uniform_real_distribution<double> s(-2.0, path_.length() + 2.0), off(-4.0, 4.0);
    const double at = s(rng_);
    const Point2 c = path_.point_at(at);
    const double h = path_.heading_at(at), o = off(rng_);
    return {c.x - o * std::sin(h), c.y + o * std::cos(h)};
  }
  Point2 near_corner() {
    const Polyline2& pts = path_.points();
    std::uniform_int_distribution<size_t> k(0, pts.size() - 1);
    std::normal_distribution<double> off(0.0, 0.05);
    const Point2 c = pts[k(rng_)];
    return {c.x + off(rng_), c.y + off(rng_)};
  }
  const Polyline& path_;
  std::mt19937& rng_;
  Point2 p_;
};

// Along `steps` positions of a wanderer: the nearest segment with hint and NearbySegments is as
// near as the linear scan's, and the projection is the one the search without them gives.
// Returns how many searches the kept segments settled without the tree.
int check_along_wanderer(const Polyline& path, std::mt19937& rng, int steps) {
  Wanderer w(path, rng);
  NearbySegments nearby;
  int hint = -1, settled = 0;
  for (int q = 0; q < steps; ++q) {
    const Point2 p = w.next();
    const bool listed = nearby.polyline == path.id();
    const NearbySegments before = nearby;
    const int seg = path.nearest_segment(p, ProjectionMethod::kIndex, hint, &nearby);
    // The list stays as it was exactly when it settled the search.
    if (listed && nearby.polyline == path.id() && nearby.centre.x == before.centre.x &&
        nearby.centre.y == before.centre.y)
      ++settled;
    const Polyline2& pts = path.points();
    EXPECT_NEAR(seg_dist(p, pts[seg], pts[seg + 1]), nearest_distance(path, p), 1e-12)
        << "query " << q << " at (" << p.x << ", " << p.y << ")";
    // project() with the same hint and list as nearest_segment had: the same values as without.
    NearbySegments again = before;
    const Projection a = path.project(p, ProjectionMethod::kIndex, hint, &again);
    const Projection b = path.project(p, ProjectionMethod::kIndex, hint);
    // Exactly tied segments may differ only where two elements meet at a sharp corner and the
    // foot is that corner: then either element gives the same projection.
    if (a.element != b.element) {
      EXPECT_TRUE(a.at_vertex && b.at_vertex && std::abs(a.element - b.element) == 1)
          << "query " << q << ": elements " << a.element << " and " << b.element;
      EXPECT_EQ(a.foot.x, b.foot.x);
      EXPECT_EQ(a.foot.y, b.foot.y);
    }
    EXPECT_EQ(a.dist, b.dist) << "query " << q;
    EXPECT_EQ(a.s, b.s) << "query " << q;
    EXPECT_EQ(a.heading, b.heading) << "query " << q;
    EXPECT_EQ(a.grad[0], b.grad[0]) << "query " << q;
    EXPECT_EQ(a.hess[2], b.hess[2]) << "query " << q;
    EXPECT_NEAR(a.dist, path.project(p, ProjectionMethod::kLinear).dist, 1e-9) << "query " << q;
    if (::testing::Test::HasFailure()) return settled;
    hint = seg;
  }
  return settled;
}

TEST(NearbySegments, SameNearestSegmentOnWindingPathsWithSharpCorners) {
  std::mt19937 rng(31);
  int settled = 0, searches = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // Plain polylines (sampled at their own points) and densified ones (0.1 m, as corridors).
    const Polyline2 pts = zigzag(rng, 60, 4.0, trial % 2 == 0 ? 0.6 : 2.6);
    const Polyline coarse(pts, true);
    const Polyline dense(line_elements(pts), 0.1, true);
    settled += check_along_wanderer(coarse, rng, 1500);
    settled += check_along_wanderer(dense, rng, 1500);
    searches += 3000;
    ASSERT_FALSE(HasFailure()) << "trial " << trial;
  }
  // The kept segments do settle most searches (else this would test only the tree).
  EXPECT_GT(settled, searches / 3);
}

TEST(NearbySegments, SameNearestSegmentOnSmoothedAndFoldedPaths) {
  std::mt19937 rng(37);
  for (int trial = 0; trial < 6; ++trial) {
    const SmoothedPath sp = smooth_reference(zigzag(rng, 30, 6.0, 0.8), SmoothingOptions{});
    const Polyline path(sp.elements, 0.1, true);
    check_along_wanderer(path, rng, 2000);
    ASSERT_FALSE(HasFailure()) << "trial " << trial;
  }
  const Polyline fold(line_elements(folded()), 0.1, true);
  check_along_wanderer(fold, rng, 6000);
}

// A list belongs to the polyline that filled it: on another one (here the same samples, built
// again, and a copy shifted by 0.5 m) it is not used, and the search is still right.
TEST(NearbySegments, AListFromAnotherPolylineIsNotUsed) {
  std::mt19937 rng(41);
  const Polyline2 pts = zigzag(rng, 40, 3.0, 0.6);
  Polyline2 shifted = pts;
  for (Point2& p : shifted) p.y += 0.5;
  const Polyline a(line_elements(pts), 0.1, true);
  const Polyline same(line_elements(pts), 0.1, true);
  const Polyline other(line_elements(shifted), 0.1, true);
  EXPECT_NE(a.id(), same.id());
  EXPECT_NE(a.id(), other.id());
  const Point2 p = a.point_at(20.0);
  NearbySegments nearby;
  const int seg = a.nearest_segment(p, ProjectionMethod::kIndex, -1, &nearby);
  ASSERT_EQ(nearby.polyline, a.id());
  ASSERT_GT(nearby.count, 0);
  for (const Polyline* b : {&same, &other}) {
    NearbySegments kept = nearby;
    const int got = b->nearest_segment(p, ProjectionMethod::kIndex, seg, &kept);
    const Polyline2& q = b->points();
    EXPECT_NEAR(seg_dist(p, q[got], q[got + 1]), nearest_distance(*b, p), 1e-12);
    EXPECT_EQ(kept.polyline, b->id());  // listed anew for b
  }
}

}  // namespace
}  // namespace planner
