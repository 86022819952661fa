// The ego model against closed forms, the separating-axis check, the road surface, the network
// reader and the scenario loader's errors.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/io/errors.hpp"
#include "sim/io/geometry.hpp"
#include "sim/loop/ego.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;
using planner::kPi;

TEST(Ego, StraightLineWithConstantJerk) {
  EgoVehicle ego({0, 0, 0, 0, 5.0, 1.0});
  const double j = 0.5;
  for (int k = 0; k < 200; ++k) ego.step({j, 0.0}, 0.01);
  const double t = 2.0;
  EXPECT_NEAR(ego.state().x, 5.0 * t + 0.5 * 1.0 * t * t + j * t * t * t / 6.0, 1e-9);
  EXPECT_NEAR(ego.state().v, 5.0 + 1.0 * t + 0.5 * j * t * t, 1e-9);
  EXPECT_NEAR(ego.state().a, 1.0 + j * t, 1e-12);
  EXPECT_NEAR(ego.state().y, 0.0, 1e-12);
}

TEST(Ego, CircleAtConstantCurvatureAndSpeed) {
  const double kappa = 0.1, v = 4.0;
  EgoVehicle ego({0, 0, 0, kappa, v, 0.0});
  for (int k = 0; k < 300; ++k) ego.step({0.0, 0.0}, 0.01);
  const double ang = kappa * v * 3.0;
  EXPECT_NEAR(ego.state().x, std::sin(ang) / kappa, 1e-7);
  EXPECT_NEAR(ego.state().y, (1.0 - std::cos(ang)) / kappa, 1e-7);
  EXPECT_NEAR(ego.state().theta, ang, 1e-9);
}

TEST(Ego, StopsWithoutRollingBack) {
  EgoVehicle ego({0, 0, 0, 0, 1.0, -2.0});
  double last_x = 0.0;
  for (int k = 0; k < 300; ++k) {
    ego.step({0.0, 0.0}, 0.01);
    EXPECT_GE(ego.state().x, last_x - 1e-12);
    last_x = ego.state().x;
  }
  EXPECT_EQ(ego.state().v, 0.0);
  EXPECT_NEAR(ego.state().x, 0.25, 0.02);  // v^2 / (2 |a|)
}

TEST(Ego, FollowsThePlansControlsStepByStep) {
  const std::vector<planner::Control> u = {{1, 0}, {2, 0}, {3, 0}};
  bool ex = false;
  EXPECT_EQ(plan_control(u, 0.1, 0.0, &ex).j, 1);
  EXPECT_EQ(plan_control(u, 0.1, 0.15, &ex).j, 2);
  EXPECT_FALSE(ex);
  plan_control(u, 0.1, 0.31, &ex);
  EXPECT_TRUE(ex);
}

TEST(Collision, SeparatingAxes) {
  const OrientedBox a{0, 0, 0, 4, 2};
  EXPECT_TRUE(overlap(a, {3.9, 0, 0, 4, 2}));
  EXPECT_FALSE(overlap(a, {4.1, 0, 0, 4, 2}));
  // Rotated by 45 degrees: its corner reaches sqrt(2) * 1 = 1.41 from its centre.
  EXPECT_FALSE(overlap(a, {3.5, 0, kPi / 4, 2, 2}));
  EXPECT_TRUE(overlap(a, {3.3, 0, kPi / 4, 2, 2}));
  // Corner to corner along the diagonal: no overlap although the bounding circles overlap.
  EXPECT_FALSE(overlap(a, {4.2, 2.2, 0, 4, 2}));
  EXPECT_NEAR(distance(a, {6.0, 0, 0, 4, 2}), 2.0, 1e-12);
  EXPECT_NEAR(distance(a, {4.2, 2.2, 0, 4, 2}), std::hypot(0.2, 0.2), 1e-12);
  EXPECT_EQ(distance(a, {1, 1, 0.3, 4, 2}), 0.0);
}

TEST(Footprint, FromTheRearAxle) {
  planner::VehicleParams v;
  const OrientedBox b = footprint({10, 5, kPi / 2, 0, 0, 0}, v);
  EXPECT_NEAR(b.x, 10.0, 1e-12);
  EXPECT_NEAR(b.y, 5.0 + v.rear_axle_to_center(), 1e-12);
  EXPECT_DOUBLE_EQ(b.length, v.length);
}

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
std::string scenario_error(const std::string& yaml) {
  const std::string dir = testing::TempDir();
  const std::string file = dir + "/s.yaml";
  std::ofstream(file) << yaml;
  try {
    const Scenario s = load_scenario(file);
    const RoadNetwork net = RoadNetwork::load(s.map);
    validate_scenario(s, net);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string sub(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string base(const std::string& ego_extra = "", const std::string& top_extra = "") {
  return "name: t\nmap: " + kMaps + "/straight_2lane.net.xml\nduration: 10\n" + top_extra +
         "ego:\n  route: [E0, E1]\n  start: {lane: 0, pos: 5.0, speed: 3.0}\n"
         "  goal: {edge: E1, pos: 50.0}\n  target_speed: 10.0\n" +
         ego_extra;
}

TEST(Scenario, ValidFileLoads) { EXPECT_EQ(scenario_error(base()), ""); }

TEST(Scenario, ErrorsNameTheFileAndField) {
  struct Case {
    std::string yaml, expect;
  };
  const std::vector<Case> cases = {
      {"name: t\nmap: [", "malformed YAML"},
      {base("", "speedd: 3\n"), "speedd: unknown key"},
      {base("  colour: red\n"), "ego.colour: unknown key"},
      {"name: t\nmap: x.net.xml\nduration: 10\n", "ego: missing"},
      {sub(base(), "speed: 3.0", "speed: -1.0"),
       "ego.start.speed: expected a number in [0, 70] m/s, got -1"},
      {sub(base(), "speed: 3.0", "speed: fast"), "ego.start.speed: expected a number, got 'fast'"},
      {sub(base(), "speed: 3.0", "speed: .nan"), "ego.start.speed: expected a finite number"},
      {sub(base(), "[E0, E1]", "[E0, E7]"), "ego.route[1]: edge 'E7' is not in the map"},
      {sub(base(), "[E0, E1]", "[E1, E0]"), "ego.route[1]: edge 'E0' does not connect to 'E1'"},
      {sub(base(), "lane: 0, pos: 5.0", "lane: 4, pos: 5.0"),
       "ego.start.lane: edge 'E0' has no lane 4"},
      {sub(base(), "edge: E1, pos: 50.0", "edge: E1, pos: 500.0"), "ego.goal.pos: beyond the end"},
      {base("", "parked:\n  - {edge: E0, lane: 0, pos: 40, lat: 2.0}\n"),
       "parked[0].lat: the car's centre is off its lane"},
      {base("", "parked:\n  - {edge: E0, lane: 0, pos: 400}\n"), "parked[0].pos: beyond the end"},
      {base("", "corridor: {lanes: everything}\n"), "corridor.lanes: expected own_lane"},
      {base("", "planner: {time_budget: 3}\n"), "planner.time_budget: unknown planner parameter"},
      {base("", "planner: {linear_solver: pardiso}\n"), "planner.linear_solver: expected ldl"},
      {base("", "expect: win\n"), "expect: expected one of"},
      {sub(base(), "straight_2lane.net.xml", "missing.net.xml"), "cannot open the network file"},
      {base("", "traffic: {flows: [{route: [E0], period: 0}]}\n"),
       "traffic.flows[0].period: expected a number in [0.5, 3600] s, got 0"},
      {base("", "traffic: {route_file: nope.rou.xml}\n"), "traffic.route_file: file not found"},
  };
  for (const Case& c : cases) {
    const std::string e = scenario_error(c.yaml);
    EXPECT_NE(e.find(c.expect), std::string::npos)
        << "expected '" << c.expect << "', got '" << e << "'";
  }
}

TEST(Scenario, PlannerOverridesApply) {
  const std::string file = testing::TempDir() + "/o.yaml";
  std::ofstream(file) << base("",
                              "planner: {time_budget_ms: 30, limits: {a_min: -3.0}, weights.lat: "
                              "2.5, horizon: 5, linear_solver: mumps}\n");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.planner.options.time_budget_ms, 30.0);
  EXPECT_EQ(s.planner.limits.a_min, -3.0);
  EXPECT_EQ(s.planner.weights.lat, 2.5);
  EXPECT_EQ(s.planner.horizon, 5.0);
  EXPECT_EQ(s.planner.dt, planner::kDefaultDt);
  EXPECT_EQ(s.planner.options.linear_solver, "mumps");
  // The closed loop's own default, and the planner's for what the scenario leaves alone.
  EXPECT_TRUE(s.planner.options.guess_follows_corridor);
  EXPECT_EQ(s.planner.options.tol, planner::SolverOptions{}.tol);
}

// The README's example scenario is a valid scenario: it loads, checks against its map, and its
// loop settings and flow arrive as written.
TEST(Scenario, ReadmeExampleLoads) {
  std::ifstream in(TESTBED_README);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto intro = text.find("**Scenario files**");
  ASSERT_NE(intro, std::string::npos);
  const auto begin = text.find("```yaml\n", intro);
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  const std::string block = text.substr(begin + 8, end - begin - 8);
  // Laid out as in the repository: the map path is relative to the scenario's folder.
  const std::filesystem::path root = std::filesystem::path(testing::TempDir()) / "readme_example";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "scenarios");
  std::filesystem::create_directory_symlink(kMaps, root / "maps");
  std::ofstream(root / "scenarios/readme.yaml") << block;
  Scenario s;
  ASSERT_NO_THROW(s = load_scenario((root / "scenarios/readme.yaml").string()));
  const RoadNetwork net = RoadNetwork::load(s.map);
  EXPECT_NO_THROW(validate_scenario(s, net));
  EXPECT_EQ(s.name, "junction_turn_parked");
  EXPECT_EQ(s.loop.plan_period, 0.1);
  EXPECT_EQ(s.loop.ego_step, 0.01);
  ASSERT_EQ(s.flows.size(), 1u);
  EXPECT_EQ(s.flows[0].period, 4.0);
  EXPECT_EQ(s.planner.options.linear_solver, "ldl");
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

TEST(SimplifyPolyline, DropsStraightRunsAndKeepsArcsWithinTheTolerance) {
  // A straight run of 100 points, a quarter circle of radius 3 m sampled every 0.1 m, and a
  // second straight run.
  planner::Polyline2 pts;
  for (int i = 0; i < 100; ++i) pts.push_back({0.1 * i, 0.0});
  const int arc = 47;
  for (int i = 0; i <= arc; ++i) {
    const double a = 0.5 * planner::kPi * i / arc;
    pts.push_back({10.0 + 3.0 * std::sin(a), 3.0 - 3.0 * std::cos(a)});
  }
  for (int i = 1; i <= 50; ++i) pts.push_back({13.0, 3.0 + 0.1 * i});
  const double tol = 1e-4;
  const planner::Polyline2 s = simplify_polyline(pts, tol);
  EXPECT_EQ(s.front().x, pts.front().x);
  EXPECT_EQ(s.back().y, pts.back().y);
  EXPECT_LT(s.size(), static_cast<size_t>(arc + 4));  // the straight runs went
  // The arc stays: over two of its steps it bulges 1.7 mm from the chord.
  EXPECT_GT(s.size(), static_cast<size_t>(arc / 2));
  for (const auto& p : pts) {
    double d = INFINITY;
    for (size_t i = 0; i + 1 < s.size(); ++i)
      d = std::min(d, point_segment_distance(p, s[i], s[i + 1]));
    EXPECT_LE(d, tol + 1e-12);
  }
  EXPECT_EQ(simplify_polyline({{0, 0}, {1, 1}}, tol).size(), 2u);
  EXPECT_TRUE(simplify_polyline({}, tol).empty());
}

}  // namespace
}  // namespace sim
