// "Don't block the junction": the junction stretches of a route path, and which junction a
// planned stop would block, against stops placed by hand and a route of the Bad Hersfeld map.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/loop/junction_clear.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;

TEST(JunctionSpans, JoinAJunctionClusterAcrossItsShortEdges) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/real_bad_hersfeld.net.xml");
  const RoutePath path = RoutePath::build(
      net, {"-157535160", "-26135695#1", "902040675", "902040674#0", "902040674#1", "-128341584"},
      0, "f");
  const std::vector<JunctionSpan> spans = junction_spans(path);
  ASSERT_FALSE(spans.empty());
  for (size_t k = 1; k < spans.size(); ++k) EXPECT_GE(spans[k].a - spans[k - 1].b, 1.0);
  // Every internal lane lies in one span; a normal lane lies in none unless shorter than 1 m
  // between two internal ones (the 0.2 m edge 902040674#0).
  const auto span_of = [&](double s) {
    for (size_t k = 0; k < spans.size(); ++k)
      if (spans[k].a - 1e-9 <= s && s <= spans[k].b + 1e-9) return static_cast<int>(k);
    return -1;
  };
  bool short_edge_seen = false;
  for (const PathPiece& p : path.pieces()) {
    const double mid = p.s0 + 0.5 * p.length;
    if (p.lane->internal) {
      EXPECT_GE(span_of(p.s0), 0) << p.lane->id;
      EXPECT_EQ(span_of(p.s0), span_of(p.s0 + p.length)) << p.lane->id;
    } else if (p.lane->edge == "902040674#0") {
      short_edge_seen = true;
      EXPECT_LT(p.length, 1.0);
      EXPECT_GE(span_of(mid), 0);
    } else if (p.length > 2.0) {
      EXPECT_EQ(span_of(mid), -1) << p.lane->id;
    }
  }
  EXPECT_TRUE(short_edge_seen);
}

// Two junctions: [50, 60] and [100, 104]; the route ends at 200 m.
const std::vector<JunctionSpan> kSpans = {{50.0, 60.0}, {100.0, 104.0}};

PlannedStop stop_at(double ego_front, double speed, double stop_front) {
  return {ego_front, speed, stop_front, stop_front - 4.9, 200.0};
}

TEST(JunctionBlocked, AStopWithTheBodyInAJunctionNotYetEnteredBlocksIt) {
  EXPECT_EQ(junction_blocked(kSpans, stop_at(30.0, 5.0, 52.0)), 0);   // front just inside
  EXPECT_EQ(junction_blocked(kSpans, stop_at(30.0, 5.0, 63.0)), 0);   // rear still inside
  EXPECT_EQ(junction_blocked(kSpans, stop_at(30.0, 5.0, 64.9)), -1);  // rear at its end: clear
  EXPECT_EQ(junction_blocked(kSpans, stop_at(30.0, 5.0, 49.0)), -1);  // stops before it
  EXPECT_EQ(junction_blocked(kSpans, stop_at(30.0, 5.0, 101.0)), 1);  // past one, in the next
}

TEST(JunctionBlocked, NotOnceEnteredNorWhereTheCarCannotStopBeforeNorAtTheRouteEnd) {
  EXPECT_EQ(junction_blocked(kSpans, stop_at(51.0, 2.0, 62.0)), -1);  // the front is inside
  // 10 m/s needs 100 / 6 = 16.7 m at 3 m/s^2: past 32.8 m (the hold point 49.5 m less that) it
  // is too late.
  EXPECT_EQ(junction_blocked(kSpans, stop_at(32.0, 10.0, 55.0), 3.0, 0.5), 0);
  EXPECT_EQ(junction_blocked(kSpans, stop_at(33.5, 10.0, 55.0), 3.0, 0.5), -1);
  const std::vector<JunctionSpan> at_end = {{190.0, 198.0}};
  EXPECT_EQ(junction_blocked(at_end, stop_at(150.0, 5.0, 197.0)), -1);
}

TEST(JunctionAhead, TheNextJunctionWithinTheSlackOfItsStart) {
  EXPECT_EQ(junction_ahead(kSpans, 20.0, 0.0), 0);
  EXPECT_EQ(junction_ahead(kSpans, 51.0, 0.0), -1);  // inside
  EXPECT_EQ(junction_ahead(kSpans, 51.0, 2.0), 0);   // inside by less than the slack
  EXPECT_EQ(junction_ahead(kSpans, 70.0, 0.0), 1);
  EXPECT_EQ(junction_ahead(kSpans, 120.0, 0.0), -1);
}

}  // namespace
}  // namespace sim
