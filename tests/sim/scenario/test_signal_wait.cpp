// How long the traffic lights on a route may hold a car (signal_wait.hpp): the longest run of
// phases in which a link is not green, around the cycle, and the sum over a route's junctions.

#include <gtest/gtest.h>

#include "sim/io/errors.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/signal_wait.hpp"

namespace sim {
namespace {

std::vector<SignalPhase> phases(const std::vector<std::pair<double, std::string>>& p) {
  std::vector<SignalPhase> out;
  for (const auto& [d, s] : p) out.push_back({d, s});
  return out;
}

TEST(SignalWait, TheLongestRedRunsOverYellowAndRedPhasesAroundTheCycle) {
  // Link 0: green 30, then yellow 3 + red 40 + red-yellow 2 = 45. Link 1 is red in phases 0
  // (30 s) and 3 (2 s), which are neighbours around the cycle: 32. Link 2 has a minor green
  // ('g') and an 's' (stop, then go): never held.
  const std::vector<SignalPhase> p = phases({{30, "Grg"}, {3, "yGs"}, {40, "rGg"}, {2, "urg"}});
  EXPECT_DOUBLE_EQ(longest_red(p, 0), 3.0 + 40.0 + 2.0);
  EXPECT_DOUBLE_EQ(longest_red(p, 1), 30.0 + 2.0);
  EXPECT_DOUBLE_EQ(longest_red(p, 2), 0.0);
  // A link beyond the states, a negative link, no phases, a link never green: no wait counted.
  EXPECT_DOUBLE_EQ(longest_red(p, 3), 0.0);
  EXPECT_DOUBLE_EQ(longest_red(p, -1), 0.0);
  EXPECT_DOUBLE_EQ(longest_red({}, 0), 0.0);
  EXPECT_DOUBLE_EQ(longest_red(phases({{10, "r"}, {5, "y"}}), 0), 0.0);
}

// A - E0 -> B (light "tl" on both lanes of E0 -> E1) - E1 -> C (no light) - E2 -> D. The light
// is actuated: its phases last up to maxDur.
constexpr const char* kNet = R"(<net version="1.9">
  <edge id="E0" from="A" to="B" priority="1">
    <lane id="E0_0" index="0" speed="13.89" length="50.00" shape="0,0 50,0"/>
    <lane id="E0_1" index="1" speed="13.89" length="50.00" shape="0,3.2 50,3.2"/>
  </edge>
  <edge id="E1" from="B" to="C" priority="1">
    <lane id="E1_0" index="0" speed="13.89" length="50.00" shape="60,0 110,0"/>
    <lane id="E1_1" index="1" speed="13.89" length="50.00" shape="60,3.2 110,3.2"/>
  </edge>
  <edge id="E2" from="C" to="D" priority="1">
    <lane id="E2_0" index="0" speed="13.89" length="50.00" shape="120,0 170,0"/>
  </edge>
  <tlLogic id="tl" type="actuated" programID="0" offset="0">
    <phase duration="20" minDur="5" maxDur="50" state="Gr"/>
    <phase duration="3" state="yr"/>
    <phase duration="20" minDur="5" maxDur="60" state="rG"/>
    <phase duration="3" state="ry"/>
  </tlLogic>
  <tlLogic id="tl" type="static" programID="1" offset="0">
    <phase duration="90" state="rr"/>
  </tlLogic>
  <connection from="E0" to="E1" fromLane="0" toLane="0" tl="tl" linkIndex="0"/>
  <connection from="E0" to="E1" fromLane="1" toLane="1" tl="tl" linkIndex="1"/>
  <connection from="E1" to="E2" fromLane="0" toLane="0"/>
</net>
)";

TEST(SignalWait, ARouteWaitsTheLongestRedOfEachLightItsEdgesPassThrough) {
  const RoadNetwork net = RoadNetwork::parse(kNet, "lights");
  ASSERT_NE(net.signal("tl"), nullptr);
  ASSERT_EQ(net.signal("tl")->size(), 4u);                  // the first program only
  EXPECT_DOUBLE_EQ((*net.signal("tl"))[0].duration, 50.0);  // maxDur
  EXPECT_DOUBLE_EQ((*net.signal("tl"))[1].duration, 3.0);   // duration without maxDur
  // Link 0 is held 3 + 60 + 3 s, link 1 3 + 50 + 3 s (phases 3, 0 and 1, around the cycle):
  // the route E0 -> E1 waits the longer of its lanes' connections, 66 s; E1 -> E2 has no light.
  EXPECT_DOUBLE_EQ(route_signal_wait(net, {"E0", "E1", "E2"}), 66.0);
  EXPECT_DOUBLE_EQ(route_signal_wait(net, {"E1", "E2"}), 0.0);
  EXPECT_DOUBLE_EQ(route_signal_wait(net, {"E0"}), 0.0);
}

TEST(SignalWait, APhaseWithoutADurationNamesTheLightInTheError) {
  std::string xml = kNet;
  xml.replace(xml.find(R"(<phase duration="3" state="yr"/>)"), 32, R"(<phase state="yr"/>)");
  try {
    RoadNetwork::parse(xml, "lights");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tlLogic tl.phase.duration"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("lights"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sim
