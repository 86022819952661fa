// Scenario files: loading, errors naming the file and the field, planner overrides, the README's
// example.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/io/errors.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;

// Each test (and each process: ctest runs them in parallel) writes a file of its own.
std::string scenario_error(const std::string& yaml) {
  const std::string file = testing::TempDir() + "/" +
                           testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + ".yaml";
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

// The loop section is read through the field table of loop_settings.hpp: every field, each
// checked against its range with an error naming `loop.<field>`.
TEST(Scenario, LoopSectionReadsEveryFieldOfTheTable) {
  const std::string file = testing::TempDir() + "/loop.yaml";
  std::ofstream(file) << base("",
                              "loop: {plan_period: 0.2, ego_step: 0.005, obstacle_margin: "
                              "0.45, stuck_time: 7.5, max_failed_cycles: 3, "
                              "goal_tolerance: 2.25}\n");
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.loop.plan_period, 0.2);
  EXPECT_EQ(s.loop.ego_step, 0.005);
  EXPECT_EQ(s.loop.obstacle_margin, 0.45);
  EXPECT_EQ(s.loop.stuck_time, 7.5);
  EXPECT_EQ(s.loop.max_failed_cycles, 3);
  EXPECT_EQ(s.loop.goal_tolerance, 2.25);
  EXPECT_NE(scenario_error(base("", "loop: {max_failed_cycles: 0}\n"))
                .find("loop.max_failed_cycles: expected a number in [1, 100000], got 0"),
            std::string::npos);
  EXPECT_NE(scenario_error(base("", "loop: {plan_period: 0.05, ego_step: 0.06}\n"))
                .find("loop.ego_step: expected a number in [0.001, 0.05] s (at most "
                      "loop.plan_period), got 0.06"),
            std::string::npos);
  EXPECT_NE(scenario_error(base("", "loop: {stuck_time: 0}\n"))
                .find("loop.stuck_time: expected a number in (0, 3600] s, got 0"),
            std::string::npos);
  EXPECT_NE(scenario_error(base("", "loop: {ego: 1}\n")).find("loop.ego: unknown key"),
            std::string::npos);
}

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

// One default car: a scenario without a vehicle, and one that gives the default car's length and
// wheelbase without a rear overhang, both drive the car of planner::VehicleParams (0.9 m rear
// overhang); another length and wheelbase get the same share (0.9 of 1.9 m) of the overhangs.
TEST(Scenario, VehicleDefaultsAreTheOneDefaultCar) {
  const std::string file = testing::TempDir() + "/vehicle_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(file) << base();
  const planner::VehicleParams none = load_scenario(file).ego.vehicle;
  EXPECT_EQ(none.length, 4.9);
  EXPECT_EQ(none.width, 1.9);
  EXPECT_EQ(none.wheelbase, 3.0);
  EXPECT_EQ(none.rear_overhang, 0.9);
  std::ofstream(file) << base("  vehicle: {length: 4.9, wheelbase: 3.0}\n");
  EXPECT_EQ(load_scenario(file).ego.vehicle.rear_overhang, 0.9);
  std::ofstream(file) << base("  vehicle: {length: 4.4, width: 1.8, wheelbase: 2.5}\n");
  EXPECT_NEAR(load_scenario(file).ego.vehicle.rear_overhang, 0.9 / 1.9 * 1.9, 1e-12);
  std::ofstream(file) << base("  vehicle: {length: 4.0, width: 1.8, wheelbase: 2.5}\n");
  EXPECT_NEAR(load_scenario(file).ego.vehicle.rear_overhang, 0.9 / 1.9 * 1.5, 1e-12);
  std::filesystem::remove(file);
}

// A YAML null (null, ~ or nothing) lifts the wall-clock cutoff; other fields need a value.
TEST(Scenario, ANullTimeBudgetMeansNoCutoff) {
  const std::string file = testing::TempDir() + "/n.yaml";
  for (const char* none : {"null", "~", ""}) {
    std::ofstream(file) << base("", std::string("planner: {time_budget_ms: ") + none + "}\n");
    EXPECT_FALSE(load_scenario(file).planner.options.time_budget_ms.has_value()) << none;
  }
  EXPECT_NE(scenario_error(base("", "planner: {tol: ~}\n")).find("planner.tol: expected a value"),
            std::string::npos);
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
