// Route paths: the lanes along a route and their centre line, checked against closed forms on
// roads made in memory and against the network's own lanes on a map.

#include <gtest/gtest.h>

#include <cmath>

#include "../loop/fake/fake_roads.hpp"
#include "sim/io/errors.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;

TEST(RoutePath, StraightRoadIsItsLane) {
  const RoadNetwork net = fake::straight_road(100.0, 2);
  const RoutePath p = RoutePath::build(net, {"E0"}, 1, "f");
  ASSERT_EQ(p.pieces().size(), 1u);
  EXPECT_NEAR(p.length(), 100.0, 1e-9);
  for (double s : {0.0, 12.5, 99.0}) {
    EXPECT_NEAR(p.point_at(s).x, s, 1e-9);
    EXPECT_NEAR(p.point_at(s).y, 3.2, 1e-9);  // lane 1 of 3.2 m lanes
    EXPECT_NEAR(p.heading_at(s), 0.0, 1e-9);
    EXPECT_NEAR(p.s_of("E0", s), s, 1e-9);
  }
  EXPECT_EQ(p.s_of("E7", 3.0), -1.0);
  // Clamped at the ends.
  EXPECT_NEAR(p.point_at(-5.0).x, 0.0, 1e-9);
  EXPECT_NEAR(p.point_at(150.0).x, 100.0, 1e-9);
  const planner::Projection pr = p.project_near({40.0, 4.2}, 35.0);
  EXPECT_NEAR(pr.s, 40.0, 1e-9);
  EXPECT_NEAR(pr.dist, 1.0, 1e-9);  // left of the direction is positive
  const Polyline2 sl = p.slice(10.0, 20.0);
  ASSERT_GE(sl.size(), 2u);
  EXPECT_NEAR(sl.front().x, 10.0, 1e-9);
  EXPECT_NEAR(sl.back().x, 20.0, 1e-9);
  EXPECT_TRUE(p.turns().empty());
}

TEST(RoutePath, BendFollowsItsCircle) {
  const double R = 40.0, angle = 1.2;
  const RoadNetwork net = fake::curved_road(R, angle);
  const RoutePath p = RoutePath::build(net, {"E0"}, 0, "f");
  // The arc is sampled every metre: chords, a little shorter than the arc.
  EXPECT_LT(p.length(), R * angle);
  EXPECT_GT(p.length(), R * angle * (1.0 - 1e-3));
  for (double s = 0.0; s < p.length(); s += 7.0) {
    const Point2 q = p.point_at(s);
    EXPECT_NEAR(std::hypot(q.x, q.y - R), R, 2e-3) << s;
    EXPECT_NEAR(p.heading_at(s), s / R, 0.02) << s;
  }
}

TEST(RoutePath, JoinsEdgesThroughTheJunctionsInternalLanes) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/straight_2lane.net.xml");
  const RoutePath p = RoutePath::build(net, {"E0", "E1"}, 0, "f");
  ASSERT_GE(p.pieces().size(), 3u);
  EXPECT_EQ(p.pieces().front().route_index, 0);
  EXPECT_EQ(p.pieces().back().route_index, 1);
  bool internal = false;
  double length = 0.0;
  for (size_t k = 0; k < p.pieces().size(); ++k) {
    const PathPiece& pc = p.pieces()[k];
    internal |= pc.route_index == -1;
    EXPECT_NEAR(pc.s0, length, 1e-6) << k;  // the pieces follow each other without a gap
    length += pc.length;
  }
  EXPECT_TRUE(internal);
  EXPECT_NEAR(p.length(), length, 1e-6);
  // A position on the second edge maps onto the path beyond the first edge and the junction.
  const double s = p.s_of("E1", 10.0);
  EXPECT_NEAR(s, p.pieces().back().s0 + 10.0, 0.5);
  // The path's point there is the lane's own point.
  double h = 0.0;
  const Point2 q = lane_point(*net.lane("E1", 0), 10.0, 0.0, &h);
  EXPECT_NEAR(p.point_at(s).x, q.x, 0.05);
  EXPECT_NEAR(p.point_at(s).y, q.y, 0.05);
  // Edges that do not connect are refused, naming the file.
  try {
    RoutePath::build(net, {"E1", "E0"}, 0, "s.yaml");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
  }
}

}  // namespace
}  // namespace sim
