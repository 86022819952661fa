// Road networks and the road surface read from SUMO networks.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/io/errors.hpp"
#include "sim/io/geometry.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/road_surface.hpp"

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;

TEST(RoadSurface, LanesAndJunctions) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/straight_2lane.net.xml");
  const RoadSurface road(net);
  EXPECT_TRUE(road.on_road({50, -6.9}));
  EXPECT_TRUE(road.on_road({50, -0.1}));
  EXPECT_FALSE(road.on_road({50, 0.3}));
  EXPECT_FALSE(road.on_road({50, -7.3}));
  EXPECT_TRUE(road.on_road({200, -3.0}));  // the junction between E0 and E1
}

// A lane bent by 90 degrees: its mitred outer corner reaches h / cos 45 from the vertex, the
// capsules only h.
TEST(RoadSurface, MiterWedgeFillsTheOuterCornerOfABend) {
  const double h = 1.6;
  const auto w = miter_wedge({-10, 0}, {0, 0}, {0, 10}, h);  // a left turn: the corner is right
  ASSERT_TRUE(w.has_value());
  ASSERT_EQ(w->size(), 5u);
  EXPECT_TRUE(inside_polygon({1.5, -1.5}, *w));   // 2.12 m from the vertex, inside the mitre
  EXPECT_FALSE(inside_polygon({1.7, -1.7}, *w));  // beyond the mitre's point (1.6, -1.6)
  EXPECT_FALSE(inside_polygon({-1.0, 1.0}, *w));  // the inner side
  EXPECT_FALSE(miter_wedge({-10, 0}, {0, 0}, {10, 0}, h).has_value());  // straight on
  // A turn of 160 degrees is clipped at 2 h along each side instead of reaching 9 h out.
  const double c = std::cos(M_PI * 160 / 180), s = std::sin(M_PI * 160 / 180);
  const auto sharp = miter_wedge({-10, 0}, {0, 0}, {10 * c, 10 * s}, h);
  ASSERT_TRUE(sharp.has_value());
  for (const Point2& p : *sharp) EXPECT_LE(std::hypot(p.x, p.y), std::hypot(h, 2 * h) + 1e-9);
}

// Bad Hersfeld's 50463835 and 50463834#0, the two directions of a street, run 3.2 m apart
// (their width) and kink by 85 degrees at (415, 398). The capsules of the two lanes leave a
// sliver between them at the kink, which the road-departure check took for off the road
// (hersfeld_passable-66's corner at (414.798, 398.883), 0.13 m outside either capsule).
TEST(RoadSurface, TwoLanesSideBySideMeetWithoutAGapAtASharpKink) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/real_bad_hersfeld.net.xml");
  const RoadSurface road(net);
  EXPECT_TRUE(road.on_road({414.798, 398.883}, 0.0));
  // The outer lane's apex (415.13, 396.41): along its outer bisector the mitred corner ends
  // 1.6 / cos(42.5 deg) = 2.17 m out.
  const Point2 apex{415.13, 396.41}, out{0.0714, -0.9974};
  EXPECT_TRUE(road.on_road({apex.x + 2.0 * out.x, apex.y + 2.0 * out.y}, 0.0));
  EXPECT_FALSE(road.on_road({apex.x + 2.4 * out.x, apex.y + 2.4 * out.y}, 0.0));
}

TEST(RoadNetwork, ReadsLanesConnectionsAndInternalLanes) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/urban_grid.net.xml");
  const Lane* l = net.lane("J01toJ11_0");
  ASSERT_NE(l, nullptr);
  EXPECT_DOUBLE_EQ(l->width, 3.5);
  EXPECT_GE(l->shape.size(), 2u);
  const auto cons = net.connections("J01toJ11", 0, "J11toJ12");
  ASSERT_EQ(cons.size(), 1u);
  // The left turn at the signal drives through two internal lanes.
  EXPECT_EQ(net.via_lanes(*cons[0]).size(), 2u);
  ASSERT_NE(net.opposite(*net.edge("J01toJ11")), nullptr);
  EXPECT_EQ(net.opposite(*net.edge("J01toJ11"))->id, "J11toJ01");
  // The real map: sidewalks are not for cars.
  const RoadNetwork berlin = RoadNetwork::load(kMaps + "/real_berlin_adlershof.net.xml");
  EXPECT_FALSE(berlin.lane("-178028204#9", 0)->passenger);
  EXPECT_TRUE(berlin.lane("-178028204#9", 1)->passenger);
}

TEST(RoadNetwork, ErrorsNameTheFile) {
  EXPECT_THROW(RoadNetwork::load("/nonexistent/x.net.xml"), InputError);
  const std::string bad = testing::TempDir() + "/bad.net.xml";
  std::ofstream(bad) << "<net><edge id=\"a\"><lane id=\"a_0\" shape=\"0,0 1\"/></edge></net>";
  try {
    RoadNetwork::load(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a_0.shape"), std::string::npos) << e.what();
  }
  std::ofstream(bad) << "<net><edge id=";
  EXPECT_THROW(RoadNetwork::load(bad), InputError);
}

// Writes a scenario file from text and returns the error the loader or validator gives.

}  // namespace
}  // namespace sim
