// Narrow gaps between parked cars (corridor_builder.hpp, squeeze.cpp): where the obstacle
// margin closes the corridor, the cars that close it are passed with the squeeze margin, and
// stay squeezed; before a narrow gap the car slows down and the reference moves over to the
// gap's middle (only where squeezed; open gaps narrower than the circles and squeeze_slack that
// the reference runs into are squeezed too, unless oncoming traffic is beside them). On
// urban_grid's two-way street J00toJ10 (3.5 m lanes; the ego's lane centre y = -1.75 from x = 3.5,
// heading +x; the oncoming lane J10toJ00 y = +1.75, heading -x), with six circles (2.068 m wide:
// the corridor is blocked below 2.268 m).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/types.hpp"
#include "sim/loop/corridor_builder.hpp"

#ifndef TESTBED_MAPS
#error "TESTBED_MAPS must point to maps/"
#endif

namespace sim {
namespace {

struct Street {
  RoadNetwork net = RoadNetwork::load(std::string(TESTBED_MAPS) + "/urban_grid.net.xml");
  RoutePath path = RoutePath::build(net, {"J00toJ10", "J10toJ20"}, 0, "test");
  CorridorRequest req;
};

// A car parked with its centre at x = 43.5 (4.6 m long: x 41.2 - 45.8) and y, in the ego's lane
// (y < 0) or the oncoming one.
Actor parked_beside(const RoadNetwork& net, double y, const std::string& id) {
  ParkedCar car;
  const bool ours = y < 0.0;
  car.edge = ours ? "J00toJ10" : "J10toJ00";
  car.pos = ours ? 43.5 - 3.5 : 87.5 - 43.5;
  car.lat = ours ? y + 1.75 : 1.75 - y;  // + left of the lane's direction
  car.length = 4.6;
  car.width = 1.8;
  Actor a;
  a.id = id;
  a.kind = Actor::Kind::kParked;
  a.box = parked_box(net, car);
  return a;
}

// The ego's rear axle at x = 13.5 on its lane's centre at 5 m/s; two cars parked face to face
// across the road at x = 43.5 leaving `gap` between them: one in the ego's lane with its left
// side at y = -1.5, one in the oncoming lane with its right side at y = -1.5 + gap.
Street make_street(double gap, double squeeze_margin) {
  Street st;
  CorridorRequest& r = st.req;
  r.net = &st.net;
  r.path = &st.path;
  r.ego = {13.5, -1.75, 0.0, 0.0, 5.0, 0.0};
  r.s_hint = 10.0;
  r.mode = CorridorMode::kWholeRoad;
  r.target_speed = 10.0;
  r.obstacle_margin = 0.3;
  r.squeeze_margin = squeeze_margin;
  r.squeeze_speed = 3.0;
  r.min_width = 2 * planner::collision_circles(r.vehicle, 6).radius + 0.2;
  r.actors = {parked_beside(st.net, -1.5 - 0.9, "ours"),
              parked_beside(st.net, -1.5 + gap + 0.9, "theirs")};
  return st;
}

// Where a polyline running in +x crosses x (linear between its points).
double y_at(const Polyline2& p, double x) {
  for (size_t k = 1; k < p.size(); ++k) {
    const Point2 a = p[k - 1], b = p[k];
    if ((a.x - x) * (b.x - x) <= 0.0 && a.x != b.x)
      return a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
  }
  return NAN;
}

TEST(Squeeze, ParkedCarsThatCloseTheCorridorArePassedWithTheSqueezeMargin) {
  // A 2.6 m gap: 2.0 m of corridor with the 0.3 m margin (blocked), 2.4 m with 0.1 m.
  const CorridorBuild off = build_corridor(make_street(2.6, -1.0).req);
  EXPECT_EQ(off.stop.reason, StopReason::kBlocked);
  EXPECT_TRUE(off.squeezed.empty());
  Street st = make_street(2.6, 0.1);
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_NE(c.stop.reason, StopReason::kBlocked);
  EXPECT_LT(c.max_travel, 0.0);
  std::vector<std::string> squeezed = c.squeezed;
  std::sort(squeezed.begin(), squeezed.end());
  EXPECT_EQ(squeezed, (std::vector<std::string>{"ours", "theirs"}));
  // The sides beside the cars: y = -1.5 + 0.1 and -1.5 + 2.6 - 0.1.
  EXPECT_NEAR(y_at(c.right, 43.5), -1.4, 1e-6);
  EXPECT_NEAR(y_at(c.left, 43.5), 1.0, 1e-6);
  // Slowly, and the reference over at the gap's middle (y = -0.2) beside the cars, eased in
  // from the lane's centre 30 m before them (the cars' boxes with the margin begin at x = 40.9).
  EXPECT_DOUBLE_EQ(c.target_speed, 3.0);
  EXPECT_NEAR(y_at(c.reference, 43.5), -0.2, 1e-6);
  EXPECT_NEAR(y_at(c.reference, 40.9 - 15.0), -1.75 + 0.5 * 1.55, 1e-3);
  // (Sampled every metre: within 2 mm of the half cosine between the samples.)
  const double eased_12 = 1.55 * 0.5 * (1.0 + std::cos(M_PI * (40.9 - 12.0) / 30.0));
  EXPECT_NEAR(y_at(c.reference, 12.0), -1.75 + eased_12, 2e-3);
  // Squeezed once, squeezed in the next build too (a single build, nothing new to squeeze).
  st.req.squeezed = &c.squeezed;
  const CorridorBuild next = build_corridor(st.req);
  EXPECT_EQ(next.squeezed, c.squeezed);
  EXPECT_NEAR(y_at(next.left, 43.5), 1.0, 1e-6);
}

TEST(Squeeze, AGapNarrowerThanTheSqueezeStaysBlocked) {
  // 2.4 m: 2.2 m of corridor even with the squeeze margin, below 2.268 m.
  const CorridorBuild c = build_corridor(make_street(2.4, 0.1).req);
  EXPECT_EQ(c.stop.reason, StopReason::kBlocked);
  // 0.3 m before where the squeezed cut-outs begin (x = 41.2 - 0.1: path s 37.6), counted from
  // the ego's projection (s = 10).
  EXPECT_NEAR(c.max_travel, 37.6 - 0.3 - 10.0, 1e-6);
}

TEST(Squeeze, AnOpenGapIsNotSqueezed) {
  // 3.0 m: 2.4 m of corridor with the full margin, open: no squeeze, the lane's centre and the
  // target speed.
  const CorridorBuild c = build_corridor(make_street(3.0, 0.1).req);
  EXPECT_TRUE(c.squeezed.empty());
  EXPECT_LT(c.max_travel, 0.0);
  EXPECT_DOUBLE_EQ(c.target_speed, 10.0);
  EXPECT_NEAR(y_at(c.right, 43.5), -1.2, 1e-6);
  EXPECT_NEAR(y_at(c.reference, 43.5), -1.75, 1e-6);
}

// Open but tight gaps (CorridorRequest::squeeze_slack): 2.4 m of corridor at the full margin, below
// the 2.268 m the circles need plus the 0.5 m slack, and the lane's centre (y = -1.75) runs into
// the car in the ego's lane (its cut-out reaches y = -1.2).
TEST(Squeeze, ATightOpenGapTheReferenceRunsIntoIsSqueezedAndLinedUpWith) {
  Street st = make_street(3.0, 0.1);
  st.req.squeeze_slack = 0.5;
  const CorridorBuild c = build_corridor(st.req);
  std::vector<std::string> squeezed = c.squeezed;
  std::sort(squeezed.begin(), squeezed.end());
  EXPECT_EQ(squeezed, (std::vector<std::string>{"ours", "theirs"}));
  EXPECT_LT(c.max_travel, 0.0);
  // The sides at y = -1.5 + 0.1 and -1.5 + 3.0 - 0.1; the reference at the gap's middle (y = 0),
  // 1.75 m left of the lane's centre, beside the cars as seen with the full margin (x 40.9 -
  // 46.1: the cars 41.2 - 45.8 with 0.3 m; the path's s 0 is at x = 3.5).
  EXPECT_NEAR(y_at(c.right, 43.5), -1.4, 1e-6);
  EXPECT_NEAR(y_at(c.left, 43.5), 1.4, 1e-6);
  EXPECT_NEAR(y_at(c.reference, 43.5), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(c.target_speed, 3.0);
  ASSERT_TRUE(c.line_up.has_value());
  EXPECT_NEAR(c.line_up->centre, 1.75, 1e-6);
  EXPECT_NEAR(c.window_s0 + c.line_up->s0, 40.9 - 3.5, 1e-3);
  EXPECT_NEAR(c.window_s0 + c.line_up->s1, 46.1 - 3.5, 1e-3);
  // Without the slack the same gap is the planner's, at the full margin.
  st.req.squeeze_slack = 0.0;
  const CorridorBuild off = build_corridor(st.req);
  EXPECT_TRUE(off.squeezed.empty());
  EXPECT_FALSE(off.line_up.has_value());
  EXPECT_NEAR(y_at(off.right, 43.5), -1.2, 1e-6);
}

// make_street's street with the squeeze slack at 0.5 m and two parked cars across from each
// other at x = 43.5: ours with its left side at y = ours_left, theirs with its right side at
// y = theirs_right.
Street slack_street(double ours_left, double theirs_right) {
  Street st = make_street(3.0, 0.1);
  st.req.squeeze_slack = 0.5;
  st.req.actors = {parked_beside(st.net, ours_left - 0.9, "ours"),
                   parked_beside(st.net, theirs_right + 0.9, "theirs")};
  return st;
}

TEST(Squeeze, OpenGapsWiderThanTheSlackOrClearOfTheReferenceAreNotSqueezed) {
  // 3.4 m: 2.8 m of corridor, above 2.268 + 0.5.
  Street wide = make_street(3.4, 0.1);
  wide.req.squeeze_slack = 0.5;
  EXPECT_TRUE(build_corridor(wide.req).squeezed.empty());
  // 2.9 m of gap between y = -2.2 and 0.7 (2.3 m of corridor, tight), but the lane's centre runs
  // clear of both cut-outs (y -1.9 and 0.4).
  const CorridorBuild c = build_corridor(slack_street(-2.2, 0.7).req);
  EXPECT_TRUE(c.squeezed.empty());
  EXPECT_FALSE(c.line_up.has_value());
  EXPECT_NEAR(y_at(c.reference, 43.5), -1.75, 1e-6);
}

TEST(Squeeze, ATightGapBesideOncomingTrafficIsNotSqueezed) {
  // The car in the ego's lane with its left side at y = -1.75 (cut out to -1.45, into the
  // reference). Across from it a parked car with its right side at y = 0.8 leaves 2.25 m of
  // corridor at the full margin (tight: squeezed); an oncoming car standing in its lane at the
  // same place (right side at y = 1.3, swept box cut out to y = 1.0) leaves 2.45 m, tight too,
  // but the gap is the oncoming driver's to give: not squeezed.
  Street parked = slack_street(-1.75, 0.8);
  parked.req.predict_oncoming = false;
  EXPECT_EQ(build_corridor(parked.req).squeezed.size(), 2u);
  Street oncoming = slack_street(-1.75, 0.8);
  oncoming.req.predict_oncoming = false;
  Actor& car = oncoming.req.actors[1];
  car.id = "oncoming";
  car.kind = Actor::Kind::kTraffic;
  car.box = {43.5, 2.2, planner::kPi, 4.6, 1.8};
  const CorridorBuild c = build_corridor(oncoming.req);
  EXPECT_NE(std::find(c.cut.begin(), c.cut.end(), "oncoming"), c.cut.end());
  EXPECT_NE(c.stop.reason, StopReason::kBlocked);
  EXPECT_TRUE(c.squeezed.empty());
  EXPECT_FALSE(c.line_up.has_value());
}

}  // namespace
}  // namespace sim
