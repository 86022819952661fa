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
