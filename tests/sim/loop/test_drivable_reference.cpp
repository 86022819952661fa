// The drivable reference (sim/loop/drivable_reference.hpp, bend_easing.hpp): a centre line eased
// through corners the car cannot follow, within the room beside it; checked against independent
// geometry (curvature from three points, distances to the original line, a mirrored corner).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/drivable_reference.hpp"
#include "sim/loop/road_reach.hpp"
#include "sim/scenario/road_surface.hpp"

namespace sim {
namespace {

// Two straight legs of `leg` metres meeting at the origin, turning left by `turn` radians, sampled
// every `step` metres.
std::vector<Point2> corner(double turn, double leg = 30.0, double step = 0.5) {
  std::vector<Point2> p;
  for (double s = -leg; s < 0.0 - 1e-9; s += step) p.push_back({s, 0.0});
  for (double s = 0.0; s <= leg + 1e-9; s += step)
    p.push_back({s * std::cos(turn), s * std::sin(turn)});
  return p;
}

// Distance of q from the corner's two legs (the original line).
double off_corner(Point2 q, double turn) {
  const double d0 = q.x <= 0.0 ? std::abs(q.y) : std::hypot(q.x, q.y);
  const double u = q.x * std::cos(turn) + q.y * std::sin(turn);
  const double d1 =
      u >= 0.0 ? std::abs(-q.x * std::sin(turn) + q.y * std::cos(turn)) : std::hypot(q.x, q.y);
  return std::min(d0, d1);
}

TEST(DrivableReference, EasesASharpCornerWideInsideWideWithinTheRoom) {
  const double turn = 1.5;  // 86 degrees to the left at the origin
  const std::vector<Point2> p = corner(turn);
  const std::vector<double> room(p.size(), 2.0);
  ASSERT_GT(max_curvature(p), 1.0);
  const std::vector<Point2> b = ease_sharp_bends(p, room, room, EaseOptions{});
  ASSERT_EQ(b.size(), p.size());
  // Drivable by the default car (0.204 1/m at full lock), from a corner of 1.4 1/m.
  EXPECT_LT(max_curvature(b), 0.18);
  // The ends and the samples far from the corner stay.
  EXPECT_EQ(b.front().x, p.front().x);
  EXPECT_EQ(b.back().y, p.back().y);
  EXPECT_EQ(b[2].x, p[2].x);
  EXPECT_EQ(b[2].y, p[2].y);
  // Inside at the apex: the line passes the corner on its inner side, well clear of it ...
  double closest = INFINITY;
  Point2 at{};
  for (const Point2& q : b) {
    if (std::hypot(q.x, q.y) < closest) {
      closest = std::hypot(q.x, q.y);
      at = q;
    }
  }
  EXPECT_GT(closest, 1.5);
  EXPECT_GT(at.y, 0.0);
  EXPECT_LT(at.x, 0.0);
  // ... and wide before it (to the right of the first leg, y < 0) and after it.
  double widest_before = 0.0, widest_after = 0.0;
  for (const Point2& q : b) {
    if (q.x < -3.0 && q.y < widest_before) widest_before = q.y;
    const double u = q.x * std::cos(turn) + q.y * std::sin(turn);
    const double side = -q.x * std::sin(turn) + q.y * std::cos(turn);
    if (u > 3.0 && side > widest_after) widest_after = side;
  }
  EXPECT_LT(widest_before, -0.3);
  EXPECT_GT(widest_after, 0.3);
  // Nothing leaves the band.
  for (const Point2& q : b) EXPECT_LE(off_corner(q, turn), 2.0 + 1e-6);
}

TEST(DrivableReference, NoRoomNoMove) {
  const std::vector<Point2> p = corner(1.2);
  const std::vector<double> none(p.size(), 0.0), some(p.size(), 0.6);
  // Without room the samples only spread evenly along the line (which rounds the corner's
  // vertex by less than half a step).
  const std::vector<Point2> b = ease_sharp_bends(p, none, none, EaseOptions{});
  for (size_t i = 0; i < p.size(); ++i) EXPECT_LE(off_corner(b[i], 1.2), 0.25);
  // With 0.6 m of room the line cannot bend as gently as it would; it stays within the room.
  const std::vector<Point2> c = ease_sharp_bends(p, some, some, EaseOptions{});
  EXPECT_GT(max_curvature(c), 0.14);
  EXPECT_LT(max_curvature(c), max_curvature(p));
  for (size_t i = 0; i < p.size(); ++i) EXPECT_LE(off_corner(c[i], 1.2), 0.6 + 1e-6);
}

TEST(DrivableReference, StraightAndGentleLinesStay) {
  std::vector<Point2> straight;
  for (int k = 0; k <= 100; ++k) straight.push_back({0.5 * k, 0.1 * 0.5 * k});
  const std::vector<double> room(straight.size(), 3.0);
  const std::vector<Point2> b = ease_sharp_bends(straight, room, room, EaseOptions{});
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].x, straight[i].x);
    EXPECT_EQ(b[i].y, straight[i].y);
  }
  // An arc of radius 10 m is drivable at 0.14 1/m: untouched.
  std::vector<Point2> arc;
  for (int k = 0; k <= 60; ++k)
    arc.push_back({10.0 * std::sin(0.05 * k), 10.0 - 10.0 * std::cos(0.05 * k)});
  const std::vector<Point2> c = ease_sharp_bends(arc, room, room, EaseOptions{});
  for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i].y, arc[i].y);
}

TEST(DrivableReference, MirroredCornerGivesTheMirroredLine) {
  const std::vector<Point2> p = corner(1.3);
  std::vector<Point2> m = p;
  for (Point2& q : m) q.y = -q.y;
  const std::vector<double> wide(p.size(), 3.0), narrow(p.size(), 1.0);
  // Room on the inside: left for the left turn, right for the mirrored right turn.
  const std::vector<Point2> b = ease_sharp_bends(p, wide, narrow, EaseOptions{});
  const std::vector<Point2> c = ease_sharp_bends(m, narrow, wide, EaseOptions{});
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(c[i].x, b[i].x, 1e-9);
    EXPECT_NEAR(c[i].y, -b[i].y, 1e-9);
  }
}

// One lane 8 m wide that turns left by 60 degrees at (60, 0): the road leaves room inside.
RoadNetwork bent_street() {
  const char* xml = R"(<net version="1.9">
  <location netOffset="0,0" convBoundary="0,-5,80,70" origBoundary="0,-5,80,70" projParameter="!"/>
  <edge id="E0" from="A" to="B" priority="1">
    <lane id="E0_0" index="0" speed="13.89" length="120.00" width="8.00" shape="0.00,0.00 60.00,0.00 90.00,51.96"/>
  </edge>
  <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,4.00 0.00,-4.00"/>
  <junction id="B" type="dead_end" x="90.00" y="51.96" incLanes="E0_0" intLanes="" shape="86.54,53.96 93.46,49.96"/>
</net>
)";
  return RoadNetwork::parse(xml, "bent_street");
}

TEST(DrivableReference, RouteSliceCutsTheBendAndKeepsArcLengths) {
  const RoadNetwork net = bent_street();
  const RoutePath path = RoutePath::build(net, {"E0"}, 0, "test");
  const RoadSurface road(net);
  const RoadReach reach(path, road);
  DrivableReferenceOptions o;
  CorridorRequest req;
  req.net = &net;
  req.path = &path;
  req.mode = CorridorMode::kWholeRoad;
  req.road_reach = &reach;
  const DrivableReference d(path, road_extents(req, o.step), o);
  EXPECT_TRUE(d.moved_within(50.0, 70.0));
  EXPECT_FALSE(d.moved_within(0.0, 30.0));
  const Polyline2 line = d.slice(30.0, 95.0);
  EXPECT_LE(max_curvature(line), o.ease.kappa_max);
  // The slice starts and ends on the centre line (the bend is inside it).
  const Point2 a = path.point_at(30.0), b = path.point_at(95.0);
  EXPECT_NEAR(line.front().x, a.x, 1e-9);
  EXPECT_NEAR(line.back().y, b.y, 1e-9);
  // Arc lengths grow along the route, and cutting the corner makes the bent line shorter.
  double last = -1.0;
  for (double s = 0.0; s <= path.length(); s += 1.0) {
    EXPECT_GT(d.arc_at(s), last);
    last = d.arc_at(s);
  }
  EXPECT_LT(d.arc_at(path.length()), path.length() - 0.1);
  EXPECT_NEAR(d.arc_at(30.0), 30.0, 1e-9);
  // Without a road surface there is no room: nothing moves.
  const DrivableReference none(path, {}, o);
  EXPECT_FALSE(none.moved_within(0.0, path.length()));
}

}  // namespace
}  // namespace sim
