// End-to-end runs of the testbed executable (each in its own process: libsumo holds one
// simulation per process), asserting on outcomes and figures from the files it writes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/loop/corridor_builder.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = TESTBED_SCENARIOS;
const std::string kTestbed = TESTBED_EXE;
// Runs whose outcome a test asserts replace the 50 ms wall-clock cutoff by an iteration budget,
// as campaigns do: then nothing depends on the machine's speed or load (see the README).
const std::string kBudget = "--iteration-budget 60";

struct RunOut {
  int exit_code = -1;
  fs::path dir;
  nlohmann::json summary;
};

RunOut run(const std::string& scenario, const std::string& extra = "") {
  RunOut r;
  r.dir = fs::path(testing::TempDir()) /
          ("run_" + fs::path(scenario).stem().string() + "_" + std::to_string(::getpid()) + "_" +
           std::to_string(std::rand()));
  fs::remove_all(r.dir);
  const std::string cmd = kTestbed + " run " + scenario + " --out " + r.dir.string() + " " + extra +
                          " > " + (r.dir.string() + ".log") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  r.exit_code = WEXITSTATUS(rc);
  if (fs::exists(r.dir / "summary.json")) {
    std::ifstream in(r.dir / "summary.json");
    r.summary = nlohmann::json::parse(in);
  }
  return r;
}

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) head.push_back(c);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < head.size() && std::getline(ss, c, ','); ++k) row[head[k]] = c;
    rows.push_back(row);
  }
  return rows;
}

TEST(ClosedLoop, PassesAParkedCarWithClearance) {
  const RunOut r = run(kScenarios + "/straight_parked_car.yaml", kBudget);
  ASSERT_EQ(r.exit_code, 0) << r.summary.dump(2);
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_TRUE(r.summary["collisions"].empty());
  EXPECT_GT(r.summary["min_clearance_m"]["parked"].get<double>(), 0.3);
  EXPECT_EQ(r.summary["planner_failed_cycles"], 0);
  // The ego really moved over: it passed beside the car with its rectangle clear of it (the
  // harness's own check), so its lateral position changed by more than a metre.
  double y_max = -INFINITY, y0 = NAN;
  for (const auto& row : read_csv(r.dir / "trajectory.csv")) {
    const double y = std::stod(row.at("y"));
    if (std::isnan(y0)) y0 = y;
    y_max = std::max(y_max, y);
  }
  EXPECT_GT(y_max - y0, 1.0);
  // Parked cars stay exactly where the scenario put them, for the whole run.
  const Scenario sc = load_scenario(kScenarios + "/straight_parked_car.yaml");
  const RoadNetwork net = RoadNetwork::load(sc.map);
  const OrientedBox want = parked_box(net, sc.parked[0]);
  int rows = 0;
  for (const auto& row : read_csv(r.dir / "actors.csv")) {
    if (row.at("id") != "parked_0") continue;
    ++rows;
    EXPECT_NEAR(std::stod(row.at("x")), want.x, 1e-6);
    EXPECT_NEAR(std::stod(row.at("y")), want.y, 1e-6);
    EXPECT_NEAR(std::stod(row.at("theta")), want.heading, 1e-6);
  }
  EXPECT_GT(rows, 300);
  // Everything a renderer and a reproduction need is there.
  for (const char* f : {"trajectory.csv", "actors.csv", "cycles.csv", "plans.csv", "corridors.csv",
                        "scenario.yaml", "run.json"}) {
    EXPECT_TRUE(fs::exists(r.dir / f)) << f;
  }
}

TEST(ClosedLoop, StopsBeforeABlockedLane) {
  const RunOut r = run(kScenarios + "/blocked_lane.yaml", kBudget);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.summary["outcome"], "stuck");
  EXPECT_TRUE(r.summary["collisions"].empty());
  // The front bumper stays behind where the gap closes (the parked car opposite the van, its
  // rear at x = 71 - 2.3 on this straight street), but it got close: it did not stop early.
  double x_max = -INFINITY;
  for (const auto& row : read_csv(r.dir / "trajectory.csv"))
    x_max = std::max(x_max, std::stod(row.at("x")));
  EXPECT_LT(x_max + 4.0, 71.0 - 2.3);
  EXPECT_GT(x_max + 4.0, 60.0);
}

TEST(ClosedLoop, TrafficAheadAndBehindWithoutCollision) {
  const RunOut r = run(kScenarios + "/traffic_ahead_behind.yaml", kBudget);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_TRUE(r.summary["collisions"].empty());
  EXPECT_GT(r.summary["min_clearance_m"]["traffic"].get<double>(), 0.5);
  // The slow car ahead made the ego follow it: it never drove much faster than 7 m/s for long.
  int fast = 0, total = 0;
  for (const auto& row : read_csv(r.dir / "trajectory.csv")) {
    ++total;
    fast += std::stod(row.at("v")) > 9.0;
  }
  EXPECT_LT(fast, total / 4);
}

TEST(ClosedLoop, TurnsThroughAJunction) {
  const RunOut r = run(kScenarios + "/grid_right_turn.yaml", kBudget);
  EXPECT_EQ(r.exit_code, 0) << r.summary.dump(2);
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_TRUE(r.summary["collisions"].empty());
}

// An oncoming car waits beyond the row of parked cars the ego passes in its lane (World::
// hold_traffic, corridor_builder.hpp's holds): it comes to a stand in the street, past the row's
// last car and clear of every parked car, and drives on afterwards. Without the hold the run
// ended planner_failure at 13.3 s (no car of the flow ever stops on this free street).
TEST(ClosedLoop, OncomingTrafficWaitsBeyondTheRowTheEgoPasses) {
  const std::string file = kScenarios + "/real_berlin_oncoming_waits_for_pass.yaml";
  const RunOut r = run(file, kBudget + " --no-plans");
  ASSERT_EQ(r.exit_code, 0) << r.summary.dump(2);
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_TRUE(r.summary["collisions"].empty());
  EXPECT_GE(r.summary["traffic_holds"].get<int>(), 1);
  const Scenario sc = load_scenario(file);
  const RoadNetwork net = RoadNetwork::load(sc.map);
  std::vector<OrientedBox> parked;
  for (const ParkedCar& c : sc.parked) parked.push_back(parked_box(net, c));
  // The row: the first three cars (the fourth is 32 m on). Its first and last car.
  const Point2 first{parked[0].x, parked[0].y}, last{parked[2].x, parked[2].y};
  const auto dist = [](Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); };
  std::map<std::string, double> stood_at, max_speed_after;
  for (const auto& row : read_csv(r.dir / "actors.csv")) {
    const std::string& id = row.at("id");
    if (id.rfind("flow1.", 0) != 0) continue;  // the oncoming flow
    const double t = std::stod(row.at("t")), v = std::stod(row.at("speed"));
    const Point2 p{std::stod(row.at("x")), std::stod(row.at("y"))};
    if (v < 0.05 && !stood_at.count(id)) {
      stood_at[id] = t;
      EXPECT_GT(dist(p, first), dist(last, first) + 10.0) << id << " stood before the row's end";
      for (const OrientedBox& b : parked)
        EXPECT_GT(dist(p, {b.x, b.y}), 8.0) << id << " stood beside a parked car";
    }
    if (stood_at.count(id)) max_speed_after[id] = std::max(max_speed_after[id], v);
  }
  ASSERT_FALSE(stood_at.empty()) << "no oncoming car waited";
  for (const auto& [id, t] : stood_at) EXPECT_GT(max_speed_after[id], 5.0) << id << " at " << t;
}

TEST(ClosedLoop, RunsOverTraciToo) {
  const RunOut r = run(kScenarios + "/lane_change.yaml", "--traci --no-plans " + kBudget);
  EXPECT_EQ(r.exit_code, 0) << r.summary.dump(2);
  EXPECT_EQ(r.summary["outcome"], "success");
  EXPECT_FALSE(fs::exists(r.dir / "plans.csv"));
  // The same simulation as in-process libsumo: the same ego path and traffic, byte for byte.
  const RunOut l = run(kScenarios + "/lane_change.yaml", "--no-plans " + kBudget);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(r.dir / "trajectory.csv"), slurp(l.dir / "trajectory.csv"));
  EXPECT_EQ(slurp(r.dir / "actors.csv"), slurp(l.dir / "actors.csv"));
}

// Two runs of the same scenario give the same files byte for byte (with the iteration budget, so
// that no cycle's wall-clock cutoff can differ between them).
TEST(ClosedLoop, ReproducesAnIdenticalRun) {
  const RunOut a = run(kScenarios + "/standstill_start.yaml", "--no-plans " + kBudget);
  const RunOut b = run(kScenarios + "/standstill_start.yaml", "--no-plans " + kBudget);
  ASSERT_EQ(a.exit_code, 0) << a.summary.dump(2);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(a.dir / "trajectory.csv"), slurp(b.dir / "trajectory.csv"));
  EXPECT_EQ(slurp(a.dir / "actors.csv"), slurp(b.dir / "actors.csv"));
}

// The one end-to-end run with the real 50 ms wall-clock cutoff, as a user runs it: whether the
// clock cuts cycles off depends on the machine and its load, so this asserts only what does not:
// the run finishes with an outcome, and its summary counts exactly the cut-off and failed cycles
// that its cycles.csv records (a cut-off cycle drives its best feasible iterate if it has one,
// else it is a failed cycle), and calls the run reproducible exactly when none was cut off.
TEST(ClosedLoop, RealCutoffRunCountsWhatTheClockCutOff) {
  const RunOut r = run(kScenarios + "/straight_parked_car.yaml", "--no-plans");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code << r.summary.dump(2);
  ASSERT_TRUE(r.summary.contains("outcome")) << r.dir;
  EXPECT_EQ(r.summary["expected"], "success");
  std::ifstream in(r.dir / "run.json");
  const nlohmann::json rj = nlohmann::json::parse(in);
  EXPECT_EQ(rj["planner"]["time_budget_ms"], 50.0);
  EXPECT_EQ(rj["planner"]["iteration_budget"], 0);
  const auto rows = read_csv(r.dir / "cycles.csv");
  ASSERT_EQ(static_cast<int>(rows.size()), r.summary["cycles"].get<int>());
  ASSERT_GT(rows.size(), 10u);
  int cut_with = 0, cut_without = 0, failed = 0;
  for (const auto& row : rows) {
    const bool cut = row.at("cut_off") == "1", fell_back = row.at("fallback") == "1";
    failed += fell_back;
    cut_with += cut && !fell_back;
    cut_without += cut && fell_back;
  }
  EXPECT_EQ(r.summary["planner_failed_cycles"].get<int>(), failed);
  EXPECT_EQ(r.summary["time_cutoff_with_feasible_iterate"].get<int>(), cut_with);
  EXPECT_EQ(r.summary["time_cutoff_without_feasible_iterate"].get<int>(), cut_without);
  EXPECT_EQ(r.summary["time_cutoff_cycles"].get<int>(), cut_with + cut_without);
  EXPECT_EQ(r.summary["reproducible"].get<bool>(), cut_with + cut_without == 0);
}

// With an iteration budget instead of the wall clock, a run depends on nothing but its inputs:
// the real-map run with the most planner work gives identical files twice, and says so.
TEST(ClosedLoop, IterationBudgetMakesRunsMachineIndependent) {
  const RunOut a =
      run(kScenarios + "/real_berlin_curbstops.yaml", "--no-plans --iteration-budget 60");
  const RunOut b =
      run(kScenarios + "/real_berlin_curbstops.yaml", "--no-plans --iteration-budget 60");
  ASSERT_EQ(a.exit_code, 0) << a.summary.dump(2);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(a.dir / "trajectory.csv"), slurp(b.dir / "trajectory.csv"));
  EXPECT_EQ(a.summary["time_cutoff_cycles"], 0);
  EXPECT_EQ(a.summary["reproducible"], true);
  // Each solve within its budget (a cycle's iterations count a stall retry's cold solve too,
  // which has three times the cycle's: run_settings.cpp's rescue_options).
  for (const auto& row : read_csv(a.dir / "cycles.csv")) {
    const int all = std::stoi(row.at("iterations")), retry = std::stoi(row.at("retry_iterations"));
    EXPECT_LE(all - retry, 60) << "cycle " << row.at("cycle");
    EXPECT_LE(retry, 3 * 60) << "cycle " << row.at("cycle");
  }
  std::ifstream in(a.dir / "run.json");
  const nlohmann::json rj = nlohmann::json::parse(in);
  EXPECT_EQ(rj["planner"]["iteration_budget"], 60);
  EXPECT_EQ(rj["planner"]["max_iterations"], 60);
  // A budget must be positive.
  EXPECT_EQ(run(kScenarios + "/lane_change.yaml", "--iteration-budget 0").exit_code, 2);
}

// Every cycle's problem recorded and re-solved by planner_bench --replay from the same warm-start
// data gives the closed loop's iterations cycle by cycle (with an iteration budget, nothing
// depends on the machine); the stall retry's cold solve is counted and says which plan was kept.
TEST(ClosedLoop, RecordedProblemsReplayToTheSameIterations) {
  // hairpin_parked re-solves 8 of its 213 cycles cold (5 keep the cold plan); 6 start cold.
  // (oncoming_wait_behind_parked, used before, no longer stalls once: its cycle 46 did.)
  const RunOut a = run(kScenarios + "/hairpin_parked.yaml",
                       "--no-plans --record-problems --iteration-budget 60");
  ASSERT_EQ(a.exit_code, 0) << a.summary.dump(2);
  ASSERT_TRUE(fs::exists(a.dir / "problems.bin"));
  const fs::path out = a.dir.string() + "_replay";
  fs::remove_all(out);
  const std::string cmd = std::string(PLANNER_BENCH) + " --replay " + a.dir.string() +
                          " --configs default --out " + out.string() + " > " + out.string() +
                          ".log 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << cmd;
  const auto loop = read_csv(a.dir / "cycles.csv");
  const auto replay = read_csv(out / "replay" / "hairpin_parked" / "cycles_default.csv");
  ASSERT_EQ(loop.size(), replay.size());
  ASSERT_EQ(static_cast<int>(loop.size()), a.summary["cycles"].get<int>());
  int retried = 0, warm = 0;
  for (size_t k = 0; k < loop.size(); ++k) {
    SCOPED_TRACE("cycle " + loop[k].at("cycle"));
    ASSERT_EQ(loop[k].at("cycle"), replay[k].at("cycle"));
    const int all = std::stoi(loop[k].at("iterations"));
    const int retry = std::stoi(loop[k].at("retry_iterations"));
    EXPECT_EQ(std::stoi(replay[k].at("iterations")), all - retry);
    if (!loop[k].at("kept").empty()) {
      ++retried;
      EXPECT_TRUE(loop[k].at("kept") == "warm" || loop[k].at("kept") == "cold");
      EXPECT_GT(retry, 0);
      EXPECT_EQ(replay[k].at("retried"), "1");
    } else {
      EXPECT_EQ(retry, 0);
      EXPECT_EQ(replay[k].at("status"), loop[k].at("status"));
      EXPECT_EQ(replay[k].at("warm_started"), loop[k].at("warm_start"));
    }
    warm += replay[k].at("warm_started") == "1";
  }
  EXPECT_EQ(a.summary["retried_cycles"].get<int>(), retried);
  EXPECT_GE(retried, 1);
  EXPECT_GT(warm, static_cast<int>(loop.size()) - 10);
  EXPECT_EQ(a.summary["time_cutoff_with_feasible_iterate"].get<int>() +
                a.summary["time_cutoff_without_feasible_iterate"].get<int>(),
            a.summary["time_cutoff_cycles"].get<int>());
}

TEST(Testbed, BadInputExitsTwoAndLeavesNoFinishedRun) {
  const fs::path dir = fs::path(testing::TempDir()) / "bad_inputs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string good = kScenarios + "/straight_parked_car.yaml";
  auto write = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::ifstream in(good);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
    // Relative map paths are resolved against the scenario's folder.
    const std::string map_from = "../maps/";
    const auto m = text.find(map_from);
    if (m != std::string::npos)
      text.replace(m, map_from.size(), std::string(TESTBED_SCENARIOS) + "/../maps/");
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  struct Case {
    std::string file, message;
  };
  const std::vector<Case> cases = {
      {write("missing_map.yaml", "straight_2lane.net.xml", "nowhere.net.xml"),
       "cannot open the network file"},
      {write("bad_edge.yaml", "route: [E0, E1]", "route: [E0, Q9]"), "ego.route[1]"},
      {write("negative_speed.yaml", "speed: 3.0", "speed: -3.0"), "ego.start.speed"},
      {write("off_lane.yaml", "lat: -0.6", "lat: -3.0"), "parked[0].lat"},
      {write("malformed.yaml", "ego:", "ego: [["), "malformed YAML"},
  };
  for (const Case& c : cases) {
    const fs::path out = dir / (fs::path(c.file).stem().string() + "_out");
    const std::string log = out.string() + ".log";
    const int rc = std::system(
        (kTestbed + " run " + c.file + " --out " + out.string() + " 2> " + log).c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 2) << c.file;
    std::ifstream in(log);
    const std::string err((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(err.find(c.file), std::string::npos) << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(out / "summary.json"));
  }
  // A folder that holds another run's results is not overwritten.
  const fs::path used = dir / "used";
  fs::create_directories(used);
  std::ofstream(used / "summary.json") << "{}";
  const int rc = std::system(
      (kTestbed + " run " + good + " --out " + used.string() + " 2> /dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  std::ifstream in(used / "summary.json");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "{}");
  EXPECT_EQ(WEXITSTATUS(std::system((kTestbed + " run --help > /dev/null").c_str())), 0);
  EXPECT_EQ(WEXITSTATUS(std::system((kTestbed + " run 2> /dev/null").c_str())), 2);
}

// An error inside SUMO (here a routes file with an unknown edge) ends the run as `error` with
// SUMO's message: exit 2 and a summary that says so.
TEST(Testbed, SumoErrorEndsTheRunAsError) {
  const fs::path dir = fs::path(testing::TempDir()) / "sumo_error";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(kScenarios + "/traffic_ahead_behind.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("../maps/"), 8, std::string(TESTBED_SCENARIOS) + "/../maps/");
  text.replace(text.find("traffic:\n"), 9, "traffic:\n  route_file: bad.rou.xml\n");
  std::ofstream(dir / "s.yaml") << text;
  std::ofstream(dir / "bad.rou.xml") << "<routes>\n<vehicle id=\"v\" depart=\"3\"><route "
                                        "edges=\"E0 NOPE\"/></vehicle>\n</routes>\n";
  const RunOut r = run((dir / "s.yaml").string(), kBudget);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.summary["outcome"], "error");
  EXPECT_NE(r.summary["reason"].get<std::string>().find("NOPE"), std::string::npos)
      << r.summary["reason"];
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

// Every shipped scenario ends with the outcome it expects, run as campaigns run it (the iteration
// budget instead of the wall clock, so that the outcome does not depend on the machine's load).
class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, EndsWithItsExpectedOutcome) {
  const RunOut r = run(kScenarios + "/" + GetParam() + ".yaml", "--no-plans " + kBudget);
  EXPECT_EQ(r.exit_code, 0) << r.summary.dump(2);
  EXPECT_TRUE(r.summary["collisions"].empty());
}

std::vector<std::string> shipped() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kScenarios)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScenario, ::testing::ValuesIn(shipped()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace sim
