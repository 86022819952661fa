// The closed loop against the fake world (no SUMO, roads in memory): how it reacts to failed
// plans, plans that run out, a red light, another vehicle and the road's edge. Most runs use a
// scripted planner (no solver: each takes milliseconds); two drive the real planner.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fake/fake_roads.hpp"
#include "fake/fake_world.hpp"
#include "sim/loop/closed_loop.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;
using planner::Control;
using planner::PlanResult;
using planner::PlanStatus;
using planner::State;

// Rear axle to front bumper of the default vehicle (length 4.9, wheelbase 3, rear overhang 0.9).
constexpr double kFront = 4.0;

// A planner that plans the same controls every cycle (control(k) for step k) from the start
// state, and fails on the calls `fails` says; it keeps every problem it was given.
struct ScriptedPlanner {
  std::function<bool(int)> fails = [](int) { return false; };
  std::function<Control(int)> control = [](int) { return Control{0.0, 0.0}; };
  std::vector<planner::PlanningProblem> problems;

  PlanResult plan(const planner::PlanningProblem& p) {
    const int call = static_cast<int>(problems.size());
    problems.push_back(p);
    PlanResult r;
    r.iterations = 1;
    if (fails(call)) {
      r.status = PlanStatus::kInfeasible;
      r.message = "scripted failure";
      return r;
    }
    r.status = PlanStatus::kOptimal;
    State s = p.start;
    r.states.push_back(s);
    const int n = static_cast<int>(std::lround(p.horizon / p.dt)) + 1;
    for (int k = 0; k + 1 < n; ++k) {
      const Control u = control(k);
      r.controls.push_back(u);
      s.x += s.v * std::cos(s.theta) * p.dt;
      s.y += s.v * std::sin(s.theta) * p.dt;
      s.theta += s.v * s.kappa * p.dt;
      s.kappa += u.dkappa * p.dt;
      s.v = std::max(0.0, s.v + s.a * p.dt);
      s.a += u.j * p.dt;
      r.states.push_back(s);
    }
    r.used_reference = p.reference;
    return r;
  }
  LoopPlanners planners() {
    auto call = [this](const planner::PlanningProblem& p, const planner::WarmStart*, double) {
      return plan(p);
    };
    return {call, call, call};
  }
};

struct Csv {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (size_t k = 0; k < head.size(); ++k)
      if (head[k] == name) return static_cast<int>(k);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double num(size_t row, const std::string& name) const { return std::stod(rows[row][col(name)]); }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string f;
    while (std::getline(ss, f, ',')) out.push_back(f);
    if (!l.empty() && l.back() == ',') out.push_back("");
    return out;
  };
  std::getline(in, line);
  c.head = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

// A scenario on edge E0 of a road made in memory, in a fresh folder.
struct FakeRun {
  fs::path dir;
  Scenario sc;
  RunOptions opt;
};

FakeRun setup(const std::string& name, double start_speed, double goal_pos, double duration) {
  static int count = 0;
  FakeRun s;
  s.dir = fs::path(testing::TempDir()) /
          ("loop_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
  fs::remove_all(s.dir);
  fs::create_directories(s.dir / "out");
  s.sc.file = (s.dir / "scenario.yaml").string();
  std::ofstream(s.sc.file) << "# made in memory by " << name << "\n";
  s.sc.name = name;
  s.sc.map = "in memory";
  s.sc.duration = duration;
  s.sc.ego.route = {"E0"};
  s.sc.ego.start_pos = 5.0;
  s.sc.ego.start_speed = start_speed;
  s.sc.ego.goal_edge = "E0";
  s.sc.ego.goal_pos = goal_pos;
  s.sc.ego.target_speed = 8.0;
  s.sc.corridor = CorridorMode::kOwnLane;
  s.opt.out_dir = (s.dir / "out").string();
  s.opt.iteration_budget = 60;
  return s;
}

RunResult run(ClosedLoop& loop) {
  loop.start();
  while (!loop.step()) {
  }
  return loop.finish();
}

TEST(LoopReactions, EachStepPlansOnceMovesTheEgoAndStepsTheWorld) {
  FakeRun s = setup("steps", 5.0, 30.0, 20.0);
  const RoadNetwork net = fake::straight_road(300.0);
  fake::FakeWorld world;
  ScriptedPlanner planner;  // cruise at 5 m/s
  ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
  loop.start();
  ASSERT_EQ(world.ego_log().size(), 1u);
  EXPECT_DOUBLE_EQ(world.ego_log()[0].state.x, 5.0);  // start_pos on a lane starting at x = 0
  int steps = 0;
  while (!loop.step()) {
    ++steps;
    EXPECT_EQ(planner.problems.size(), static_cast<size_t>(steps));
    EXPECT_EQ(world.steps(), steps);
    EXPECT_NEAR(loop.time(), 0.1 * steps, 1e-12);
    // The world has the ego where the loop moved it: 0.5 m per period.
    EXPECT_EQ(world.ego_log().back().state.x, loop.ego().x);
    EXPECT_NEAR(loop.ego().x, 5.0 + 0.5 * steps, 1e-9);
    EXPECT_EQ(world.ego_log().back().edge, "E0");
    EXPECT_FALSE(loop.verdict().has_value());
  }
  // The goal at 30 m, reached within its 1 m tolerance: rear axle at 29 m after 48 periods.
  ASSERT_TRUE(loop.verdict().has_value());
  EXPECT_EQ(loop.verdict()->outcome, Outcome::kSuccess);
  EXPECT_EQ(steps + 1, 48);
  EXPECT_FALSE(world.closed());
  const RunResult r = loop.finish();
  EXPECT_TRUE(world.closed());
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(r.summary["cycles"], 48);
  EXPECT_EQ(loop.stats().latency_ms.size(), 48u);
}

TEST(LoopReactions, DrivesTheRestOfThePreviousPlanAfterAFailedPlan) {
  FakeRun s = setup("fallback", 5.0, 250.0, 1.5);
  const RoadNetwork net = fake::straight_road(300.0);
  fake::FakeWorld world;
  ScriptedPlanner planner;
  planner.fails = [](int call) { return call >= 5 && call <= 7; };
  planner.control = [](int k) { return Control{0.1 * (k + 1), 0.0}; };  // a jerk per step
  ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
  const RunResult r = run(loop);
  EXPECT_EQ(r.outcome, Outcome::kTimeout) << r.reason;
  EXPECT_EQ(r.summary["planner_failed_cycles"], 3);
  EXPECT_TRUE(world.closed());
  const Csv cycles = read_csv(s.dir / "out/cycles.csv");
  ASSERT_EQ(cycles.rows.size(), 15u);
  // The jerk the ego drove in each period, from its acceleration at 10 ms steps: step 0 of a
  // fresh plan, and in the failed cycles 5-7 steps 1-3 of cycle 4's plan.
  const Csv traj = read_csv(s.dir / "out/trajectory.csv");
  ASSERT_EQ(traj.rows.size(), 1u + 15u * 10u);
  for (int c = 0; c < 15; ++c) {
    const bool failed = c >= 5 && c <= 7;
    EXPECT_EQ(cycles.rows[c][cycles.col("fallback")], failed ? "1" : "0") << c;
    EXPECT_EQ(cycles.rows[c][cycles.col("status")], failed ? "infeasible" : "optimal") << c;
    const double j = (traj.num(10 * (c + 1), "a") - traj.num(10 * c, "a")) / 0.1;
    EXPECT_NEAR(j, failed ? 0.1 * (c - 4 + 1) : 0.1, 1e-9) << c;
  }
}

// A world that aborts the process in its 30th step, as SUMO 1.15's own assertions do inside
// Simulation::step (hersfeld_passable-75).
class AbortingWorld : public fake::FakeWorld {
 public:
  void step() override {
    if (steps() + 1 == 30) std::abort();
    FakeWorld::step();
  }
};

TEST(LoopReactionsDeathTest, AnAbortInsideTheWorldLosesNoCycleBeforeIt) {
  FakeRun s = setup("abort", 5.0, 250.0, 10.0);
  const RoadNetwork net = fake::straight_road(300.0);
  EXPECT_DEATH(
      {
        AbortingWorld world;
        ScriptedPlanner planner;
        ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
        run(loop);
      },
      "");
  // 29 steps done: cycles 0-29 planned (the 30th step is cycle 29's), and the ego's states up
  // to the 30th step's start (its first state and 10 per period), each already on disk.
  EXPECT_EQ(read_csv(s.dir / "out/cycles.csv").rows.size(), 30u);
  EXPECT_EQ(read_csv(s.dir / "out/trajectory.csv").rows.size(), 1u + 30u * 10u);
  EXPECT_GT(read_csv(s.dir / "out/actors.csv").head.size(), 0u);
}

TEST(LoopReactions, BrakesToAStandWhenTheFallbackRunsOut) {
  FakeRun s = setup("brake", 5.0, 250.0, 12.0);
  s.sc.loop.max_failed_cycles = 1000;
  const RoadNetwork net = fake::straight_road(300.0);
  fake::FakeWorld world;
  ScriptedPlanner planner;  // cruise at the start speed
  planner.fails = [](int call) { return call >= 3; };
  ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
  const RunResult r = run(loop);
  EXPECT_EQ(r.outcome, Outcome::kTimeout) << r.reason;
  // Cycle 2's plan (made at 0.2 s, 60 steps of 0.1 s) runs out at 6.2 s; then the jerk is
  // -2 m/s^3 to -2 m/s^2 (1 m/s lost by 7.2 s), then -2 m/s^2 to the stand at 9.2 s.
  const Csv traj = read_csv(s.dir / "out/trajectory.csv");
  ASSERT_EQ(traj.rows.size(), 1201u);
  for (size_t i = 0; i < traj.rows.size(); ++i) {
    const double t = traj.num(i, "t"), v = traj.num(i, "v"), a = traj.num(i, "a");
    if (t <= 6.2 + 1e-6) {
      EXPECT_NEAR(v, 5.0, 1e-9) << t;
      EXPECT_NEAR(a, 0.0, 1e-9) << t;
    } else if (t <= 7.2 + 1e-6) {
      EXPECT_NEAR(a, -2.0 * (t - 6.2), 1e-6) << t;
      EXPECT_NEAR(v, 5.0 - (t - 6.2) * (t - 6.2), 1e-6) << t;
    } else if (t <= 9.2 - 0.01) {
      EXPECT_NEAR(a, -2.0, 1e-6) << t;
      EXPECT_NEAR(v, 4.0 - 2.0 * (t - 7.2), 1e-6) << t;
    } else if (t >= 9.2 + 0.01) {
      EXPECT_EQ(v, 0.0) << t;  // stands, does not roll back
      EXPECT_EQ(a, 0.0) << t;
    }
  }
}

TEST(LoopReactions, LimitsTravelBeforeARedLight) {
  FakeRun s = setup("red", 5.0, 250.0, 6.0);
  const RoadNetwork net = fake::straight_road(300.0);
  fake::FakeWorld world;
  world.set_signal({"tl0", 60.0, {{0.0, 'r'}, {4.0, 'G'}}});
  ScriptedPlanner planner;
  ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
  const RunResult r = run(loop);
  ASSERT_EQ(planner.problems.size(), 60u);
  for (size_t c = 0; c < planner.problems.size(); ++c) {
    const planner::PlanningProblem& p = planner.problems[c];
    const double t = 0.1 * static_cast<double>(c);
    // Red: the front bumper may go to a metre before the line (x = 59, the rear axle at x).
    if (t < 4.0 - 1e-9)
      EXPECT_NEAR(p.max_travel, 59.0 - p.start.x, 1e-6) << c;
    else
      EXPECT_LT(p.max_travel, 0.0) << c;
  }
}

TEST(LoopReactions, CollidesWithAnOncomingVehicleWhenThePlanIgnoresIt) {
  FakeRun s = setup("oncoming", 5.0, 250.0, 20.0);
  const RoadNetwork net = fake::straight_road(300.0);
  fake::FakeWorld world;
  Actor other;
  other.id = "oncoming";
  other.box = {80.0, 0.0, M_PI, 4.6, 1.8};
  other.speed = 5.0;
  world.add_actor(other);
  ScriptedPlanner planner;
  ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
  const RunResult r = run(loop);
  ASSERT_EQ(r.outcome, Outcome::kCollision) << r.reason;
  // Front bumper at 5 + 4 + 5 t, the other's at 80 - 2.3 - 5 t: they meet at t = 6.87 s, found
  // at the first 10 ms step from then.
  const double t = r.summary["collisions"][0]["time"].get<double>();
  EXPECT_GE(t, 6.87 - 1e-9);
  EXPECT_LE(t, 6.88 + 1e-9);
  EXPECT_EQ(r.summary["collisions"][0]["other"], "oncoming");
  EXPECT_EQ(r.summary["collisions"][0]["kind"], "traffic");
  EXPECT_NE(r.reason.find("ego collided with oncoming"), std::string::npos);
}

TEST(LoopReactions, LeavesTheRoadInABendWhenThePlanGoesStraight) {
  const double R = 40.0;
  FakeRun s = setup("bend_straight", 5.0, 55.0, 20.0);
  const RoadNetwork net = fake::curved_road(R, M_PI / 2);
  fake::FakeWorld world;
  ScriptedPlanner planner;  // straight on
  ClosedLoop loop(s.sc, net, world, s.opt, planner.planners());
  const RunResult r = run(loop);
  ASSERT_EQ(r.outcome, Outcome::kOffRoad) << r.reason;
  // The corner it names is more than the lane's half width plus 0.1 m off the arc.
  double x = 0, y = 0;
  ASSERT_EQ(
      std::sscanf(r.reason.c_str(), "a corner of the ego left the road at (%lf, %lf)", &x, &y), 2)
      << r.reason;
  EXPECT_GT(std::abs(std::hypot(x, y - R) - R), 1.7 - 1e-3) << r.reason;
}

TEST(LoopReactions, RealPlannerDrivesTheBendToTheGoal) {
  const double R = 40.0;
  FakeRun s = setup("bend_planned", 5.0, 55.0, 20.0);
  const RoadNetwork net = fake::curved_road(R, M_PI / 2);
  fake::FakeWorld world;
  ClosedLoop loop(s.sc, net, world, s.opt);
  const RunResult r = run(loop);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_EQ(r.summary["planner_failed_cycles"], 0);
  // Every executed state within half a lane of the arc.
  const Csv traj = read_csv(s.dir / "out/trajectory.csv");
  for (size_t i = 0; i < traj.rows.size(); ++i)
    EXPECT_LT(std::abs(std::hypot(traj.num(i, "x"), traj.num(i, "y") - R) - R), 1.6) << i;
}

TEST(LoopReactions, RealPlannerWaitsAtARedLightWithoutBeingStuck) {
  // Stuck after 3 s without progress, but the light stays red for 12 s.
  FakeRun s = setup("red_wait", 5.0, 110.0, 30.0);
  s.sc.loop.stuck_time = 3.0;
  const RoadNetwork net = fake::straight_road(150.0);
  fake::FakeWorld world;
  world.set_signal({"tl0", 50.0, {{0.0, 'r'}, {12.0, 'G'}}});
  ClosedLoop loop(s.sc, net, world, s.opt);
  const RunResult r = run(loop);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  const Csv traj = read_csv(s.dir / "out/trajectory.csv");
  double v_min_red = INFINITY;
  for (size_t i = 0; i < traj.rows.size(); ++i) {
    const double t = traj.num(i, "t");
    if (t >= 12.0) break;
    EXPECT_LT(traj.num(i, "x") + kFront, 50.0) << t;  // the front bumper stays before the line
    if (t > 8.0) v_min_red = std::min(v_min_red, traj.num(i, "v"));
  }
  EXPECT_LT(v_min_red, 0.05);  // it stood there
}

// Two cars parked face to face on a two-lane road (3.2 m lanes, y from -1.6 to 4.8) at x = 40
// leave a 2.6 m gap (y 0.2 to 2.8): with the 0.3 m margin 2.0 m of corridor, blocked for the six
// circles (2.068 m); squeezed with 0.1 m, 2.4 m.
FakeRun narrow_gap_run(const std::string& name, double squeeze_margin) {
  FakeRun s = setup(name, 5.0, 90.0, 40.0);
  s.sc.corridor = CorridorMode::kSameDirection;
  s.sc.loop.stuck_time = 5.0;
  s.sc.loop.squeeze_margin = squeeze_margin;
  ParkedCar ours{"parked_0", "E0", 0, 40.0, -0.7, 4.6, 1.8, 0.0};
  ParkedCar theirs{"parked_1", "E0", 1, 40.0, 0.5, 4.6, 1.8, 0.0};
  s.sc.parked = {ours, theirs};
  return s;
}

TEST(LoopReactions, RealPlannerSqueezesThroughAGapTheMarginCloses) {
  const RoadNetwork net = fake::straight_road(120.0, 2);
  FakeRun s = narrow_gap_run("squeeze", 0.1);
  fake::FakeWorld world;
  ClosedLoop loop(s.sc, net, world, s.opt);
  const RunResult r = run(loop);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_EQ(r.summary["squeezed_parked"], 2);
  // The body passed between them (the monitor's boxes, not the circles): more than the squeeze
  // margin, and at most the 0.35 m the gap leaves on each side of a centred 1.9 m car.
  const double clearance = r.summary["min_clearance_m"]["parked"].get<double>();
  EXPECT_GT(clearance, 0.1);
  EXPECT_LE(clearance, 0.5 * (2.6 - 1.9) + 1e-6);
  // Slowly: about the squeeze speed (5 m/s; the planner's target, not a bound) beside the cars
  // (x 37.7 - 42.3 of the rear axle to the front bumper).
  const Csv traj = read_csv(s.dir / "out/trajectory.csv");
  for (size_t i = 0; i < traj.rows.size(); ++i) {
    const double x = traj.num(i, "x");
    if (x + kFront > 37.7 && x - 0.9 < 42.3) {
      EXPECT_LT(traj.num(i, "v"), 5.5) << x;
    }
  }
  // Without the squeeze the car stops before the gap.
  FakeRun off = narrow_gap_run("squeeze_off", 0.3);
  fake::FakeWorld world_off;
  ClosedLoop loop_off(off.sc, net, world_off, off.opt);
  const RunResult r_off = run(loop_off);
  EXPECT_EQ(r_off.outcome, Outcome::kStuck) << r_off.reason;
  EXPECT_NE(r_off.reason.find("corridor blocked"), std::string::npos) << r_off.reason;
}

}  // namespace
}  // namespace sim
