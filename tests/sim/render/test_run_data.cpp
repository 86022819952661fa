// A run folder read back: every file of a hand-written run (not one the loop wrote), the
// nearest-sample look-ups, and the settings of run.json through the field table.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "sim/io/errors.hpp"
#include "sim/io/loop_settings.hpp"
#include "sim/loop/run_scenario.hpp"
#include "sim/loop/run_settings.hpp"
#include "sim/render/run_data.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

fs::path write_run(const std::string& name, const std::string& run_json) {
  const fs::path d = fs::path(testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "summary.json") << R"({"scenario": "hand", "cycles": 2})";
  std::ofstream(d / "run.json") << run_json;
  std::ofstream(d / "trajectory.csv") << "t,x,y,theta,kappa,v,a\n0,0,0,0,0,1,0\n0.1,0.1,0,0,0,1,0\n"
                                         "0.2,0.2,0.01,0.1,0.02,1.1,0.5\n";
  std::ofstream(d / "actors.csv") << "t,id,kind,x,y,theta,length,width,speed\n"
                                     "0,parked_0,parked,10,-1,0,4.5,1.8,0\n"
                                     "0,car_1,traffic,30,3,3.14,4.6,1.9,8\n"
                                     "0.1,parked_0,parked,10,-1,0,4.5,1.8,0\n";
  std::ofstream(d / "cycles.csv") << "cycle,t,status,iterations,solve_ms,warm_start,fallback\n"
                                     "0,0,optimal,12,3.5,0,0\n1,0.1,timeout,60,9.25,1,1\n";
  std::ofstream(d / "plans.csv") << "cycle,kind,k,t,x,y,theta,kappa,v,a,j,dkappa\n"
                                    "0,plan,0,0,0,0,0,0,1,0,0.5,0.01\n"
                                    "0,plan,1,0.1,0.1,0,0,0,1,0,0,0\n"
                                    "0,guess,0,0,0,0,0,0,1,0,0,0\n";
  std::ofstream(d / "corridors.csv") << "cycle,kind,x,y\n0,reference,0,0\n0,reference,50,0\n"
                                        "0,left,0,2\n0,left,50,2\n0,right,0,-2\n0,right,50,-2\n";
  std::ofstream(d / "corridors_used.csv") << "cycle,kind,x,y\n0,reference,0,0\n0,reference,49,0\n"
                                             "0,left,0,1.9\n0,left,49,1.9\n0,right,0,-1.9\n"
                                             "0,right,49,-1.9\n";
  std::ofstream(d / "road.csv") << "kind,id,width,x,y\nlane,E0_0,3.2,0,0\nlane,E0_0,3.2,50,0\n"
                                   "junction,J1,0,50,-2\njunction,J1,0,52,0\njunction,J1,0,50,2\n";
  return d;
}

const std::string kRunJson = R"({
  "vehicle": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.8},
  "circles": {"offsets": [0.0, 2.7], "radius": 1.3},
  "planner": {"dt": 0.2, "horizon": 5.0, "time_budget_ms": 40.0, "iteration_budget": 60,
              "linear_solver": "mumps"},
  "limits": {"a_max": 2.0, "kappa_max": 0.2, "dkappa_max": 0.2},
  "weights": {"terminal": 1.5}
})";

TEST(RunData, ReadsEveryFileOfAHandWrittenRun) {
  const RunData r = load_run(write_run("run_data_hand", kRunJson).string());
  EXPECT_EQ(r.vehicle.wheelbase, 2.7);
  EXPECT_EQ(r.vehicle.rear_overhang, 0.8);
  EXPECT_EQ(r.circles.offsets.size(), 2u);
  EXPECT_EQ(r.circles.radius, 1.3);
  // The settings through the table; what run.json leaves out keeps its default.
  EXPECT_EQ(r.settings.dt, 0.2);
  EXPECT_EQ(r.settings.horizon, 5.0);
  EXPECT_EQ(r.settings.options.time_budget_ms, 40.0);
  EXPECT_EQ(r.settings.options.linear_solver, "mumps");
  EXPECT_EQ(r.settings.limits.a_max, 2.0);
  EXPECT_EQ(r.settings.limits.a_min, planner::Limits{}.a_min);
  EXPECT_EQ(r.settings.weights.terminal, 1.5);
  ASSERT_EQ(r.trajectory.size(), 3u);
  EXPECT_EQ(r.trajectory[2].s.a, 0.5);
  ASSERT_EQ(r.cycles.size(), 2u);
  EXPECT_EQ(r.cycles[1].status, "timeout");
  EXPECT_EQ(r.cycles[1].iterations, 60);
  EXPECT_TRUE(r.cycles[1].warm_start);
  EXPECT_TRUE(r.cycles[1].fallback);
  ASSERT_EQ(r.plans.at(0).states.size(), 2u);
  EXPECT_EQ(r.plans.at(0).controls[0].dkappa, 0.01);
  EXPECT_EQ(r.plans.at(0).guess.size(), 1u);
  EXPECT_EQ(r.corridors.at(0).left.back().x, 50.0);
  EXPECT_EQ(r.used_corridors.at(0).left.back().y, 1.9);
  ASSERT_EQ(r.road.lanes.size(), 1u);
  EXPECT_EQ(r.road.lanes[0].shape.size(), 2u);
  ASSERT_EQ(r.road.junctions.size(), 1u);
  EXPECT_EQ(r.road.junctions[0].size(), 3u);
  // Nearest samples.
  EXPECT_EQ(r.ego_at(0.19).x, 0.2);
  EXPECT_EQ(r.actors_at(0.02).size(), 2u);
  EXPECT_EQ(r.actors_at(0.09).size(), 1u);
  EXPECT_EQ(r.actors_at(0.0)[1].kind, "traffic");
  // Without plans: none read.
  const RunData lean = load_run(write_run("run_data_lean", kRunJson).string(), false);
  EXPECT_TRUE(lean.plans.empty());
  EXPECT_TRUE(lean.used_corridors.empty());
  // A run.json without "loop" (before it was recorded): the defaults.
  for (const LoopField& f : loop_fields()) EXPECT_EQ(f.get(r.loop), f.get(LoopSettings{})) << f.key;
}

// A run's loop settings written by the loop (run_json, as run_scenario writes run.json) and read
// back by load_run, every field of the table compared, each set to a value other than its
// default so that a field the reader skipped would show.
TEST(RunData, LoopSettingsRoundTripThroughRunJson) {
  const std::map<std::string, double> values = {
      {"plan_period", 0.05},      {"ego_step", 0.005},        {"obstacle_margin", 0.45},
      {"stuck_time", 7.5},        {"max_failed_cycles", 4.0}, {"goal_tolerance", 2.5},
      {"oncoming_terminal", 2.0}, {"squeeze_margin", 0.05},   {"squeeze_speed", 2.0},
      {"squeeze_slack", 0.25}};
  Scenario sc;
  sc.name = "loop_round_trip";
  for (const LoopField& f : loop_fields()) {
    ASSERT_TRUE(values.count(f.key)) << "no test value for loop." << f.key;
    const double v = values.at(f.key);
    ASSERT_NE(v, f.get(LoopSettings{})) << f.key;
    f.set(sc.loop, v);
  }
  ASSERT_EQ(values.size(), loop_fields().size());
  for (const LoopField& f : loop_fields()) ASSERT_EQ(f.check(sc.loop, f.get(sc.loop)), "") << f.key;
  RunOptions opt;
  const nlohmann::json written = run_json(sc, opt, planner_setup(sc, 0));
  const RunData r = load_run(write_run("run_data_loop", written.dump(1)).string());
  for (const LoopField& f : loop_fields()) EXPECT_EQ(f.get(r.loop), values.at(f.key)) << f.key;
  // Bad values in run.json's loop are named as in a scenario file.
  nlohmann::json bad = written;
  bad["loop"]["ego_step"] = 0.5;
  try {
    load_run(write_run("run_data_loop_bad", bad.dump(1)).string());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "loop.ego_step") << e.what();
  }
}

TEST(RunData, BadSettingsInRunJsonAreNamed) {
  std::string j = kRunJson;
  j.replace(j.find("\"time_budget_ms\": 40.0"), 22, "\"time_budget_ms\": \"fast\"");
  try {
    load_run(write_run("run_data_bad", j).string());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: planner.time_budget_ms: expected a number"),
              std::string::npos)
        << e.what();
  }
  j = kRunJson;
  j.replace(j.find("\"terminal\""), 10, "\"termnal\"");
  EXPECT_THROW(load_run(write_run("run_data_typo", j).string()), InputError);
}

}  // namespace
}  // namespace sim
