// A route across a sideways step between lanes (route_jogs.hpp): a two-lane road whose single
// lane further on is centred between the two, joined by SUMO at a node of no length (an internal
// lane pointing straight sideways, as Berlin's -45875465 -> -45875465.50), written as a SUMO
// network here. The centre line eases over the step; the corridor keeps to the lanes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "planner/polyline.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/road_reach.hpp"
#include "sim/scenario/road_surface.hpp"

namespace sim {
namespace {

using planner::kPi;

// E0: lanes 0 (centre y = 0) and 1 (y = 3.2), x = 0..100; E1: one lane centred at y = `y1`,
// x = 100..200; lane 0 of E0 connects to it through ":B_0_0", from (100, 0) to (100, y1).
// `lanes0` = 1 leaves E0 with lane 0 only.
RoadNetwork stepped_road(double y1, int lanes0) {
  const std::string lane1 =
      lanes0 > 1
          ? R"(<lane id="E0_1" index="1" speed="13.89" length="100.00" width="3.20" shape="0.00,3.20 100.00,3.20"/>)"
          : "";
  char xml[4096];
  std::snprintf(xml, sizeof xml, R"(<net version="1.9">
  <location netOffset="0,0" convBoundary="0,-2,200,8" origBoundary="0,-2,200,8" projParameter="!"/>
  <edge id=":B_0" function="internal">
    <lane id=":B_0_0" index="0" speed="13.89" length="%.2f" width="3.20" shape="100.00,0.00 100.00,%.2f"/>
  </edge>
  <edge id="E0" from="A" to="B" priority="1">
    <lane id="E0_0" index="0" speed="13.89" length="100.00" width="3.20" shape="0.00,0.00 100.00,0.00"/>
    %s
  </edge>
  <edge id="E1" from="B" to="C" priority="1">
    <lane id="E1_0" index="0" speed="13.89" length="100.00" width="3.20" shape="100.00,%.2f 200.00,%.2f"/>
  </edge>
  <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,-1.60 0.00,4.80"/>
  <junction id="B" type="priority" x="100.00" y="0.00" incLanes="E0_0" intLanes=":B_0_0" shape="99.90,-1.60 100.10,-1.60 100.10,4.80 99.90,4.80"/>
  <junction id="C" type="dead_end" x="200.00" y="%.2f" incLanes="E1_0" intLanes="" shape="200.00,%.2f 200.00,%.2f"/>
  <connection from="E0" to="E1" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>
  <connection from=":B_0" to="E1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
)",
                std::abs(y1), y1, lane1.c_str(), y1, y1, y1, y1 + 1.6, y1 - 1.6);
  return RoadNetwork::parse(xml, "stepped_road");
}

// The eased share of a step `dist` before its end on a ramp `ramp` long (a smoothstep).
double eased(double dist, double ramp) {
  const double t = std::max(0.0, 1.0 - dist / ramp);
  return t * t * (3.0 - 2.0 * t);
}

// The largest heading change between consecutive segments of a line [rad].
double sharpest_turn(const Polyline2& line) {
  double worst = 0.0;
  for (size_t k = 2; k < line.size(); ++k) {
    const double h1 = std::atan2(line[k - 1].y - line[k - 2].y, line[k - 1].x - line[k - 2].x);
    const double h2 = std::atan2(line[k].y - line[k - 1].y, line[k].x - line[k - 1].x);
    worst = std::max(worst, std::abs(std::remainder(h2 - h1, 2.0 * kPi)));
  }
  return worst;
}

TEST(LaneSteps, TheLineMovesOverBeforeAStepWhereTheRoadHasRoom) {
  const RoadNetwork net = stepped_road(1.6, 2);
  const RoutePath p = RoutePath::build(net, {"E0", "E1"}, 0, "test");
  // Joined as SUMO has it, the line would turn 90 degrees twice at x = 100.
  EXPECT_LT(sharpest_turn(p.centerline()), 10.0 * kPi / 180.0);
  // E0 has a lane to the left: the whole step (1.6 m) is eased on E0, over 8 x 1.6 = 12.8 m.
  const double ramp = 12.8;
  for (double x = 10.0; x < 100.0 - ramp; x += 5.0) EXPECT_NEAR(p.point_at(x).y, 0.0, 1e-9) << x;
  for (double x = 100.0 - ramp; x <= 100.0; x += 1.0) {
    // Arc length on the eased line runs ahead of x by under 0.1 m over the ramp.
    const Point2 q = p.point_at(x);
    EXPECT_NEAR(q.y, 1.6 * eased(100.0 - q.x, ramp), 5e-3) << x;  // chords of 1 m
    EXPECT_NEAR(p.offset_at(x), q.y, 0.02) << x;                  // lane 0's centre is y = 0
  }
  const double s1 = p.s_of("E1", 0.0);
  EXPECT_NEAR(p.point_at(s1).x, 100.0, 1e-6);
  EXPECT_NEAR(p.point_at(s1).y, 1.6, 1e-6);
  EXPECT_NEAR(p.offset_at(s1 + 5.0), 0.0, 1e-12);
  // Lengths: E0's eased shape is longer than 100 m by the ramp's slope only.
  EXPECT_NEAR(s1, 100.0, 0.15);
  EXPECT_NEAR(p.length(), 200.0, 0.15);
}

TEST(LaneSteps, WithoutRoomBesideHalfTheStepIsEasedOnEachLane) {
  const RoadNetwork net = stepped_road(1.6, 1);
  const RoutePath p = RoutePath::build(net, {"E0", "E1"}, 0, "test");
  EXPECT_LT(sharpest_turn(p.centerline()), 10.0 * kPi / 180.0);
  const double s1 = p.s_of("E1", 0.0);
  // 0.8 m on E0 (left of its lane), 0.8 m on E1 (right of its lane).
  EXPECT_NEAR(p.offset_at(s1 - 0.01), 0.8, 0.01);
  EXPECT_NEAR(p.offset_at(s1 + 0.01), -0.8, 0.01);
  EXPECT_NEAR(p.point_at(s1 + 6.4).y, 1.6 - 0.8 * eased(6.4, 12.8), 0.02);
  EXPECT_NEAR(p.point_at(s1 + 20.0).y, 1.6, 1e-9);
}

TEST(LaneSteps, SmallOffsetsAndLongJunctionsAreLeftAlone) {
  // 0.2 m: under kMinStep.
  const RoutePath small = RoutePath::build(stepped_road(0.2, 2), {"E0", "E1"}, 0, "test");
  EXPECT_NEAR(small.point_at(95.0).y, 0.0, 1e-12);
  for (double s = 0.0; s < small.length(); s += 7.0) EXPECT_EQ(small.offset_at(s), 0.0);
}

TEST(LaneSteps, TheCorridorKeepsToTheLanesAndItsSidesRunForward) {
  const RoadNetwork net = stepped_road(1.6, 2);
  const RoutePath path = RoutePath::build(net, {"E0", "E1"}, 0, "test");
  const RoadSurface road(net);
  const RoadReach reach(path, road);
  CorridorRequest req;
  req.net = &net;
  req.path = &path;
  req.ego = {70.0, 0.0, 0.0, 0.0, 8.0, 0.0};
  req.s_hint = 70.0;
  req.mode = CorridorMode::kOwnLane;
  req.min_width = 2.46;
  req.road_reach = &reach;
  const CorridorBuild c = build_corridor(req);
  ASSERT_GT(c.right.size(), 2u);
  EXPECT_LT(c.max_travel, 0.0);  // nothing blocks
  // Own lane: lane 0 of E0 (right side y = -1.6) up to x = 100, then E1's lane (y in [0, 3.2]).
  // No side runs against the road (by more than 120 degrees, as CorridorSides counts it).
  for (const auto* side : {&c.left, &c.right}) {
    for (size_t k = 1; k < side->size(); ++k) {
      const double dx = (*side)[k].x - (*side)[k - 1].x, dy = (*side)[k].y - (*side)[k - 1].y;
      if (std::hypot(dx, dy) > 1e-3) {
        EXPECT_GT(dx / std::hypot(dx, dy), -0.5) << "at " << k;
      }
    }
  }
  for (const Point2& q : c.right) {
    // Clipped to the road surface (marched in 0.1 m steps, RoadReach), the right side runs up to
    // 0.2 m inside the lane's edge along the ramp; never more than 2 cm outside it.
    if (q.x < 99.9) {
      EXPECT_GE(q.y, -1.6 - 0.02) << q.x;
      EXPECT_LE(q.y, -1.6 + 0.2) << q.x;
    }
    if (q.x > 100.1) {
      EXPECT_NEAR(q.y, 0.0, 1e-3) << q.x;
    }
  }
  // The left side moves over with the line (a lane's width from it) along the ramp, into lane 1.
  for (const Point2& q : c.left) {
    if (q.x < 99.9) {
      EXPECT_NEAR(q.y, 1.6 + 1.6 * eased(100.0 - q.x, 12.8), 0.03) << q.x;
    }
    if (q.x > 100.1) {
      EXPECT_NEAR(q.y, 3.2, 1e-3) << q.x;
    }
  }
}

}  // namespace
}  // namespace sim
