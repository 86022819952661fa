// The drivable reference (sim/loop/drivable_reference.hpp): a centre line bent at corners the car
// cannot follow, within the room beside it; checked against independent geometry (curvature from
// three points, distances to the original line, a mirrored corner).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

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

TEST(DrivableReference, BendsASharpCornerToTheCurvatureWithinTheRoom) {
  const double turn = 1.5, kappa = 0.14;
  const std::vector<Point2> p = corner(turn);
  const std::vector<double> room(p.size(), 4.0);
  ASSERT_GT(max_curvature(p), 1.0);
  const std::vector<Point2> b = bend_to_curvature(p, room, room, kappa, 20000);
  ASSERT_EQ(b.size(), p.size());
  EXPECT_LE(max_curvature(b), kappa * 1.001);
  // The ends stay; samples far from the corner are not touched.
  EXPECT_EQ(b.front().x, p.front().x);
  EXPECT_EQ(b.back().y, p.back().y);
  EXPECT_EQ(b[2].x, p[2].x);
  EXPECT_EQ(b[2].y, p[2].y);
  // The apex moved to the inside of the left turn (towards the bisector's inner side) and
  // nothing moved farther than the room from the original line.
  const size_t apex = 60;  // the sample at the origin
  ASSERT_NEAR(p[apex].x, 0.0, 1e-12);
  EXPECT_GT(b[apex].y, 0.5);
  EXPECT_LT(b[apex].x, 0.0);
  for (const Point2& q : b) EXPECT_LE(off_corner(q, turn), 4.0 + 0.25 + 1e-9);
}

TEST(DrivableReference, NoRoomNoMove) {
  const std::vector<Point2> p = corner(1.2);
  const std::vector<double> none(p.size(), 0.0), some(p.size(), 0.6);
  const std::vector<Point2> b = bend_to_curvature(p, none, none, 0.14, 4000);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_LE(off_corner(b[i], 1.2), 0.25 + 1e-9);
  // With 0.6 m of room the curvature cannot get down to the bound; each sample stays within it.
  const std::vector<Point2> c = bend_to_curvature(p, some, some, 0.14, 4000);
  EXPECT_GT(max_curvature(c), 0.14);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_LE(off_corner(c[i], 1.2), 0.6 + 0.25 + 1e-9);
}

TEST(DrivableReference, StraightAndGentleLinesStay) {
  std::vector<Point2> straight;
  for (int k = 0; k <= 100; ++k) straight.push_back({0.5 * k, 0.1 * 0.5 * k});
  const std::vector<double> room(straight.size(), 3.0);
  const std::vector<Point2> b = bend_to_curvature(straight, room, room, 0.14, 4000);
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].x, straight[i].x);
    EXPECT_EQ(b[i].y, straight[i].y);
  }
  // An arc of radius 10 m is drivable at 0.14 1/m: untouched.
  std::vector<Point2> arc;
  for (int k = 0; k <= 60; ++k)
    arc.push_back({10.0 * std::sin(0.05 * k), 10.0 - 10.0 * std::cos(0.05 * k)});
  const std::vector<Point2> c = bend_to_curvature(arc, room, room, 0.14, 4000);
  for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i].y, arc[i].y);
}

TEST(DrivableReference, MirroredCornerGivesTheMirroredLine) {
  const std::vector<Point2> p = corner(1.3);
  std::vector<Point2> m = p;
  for (Point2& q : m) q.y = -q.y;
  const std::vector<double> wide(p.size(), 3.0), narrow(p.size(), 1.0);
  // Room on the inside: left for the left turn, right for the mirrored right turn.
  const std::vector<Point2> b = bend_to_curvature(p, wide, narrow, 0.14, 8000);
  const std::vector<Point2> c = bend_to_curvature(m, narrow, wide, 0.14, 8000);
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
  const DrivableReference d(path, &reach, o);
  EXPECT_TRUE(d.moved_within(50.0, 70.0));
  EXPECT_FALSE(d.moved_within(0.0, 30.0));
  const Polyline2 line = d.slice(40.0, 80.0);
  EXPECT_LE(max_curvature(line), o.kappa_max * 1.01);
  // The slice starts and ends on the centre line (the bend is inside it).
  const Point2 a = path.point_at(40.0), b = path.point_at(80.0);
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
  const DrivableReference none(path, nullptr, o);
  EXPECT_FALSE(none.moved_within(0.0, path.length()));
}

}  // namespace
}  // namespace sim
