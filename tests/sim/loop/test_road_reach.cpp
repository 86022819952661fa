// The road surface's reach beside a path (RoadReach) and the corridor clipped to it: two one-way
// carriageways of one street separated by a traffic island, written as a SUMO network here.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "planner/polyline.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/road_reach.hpp"
#include "sim/scenario/road_surface.hpp"

namespace sim {
namespace {

// Eastbound E0 (one lane, 3 m wide, centre y = 0) and westbound W0 (one lane, 3 m wide, centre
// y = 3 + island), both 200 m long between junctions A and B; island = 0: adjacent lanes.
RoadNetwork divided_street(double island) {
  const double yw = 3.0 + island;
  char xml[2048];
  std::snprintf(xml, sizeof xml, R"(<net version="1.9">
  <location netOffset="0,0" convBoundary="0,-2,200,8" origBoundary="0,-2,200,8" projParameter="!"/>
  <edge id="E0" from="A" to="B" priority="1">
    <lane id="E0_0" index="0" speed="13.89" length="200.00" width="3.00" shape="0.00,0.00 200.00,0.00"/>
  </edge>
  <edge id="W0" from="B" to="A" priority="1">
    <lane id="W0_0" index="0" speed="13.89" length="200.00" width="3.00" shape="200.00,%.2f 0.00,%.2f"/>
  </edge>
  <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="W0_0" intLanes="" shape="0.00,-1.50 0.00,1.50"/>
  <junction id="B" type="dead_end" x="200.00" y="0.00" incLanes="E0_0" intLanes="" shape="200.00,1.50 200.00,-1.50"/>
</net>
)",
                yw, yw);
  return RoadNetwork::parse(xml, "divided_street");
}

struct Street {
  RoadNetwork net;
  RoutePath path;
  RoadSurface road;
  RoadReach reach;
  explicit Street(double island)
      : net(divided_street(island)),
        path(RoutePath::build(net, {"E0"}, 0, "test")),
        road(net),
        reach(path, road) {}
};

TEST(RoadReach, StopsAtTheRoadsEdgeBesideAnIsland) {
  const Street s(2.0);
  // The road is the 3 m lane (half width 1.5) plus the surface's 0.1 m tolerance, found by
  // marching 0.1 m steps: the last on-road sample is 1.5-1.6 m out on both sides (1.6 is on the
  // boundary itself).
  for (const int side : {1, -1}) {
    EXPECT_GE(s.reach.least(50.0, 150.0, side), 1.5 - 1e-9);
    EXPECT_LE(s.reach.least(50.0, 150.0, side), 1.6 + 1e-9);
  }
}

TEST(RoadReach, CrossesASeamButNotAnIsland) {
  // A 0.5 m strip between the lanes (0.3 m off the road with the tolerance on each side) is a
  // seam of the map: the reach goes on to the far edge of the westbound lane, 3.5 + 1.5 + 0.1 m.
  const Street seam(0.5);
  EXPECT_NEAR(seam.reach.least(50.0, 150.0, 1), 5.05, 0.05 + 1e-9);
  // Adjacent lanes: 3 + 1.5 + 0.1.
  const Street joined(0.0);
  EXPECT_NEAR(joined.reach.least(50.0, 150.0, 1), 4.55, 0.05 + 1e-9);
  // Nothing beyond 8 m (the cap) on a wide road: unlimited.
  const Street island(2.0);
  EXPECT_TRUE(std::isinf(RoadReach(island.path, island.road, 0.5, 0.1, 1.0).least(50, 150, 1)));
}

// Eastbound E0 as above and a westbound lane W0 that forks off beside it: its centre runs from
// y = 3 at x = 0 (touching E0) to y = 7 at x = 40, so the island between them is a wedge whose
// off-road width (the gap less the 0.1 m tolerance on each side) grows by 0.1 m per metre.
RoadNetwork forking_street() {
  return RoadNetwork::parse(R"(<net version="1.9">
  <location netOffset="0,0" convBoundary="0,-2,200,9" origBoundary="0,-2,200,9" projParameter="!"/>
  <edge id="E0" from="A" to="B" priority="1">
    <lane id="E0_0" index="0" speed="13.89" length="200.00" width="3.00" shape="0.00,0.00 200.00,0.00"/>
  </edge>
  <edge id="W0" from="C" to="A" priority="1">
    <lane id="W0_0" index="0" speed="13.89" length="40.20" width="3.00" shape="40.00,7.00 0.00,3.00"/>
  </edge>
  <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="W0_0" intLanes="" shape="0.00,-1.50 0.00,4.50"/>
  <junction id="B" type="dead_end" x="200.00" y="0.00" incLanes="E0_0" intLanes="" shape="200.00,1.50 200.00,-1.50"/>
  <junction id="C" type="dead_end" x="40.00" y="7.00" incLanes="" intLanes="" shape="40.00,5.50 40.00,8.50"/>
</net>
)",
                            "forking_street");
}

TEST(RoadReach, StopsAtTheThinTipOfAnIslandWhereTwoRoadsFork) {
  const RoadNetwork net = forking_street();
  const RoutePath path = RoutePath::build(net, {"E0"}, 0, "test");
  const RoadSurface road(net);
  const RoadReach reach(path, road);
  // From x = 4 m on, the wedge is off the road (0.2-0.5 m along a ray up to x = 7 m: each ray alone
  // would cross it as a seam). It joins the island's wide part (from x = 7 m), so it is the
  // road's edge: the reach is E0's half width plus the tolerance, not W0's far edge (4.6 m on).
  for (double x = 4.0; x < 30.0; x += 0.5) {
    EXPECT_GE(reach.least(x, x, 1), 1.5 - 1e-9) << x;
    EXPECT_LE(reach.least(x, x, 1), 1.6 + 1e-9) << x;
  }
  // Where the lanes still touch (under 0.2 m apart), the road goes on across W0.
  EXPECT_GT(reach.least(0.5, 0.5, 1), 4.5);
}

TEST(CorridorBuilder, ClipsTheSidesToTheRoadSurface) {
  const Street s(2.0);
  CorridorRequest req;
  req.net = &s.net;
  req.path = &s.path;
  req.ego = {60.0, 0.0, 0.0, 0.0, 8.0, 0.0};
  req.s_hint = 60.0;
  req.mode = CorridorMode::kWholeRoad;
  req.min_width = 2.96;
  // Whole road: the westbound lane counts as the opposite lanes (left extent 1.5 + 3 m), across
  // the island.
  const CorridorBuild unclipped = build_corridor(req);
  for (const Point2& p : unclipped.left) EXPECT_NEAR(p.y, 4.5, 1e-6);
  req.road_reach = &s.reach;
  const CorridorBuild clipped = build_corridor(req);
  // The left side at the reach (1.5-1.6 m, see above), the right one at the lane's edge.
  const double level = s.reach.least(0.0, 200.0, 1);
  for (const Point2& p : clipped.left) EXPECT_NEAR(p.y, level, 1e-6);
  EXPECT_LE(level, 1.6 + 1e-9);
  for (const Point2& p : clipped.right) EXPECT_NEAR(p.y, -1.5, 1e-6);
  EXPECT_LT(clipped.max_travel, 0.0);  // 3.1 m wide: not blocked for the 2.96 m rule
}

}  // namespace
}  // namespace sim
