// Route paths: the lanes along a route and their centre line, checked against closed forms on
// roads made in memory and against the network's own lanes on a map.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

namespace sim {
namespace {

// Headings every 0.5 m over `length` metres, turning by `angle` [rad] uniformly over
// [turn_from, turn_from + turn_length] and straight elsewhere.
void bend_samples(double length, double turn_from, double turn_length, double angle,
                  double heading0, std::vector<double>* s, std::vector<double>* h) {
  for (double u = 0.0; u <= length + 1e-9; u += 0.5) {
    const double f = std::clamp((u - turn_from) / turn_length, 0.0, 1.0);
    s->push_back(u);
    h->push_back(std::remainder(heading0 + f * angle, 2.0 * planner::kPi));
  }
}

// On a uniform arc the tightest part is the whole arc: its radius, widened by the room that the
// tangent arc over the whole turn may take at its middle.
TEST(TightestTurnRadius, UniformArcIsItsRadiusWidenedOverTheWholeTurn) {
  const double R = 8.0, angle = 12.5 / R;  // about 90 degrees over 12.5 m, on the samples
  std::vector<double> s, h;
  bend_samples(R * angle + 10.0, 5.0, R * angle, angle, 0.3, &s, &h);
  const double room = 1.0;
  const double expected = R + room / (1.0 / std::cos(0.5 * angle) - 1.0);
  EXPECT_NEAR(tightest_turn_radius(s, h, room), expected, 1e-6);
  // Without room it is the arc's own radius.
  EXPECT_NEAR(tightest_turn_radius(s, h, 0.0), R, 1e-6);
}

// A V-shaped turn: 150 degrees within 2 m between straight legs. Averaged over a 15 m passage the
// radius would be 5.7 m; the tightest part is far below the car's 4.9 m even with the room of a
// junction.
TEST(TightestTurnRadius, VTurnIsAsTightAsItsCorner) {
  const double angle = 150.0 * planner::kPi / 180.0;
  std::vector<double> s, h;
  bend_samples(15.0, 6.5, 2.0, angle, 0.0, &s, &h);
  EXPECT_GT(15.0 / angle, 4.9);
  const double r = tightest_turn_radius(s, h, 2.5);
  EXPECT_LT(r, 4.9);
  // The corner alone: 2 m over 150 degrees, plus 2.5 m / (1 / cos 75 deg - 1).
  EXPECT_NEAR(r, 2.0 / angle + 2.5 / (1.0 / std::cos(0.5 * angle) - 1.0), 1e-6);
}

// Mirrored (a right turn) and across the +-pi seam of the headings, the same radius.
TEST(TightestTurnRadius, MirroredAndWrappedTurnsAgree) {
  const double angle = 100.0 * planner::kPi / 180.0;
  std::vector<double> s, h, sm, hm, sw, hw;
  bend_samples(20.0, 5.0, 6.0, angle, 0.2, &s, &h);
  bend_samples(20.0, 5.0, 6.0, -angle, -0.2, &sm, &hm);
  bend_samples(20.0, 5.0, 6.0, angle, 2.9, &sw, &hw);  // crosses pi
  const double r = tightest_turn_radius(s, h, 0.5);
  EXPECT_TRUE(std::isfinite(r));
  EXPECT_NEAR(tightest_turn_radius(sm, hm, 0.5), r, 1e-9);
  EXPECT_NEAR(tightest_turn_radius(sw, hw, 0.5), r, 1e-9);
}

// A kink under kTurnKinkAngle is cut within the lane: no turn. Degenerate input: none either.
TEST(TightestTurnRadius, KinksAndDegenerateInputAreNoTurn) {
  std::vector<double> s, h;
  bend_samples(10.0, 5.0, 0.5, 0.9 * kTurnKinkAngle, 0.0, &s, &h);
  EXPECT_TRUE(std::isinf(tightest_turn_radius(s, h)));
  EXPECT_TRUE(std::isinf(tightest_turn_radius({}, {})));
  EXPECT_TRUE(std::isinf(tightest_turn_radius({0.0}, {1.0})));
  EXPECT_TRUE(std::isinf(tightest_turn_radius({0.0, 1.0}, {0.0})));
  // A U-turn (180 degrees) is not widened: its own radius.
  std::vector<double> su, hu;
  bend_samples(20.0, 5.0, 10.0, planner::kPi, 0.0, &su, &hu);
  EXPECT_NEAR(tightest_turn_radius(su, hu, 2.5), 10.0 / planner::kPi, 1e-6);
}

// The V-shaped fork of Bad Hersfeld (hersfeld_passable-55 at 4b182ec,
// scenarios/real_hersfeld_v_turn.yaml): the passage's average radius is above the car's, its
// tightest part below; RoutePath::turns reports the latter.
TEST(RoutePath, VShapedForkTurnsAsTightlyAsItsTightestPart) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/real_bad_hersfeld.net.xml");
  const RoutePath p = RoutePath::build(net, {"-244486735#1", "104709810#0"}, 0, "f");
  const std::vector<PathTurn> turns = p.turns();
  ASSERT_EQ(turns.size(), 1u);
  const PathTurn& t = turns[0];
  EXPECT_GT(std::abs(t.angle), 130.0 * planner::kPi / 180.0);
  EXPECT_GT((t.s1 - t.s0) / std::abs(t.angle), 4.9);  // the passage's average
  EXPECT_LT(t.radius, 4.9);
}

}  // namespace
}  // namespace sim
