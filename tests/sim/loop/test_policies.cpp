// The plan phase's policies: when a cycle is re-solved cold and which plan is kept, the warm
// start's memory, and what the ego drives when plans fail (scripted plan results, no solver).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sim/loop/ego.hpp"
#include "sim/loop/fallback.hpp"
#include "sim/loop/replanner.hpp"

namespace sim {
namespace {

using planner::Control;
using planner::PlanResult;
using planner::PlanStatus;
using planner::State;

// A problem on a straight reference along +x, start at (x0, 0) with speed v.
planner::PlanningProblem problem(double x0, double v, double target, double max_travel = -1.0) {
  planner::PlanningProblem p;
  p.start = {x0, 0.0, 0.0, 0.0, v, 0.0};
  p.target_speed = target;
  p.max_travel = max_travel;
  p.dt = 0.1;
  p.horizon = 6.0;
  for (double x = x0 - 10.0; x <= x0 + 100.0; x += 1.0) p.reference.push_back({x, 0.0});
  return p;
}

// A plan at constant speed v along +x from x0 (61 states), warm-started or not.
PlanResult cruise(double x0, double v, bool warm, double objective = 1.0) {
  PlanResult r;
  r.status = PlanStatus::kOptimal;
  r.warm_started = warm;
  r.objective = objective;
  r.iterations = 4;
  r.timing.total_ms = 2.0;
  for (int k = 0; k <= 60; ++k) {
    r.states.push_back({x0 + v * 0.1 * k, 0.0, 0.0, 0.0, v, 0.0});
    if (k < 60) r.controls.push_back({0.0, 0.0});
  }
  for (double x = x0 - 10.0; x <= x0 + 100.0; x += 1.0) r.used_reference.push_back({x, 0.0});
  return r;
}

PlanResult failed(bool warm) {
  PlanResult r;
  r.status = PlanStatus::kInfeasible;
  r.warm_started = warm;
  r.iterations = 7;
  r.timing.total_ms = 3.0;
  return r;
}

const double kFront = 4.0;
const double kCentri = 2.0;

TEST(CurveSpeed, OfACircleAndOfAStraight) {
  // On a circle of radius 20 m: v = sqrt(a R).
  planner::Polyline2 arc;
  for (int i = 0; i <= 200; ++i) {
    const double phi = M_PI * i / 200;
    arc.push_back({20.0 * std::sin(phi), 20.0 - 20.0 * std::cos(phi)});
  }
  EXPECT_NEAR(curve_speed(arc, arc[100], 5.0, 15.0, 2.0), std::sqrt(2.0 * 20.0), 0.05);
  EXPECT_TRUE(std::isinf(curve_speed(problem(0, 0, 0).reference, {5.0, 0.0}, 5.0, 15.0, 2.0)));
}

TEST(RescuePolicy, AWarmSolveThatFailsIsSolvedColdAndTheColdPlanKept) {
  RescuePolicy policy(StallCheck{}, kFront, kCentri);
  const auto p = problem(0.0, 5.0, 8.0);
  PlanResult r = failed(true);
  ASSERT_EQ(policy.trigger(r, p, false, 1.0, 0.0), RescueTrigger::kWarmFailed);
  EXPECT_EQ(policy.merge(&r, cruise(0.0, 5.0, false), RescueTrigger::kWarmFailed), KeptPlan::kCold);
  EXPECT_EQ(r.status, PlanStatus::kOptimal);
  EXPECT_EQ(r.iterations, 7 + 4);  // both solves count
  EXPECT_DOUBLE_EQ(r.timing.total_ms, 3.0 + 2.0);
  // A cold solve that fails is not retried; neither is a good warm plan.
  EXPECT_EQ(policy.trigger(failed(false), p, false, 1.1, 0.5), RescueTrigger::kNone);
  EXPECT_EQ(policy.trigger(cruise(0.0, 5.0, true), p, false, 1.2, 1.0), RescueTrigger::kNone);
}

TEST(RescuePolicy, AColdSolveCutOffWithoutAFeasibleIterateIsSolvedAgainWithTheRescuesBudget) {
  RescuePolicy policy(StallCheck{}, kFront, kCentri);
  const auto p = problem(0.0, 5.0, 8.0);
  PlanResult r = failed(false);
  r.status = PlanStatus::kTimeout;
  ASSERT_EQ(policy.trigger(r, p, false, 1.0, 0.0), RescueTrigger::kColdTimedOut);
  EXPECT_EQ(policy.merge(&r, cruise(0.0, 5.0, false, 9.0), RescueTrigger::kColdTimedOut),
            KeptPlan::kCold);
  EXPECT_EQ(r.status, PlanStatus::kOptimal);
  EXPECT_EQ(r.iterations, 7 + 4);
  // One that converged to an infeasible point would converge there again.
  EXPECT_EQ(policy.trigger(failed(false), p, false, 1.1, 0.0), RescueTrigger::kNone);
}

// A problem with one predicted vehicle 30 m ahead, its box `width` wide at every state.
planner::PlanningProblem with_vehicle(double width) {
  planner::PlanningProblem p = problem(0.0, 5.0, 8.0);
  planner::MovingObstacle o;
  o.id = "oncoming";
  o.boxes.assign(61, {30.0, 0.0, M_PI, 5.0, width});
  p.moving_obstacles.push_back(o);
  return p;
}

// Scripted planners that log which problem they were given: "full" (box 2.4 m wide) or
// "tight" (2.0 m), and answer `ok` for the problems listed in it.
struct Script {
  std::vector<std::string> calls;
  PlanFunction planner(const std::string& name, const std::vector<std::string>& ok) {
    return [this, name, ok](const planner::PlanningProblem& p, const planner::WarmStart*, double) {
      const std::string which =
          p.moving_obstacles.empty()
              ? "none"
              : (p.moving_obstacles[0].boxes[0].width > 2.2 ? "full" : "tight");
      calls.push_back(name + ":" + which);
      return std::find(ok.begin(), ok.end(), which) != ok.end() ? cruise(0.0, 2.0, false)
                                                                : failed(false);
    };
  }
};

TEST(Replanner, WithPredictedTrafficAFailedCycleTriesTheOtherGuessThenTheTightMargins) {
  const planner::PlanningProblem full = with_vehicle(2.4), tight = with_vehicle(2.0);
  {
    // Only the tight margins leave a plan: every rescue was tried, in order, the tight plan kept.
    Script s;
    Replanner rp(s.planner("cycle", {}), s.planner("rescue", {"tight"}),
                 RescuePolicy(StallCheck{}, kFront, kCentri), s.planner("other", {}));
    const PlannedCycle c = rp.plan(full, false, 1.0, 0.0, &tight);
    EXPECT_EQ(s.calls, (std::vector<std::string>{"cycle:full", "other:full", "rescue:tight"}));
    EXPECT_EQ(c.kept, KeptPlan::kTight);
    EXPECT_EQ(c.result.status, PlanStatus::kOptimal);
    EXPECT_EQ(c.result.iterations, 7 + 7 + 4);
    EXPECT_EQ(c.retry_iterations, 7 + 4);
    EXPECT_STREQ(to_string(c.kept), "tight");
  }
  {
    // The other guess solves the full problem: the tight margins are not tried.
    Script s;
    Replanner rp(s.planner("cycle", {}), s.planner("rescue", {"tight"}),
                 RescuePolicy(StallCheck{}, kFront, kCentri), s.planner("other", {"full"}));
    EXPECT_EQ(rp.plan(full, false, 1.0, 0.0, &tight).kept, KeptPlan::kOtherGuess);
    EXPECT_EQ(s.calls, (std::vector<std::string>{"cycle:full", "other:full"}));
  }
  {
    // Nothing solves it: the cycle fails, with every solve's iterations counted.
    Script s;
    Replanner rp(s.planner("cycle", {}), s.planner("rescue", {}),
                 RescuePolicy(StallCheck{}, kFront, kCentri), s.planner("other", {}));
    const PlannedCycle c = rp.plan(full, false, 1.0, 0.0, &tight);
    EXPECT_FALSE(planner::has_trajectory(c.result.status));
    EXPECT_EQ(c.result.iterations, 3 * 7);
  }
  {
    // Without predicted traffic a failed cycle gets neither (nor does one that succeeds).
    Script s;
    Replanner rp(s.planner("cycle", {"none"}), s.planner("rescue", {}),
                 RescuePolicy(StallCheck{}, kFront, kCentri), s.planner("other", {}));
    const planner::PlanningProblem none = problem(0.0, 5.0, 8.0);
    EXPECT_EQ(rp.plan(none, false, 1.0, 0.0, &none).kept, KeptPlan::kNotRetried);
    Replanner fails(s.planner("cycle", {}), s.planner("rescue", {}),
                    RescuePolicy(StallCheck{}, kFront, kCentri), s.planner("other", {}));
    EXPECT_EQ(fails.plan(none, false, 1.1, 0.0, &none).kept, KeptPlan::kNotRetried);
    EXPECT_EQ(s.calls, (std::vector<std::string>{"cycle:none", "cycle:none"}));
  }
}

// A problem whose reference runs straight along +x from x = -10 to x = bend_x, then turns left
// on a quarter circle of radius R; start at the origin with speed v.
planner::PlanningProblem bend_problem(double bend_x, double R, double v, double target) {
  planner::PlanningProblem p = problem(0.0, v, target);
  p.reference.clear();
  for (double x = -10.0; x < bend_x; x += 0.5) p.reference.push_back({x, 0.0});
  const int n = static_cast<int>(std::ceil(0.5 * M_PI * R / 0.1));  // 0.1 m chords
  for (int i = 0; i <= n; ++i) {
    const double phi = 0.5 * M_PI * i / n;
    p.reference.push_back({bend_x + R * std::sin(phi), R - R * std::cos(phi)});
  }
  return p;
}

TEST(BendRescueSpeed, HalfTheCentripetalLimitOnTheSharpestBendWithinReach) {
  // A bend of radius 10 m 20 m ahead, within the plan's reach at 8 m/s (48 m): v^2 / R equals
  // half of kCentri (2 m/s^2), v = sqrt(10) m/s.
  EXPECT_NEAR(bend_rescue_speed(bend_problem(20.0, 10.0, 0.0, 8.0), kCentri), std::sqrt(10.0),
              0.05);
  // A target of 3.4 m/s (reach 20.4 m) is below sqrt(10) / 0.9: no slower problem to solve.
  EXPECT_TRUE(std::isinf(bend_rescue_speed(bend_problem(20.0, 10.0, 3.4, 3.4), kCentri)));
  // With a 2 s horizon the plan reaches 16 m at 8 m/s: the bend 20 m ahead is beyond it.
  planner::PlanningProblem short_horizon = bend_problem(20.0, 10.0, 0.0, 8.0);
  short_horizon.horizon = 2.0;
  EXPECT_TRUE(std::isinf(bend_rescue_speed(short_horizon, kCentri)));
  EXPECT_TRUE(std::isinf(bend_rescue_speed(problem(0.0, 5.0, 8.0), kCentri)));
  // A gentler bend (R = 40 m) allows sqrt(40) = 6.3 m/s, below 90 % of a 9 m/s target.
  EXPECT_NEAR(bend_rescue_speed(bend_problem(20.0, 40.0, 0.0, 9.0), kCentri), std::sqrt(40.0), 0.1);
}

TEST(Replanner, ACycleNoRescueSolvedIsSolvedAtTheBendsSpeed) {
  // Scripted planners that log the target speed they were given and solve only below 4 m/s.
  std::vector<double> targets;
  const PlanFunction slow_only = [&](const planner::PlanningProblem& p, const planner::WarmStart*,
                                     double) {
    targets.push_back(p.target_speed);
    return p.target_speed < 4.0 ? cruise(0.0, 2.0, false) : failed(false);
  };
  Replanner rp(slow_only, slow_only, RescuePolicy(StallCheck{}, kFront, kCentri), slow_only);
  const planner::PlanningProblem p = bend_problem(20.0, 10.0, 0.0, 8.0);
  const PlannedCycle c = rp.plan(p, false, 1.0, 0.0);
  ASSERT_EQ(targets.size(), 2u);  // the cycle's solve (infeasible: no cold rescue), then this
  EXPECT_DOUBLE_EQ(targets[0], 8.0);
  EXPECT_NEAR(targets[1], std::sqrt(10.0), 0.05);
  EXPECT_EQ(c.kept, KeptPlan::kBendSpeed);
  EXPECT_STREQ(to_string(c.kept), "bend_speed");
  EXPECT_EQ(c.result.status, PlanStatus::kOptimal);
  EXPECT_EQ(c.result.iterations, 7 + 4);
  EXPECT_EQ(c.retry_iterations, 4);
  // A cycle that its own solve solved is not re-solved.
  targets.clear();
  planner::PlanningProblem slow = p;
  slow.target_speed = 3.0;
  EXPECT_EQ(rp.plan(slow, false, 1.1, 0.0).kept, KeptPlan::kNotRetried);
  EXPECT_EQ(targets.size(), 1u);
  // A warm solve that fails is rescued cold at the target speed only: the cycle then drives the
  // rest of the previous plan.
  std::vector<double> warm_targets;
  const PlanFunction warm_fails = [&](const planner::PlanningProblem& q, const planner::WarmStart*,
                                      double) {
    warm_targets.push_back(q.target_speed);
    return failed(true);
  };
  Replanner warm(warm_fails, slow_only, RescuePolicy(StallCheck{}, kFront, kCentri), slow_only);
  targets.clear();
  const PlannedCycle w = warm.plan(p, false, 1.0, 0.0);
  EXPECT_EQ(warm_targets, (std::vector<double>{8.0}));
  EXPECT_EQ(targets, (std::vector<double>{8.0}));  // the cold rescue
  EXPECT_FALSE(planner::has_trajectory(w.result.status));
  EXPECT_EQ(w.kept, KeptPlan::kWarm);
}

TEST(Replanner, AStallTheColdRescueCannotImproveIsSolvedAtTheBendsSpeed) {
  // A warm plan that stands (a stall: it ends at 0 m/s with nothing ahead asking for it) 20 m
  // before a bend of radius 10 m; the cold rescue at the target speed of 8 m/s is infeasible,
  // a cold solve below 4 m/s drives on at 2 m/s, with a worse objective than the standing plan
  // (its speed term is another problem's): the distance decides.
  std::vector<double> targets;
  const PlanFunction stands = [](const planner::PlanningProblem&, const planner::WarmStart*,
                                 double) { return cruise(0.0, 0.0, true, 5.0); };
  const auto rescue_at = [&](double v_slow) {
    return
        [&targets, v_slow](const planner::PlanningProblem& q, const planner::WarmStart*, double) {
          targets.push_back(q.target_speed);
          return q.target_speed < 4.0 ? cruise(0.0, v_slow, false, 9.0) : failed(false);
        };
  };
  const planner::PlanningProblem p = bend_problem(20.0, 10.0, 0.0, 8.0);
  {
    Replanner rp(stands, rescue_at(2.0), RescuePolicy(StallCheck{}, kFront, kCentri));
    const PlannedCycle c = rp.plan(p, false, 1.0, 0.0);
    ASSERT_EQ(targets.size(), 2u);
    EXPECT_DOUBLE_EQ(targets[0], 8.0);
    EXPECT_NEAR(targets[1], std::sqrt(10.0), 0.05);  // sqrt(R kCentri / 2), as the bend rescue
    EXPECT_EQ(c.kept, KeptPlan::kBendSpeed);
    EXPECT_DOUBLE_EQ(c.result.states.back().v, 2.0);
    EXPECT_NEAR(c.result.states.back().x, 12.0, 1e-9);  // 2 m/s for 6 s
    EXPECT_EQ(c.result.iterations, 4 + 7 + 4);          // the cycle, the cold rescue, this one
    EXPECT_EQ(c.retry_iterations, 7 + 4);
  }
  {
    // A slowed plan that stands too is no rescue: the warm plan stays, every solve counted.
    targets.clear();
    Replanner rp(stands, rescue_at(0.0), RescuePolicy(StallCheck{}, kFront, kCentri));
    const PlannedCycle c = rp.plan(p, false, 1.0, 0.0);
    EXPECT_EQ(targets.size(), 2u);
    EXPECT_EQ(c.kept, KeptPlan::kWarm);
    EXPECT_TRUE(c.result.warm_started);
    EXPECT_EQ(c.result.iterations, 4 + 7 + 4);
  }
  {
    // A cold rescue that finds a better plan at the target speed is kept without a slowed solve.
    targets.clear();
    const PlanFunction solves = [&](const planner::PlanningProblem& q, const planner::WarmStart*,
                                    double) {
      targets.push_back(q.target_speed);
      return cruise(0.0, 6.0, false, 1.0);
    };
    Replanner rp(stands, solves, RescuePolicy(StallCheck{}, kFront, kCentri));
    EXPECT_EQ(rp.plan(p, false, 1.0, 0.0).kept, KeptPlan::kCold);
    EXPECT_EQ(targets, (std::vector<double>{8.0}));
  }
  {
    // On a straight road there is no bend speed: the stall keeps the warm plan as before.
    targets.clear();
    Replanner rp(stands, rescue_at(2.0), RescuePolicy(StallCheck{}, kFront, kCentri));
    EXPECT_EQ(rp.plan(problem(0.0, 0.0, 8.0), false, 1.0, 0.0).kept, KeptPlan::kWarm);
    EXPECT_EQ(targets, (std::vector<double>{8.0}));
  }
  {
    // Stalls rescued at the bend speed are not fruitless: twelve in a row are all re-solved
    // (fruitless ones would be skipped after the tenth).
    targets.clear();
    Replanner rp(stands, rescue_at(2.0), RescuePolicy(StallCheck{}, kFront, kCentri));
    for (int k = 0; k < 12; ++k)
      EXPECT_EQ(rp.plan(p, false, 1.0 + 0.1 * k, 0.0).kept, KeptPlan::kBendSpeed) << k;
    EXPECT_EQ(targets.size(), 24u);
  }
}

TEST(RescuePolicy, ASlowedPlanDrivesFartherWithinTheStallsWindow) {
  RescuePolicy policy(StallCheck{}, kFront, kCentri);
  // Stands for the first 2 s (the stall check's window), then 5 m/s: 20 m by the horizon's end.
  PlanResult starts_late = cruise(0.0, 0.0, true);
  for (int k = 21; k <= 60; ++k) starts_late.states[k].x = 5.0 * 0.1 * (k - 20);
  // 1 m/s covers 2 m within the window (6 m in all): it drives farther where the stall was.
  EXPECT_TRUE(policy.drives_farther(cruise(0.0, 1.0, false), starts_late, 0.1));
  EXPECT_FALSE(policy.drives_farther(cruise(0.0, 1.0, false), cruise(0.0, 2.0, true), 0.1));
  EXPECT_FALSE(policy.drives_farther(cruise(0.0, 0.0, false), starts_late, 0.1));
  EXPECT_FALSE(policy.drives_farther(failed(false), starts_late, 0.1));
}

TEST(RescuePolicy, AStalledWarmPlanIsSolvedColdAndTheBetterKept) {
  RescuePolicy policy(StallCheck{}, kFront, kCentri);
  // The ego has stood at s = 0 for the whole 2 s window and the warm plan stands too, although
  // the target is 8 m/s and nothing limits travel.
  for (int k = 0; k <= 20; ++k) policy.record_progress(0.1 * k, 0.0);
  const double t = 2.1;
  const auto p = problem(0.0, 0.0, 8.0);
  PlanResult r = cruise(0.0, 0.0, true, 5.0);
  ASSERT_EQ(policy.trigger(r, p, false, t, 0.0), RescueTrigger::kStalled);
  EXPECT_EQ(policy.merge(&r, cruise(0.0, 3.0, false, 2.0), RescueTrigger::kStalled),
            KeptPlan::kCold);
  EXPECT_EQ(r.states.back().v, 3.0);
  // A worse cold plan leaves the warm one.
  PlanResult r2 = cruise(0.0, 0.0, true, 1.0);
  EXPECT_EQ(policy.merge(&r2, cruise(0.0, 3.0, false, 2.0), RescueTrigger::kStalled),
            KeptPlan::kWarm);
  EXPECT_EQ(r2.states.back().v, 0.0);
  // Standing before a travel limit 0.5 m ahead of the front bumper is no stall.
  EXPECT_EQ(policy.trigger(r2, problem(0.0, 0.0, 8.0, kFront + 0.5), false, t, 0.0),
            RescueTrigger::kNone);
}

TEST(RescuePolicy, TenFruitlessRescuesInARowThenEveryFifthStalledCycle) {
  RescuePolicy policy(StallCheck{}, kFront, kCentri);
  const auto p = problem(0.0, 0.0, 8.0);
  double t = 0.0;
  for (; t < 2.05; t += 0.1) policy.record_progress(t, 0.0);
  auto cycle = [&](bool cold_drives_on) {
    PlanResult r = cruise(0.0, 0.0, true, 1.0);
    const RescueTrigger why = policy.trigger(r, p, false, t, 0.0);
    std::optional<KeptPlan> kept;
    if (why != RescueTrigger::kNone)
      kept = policy.merge(&r, cold_drives_on ? cruise(0.0, 3.0, false, 0.5) : failed(false), why);
    policy.record_progress(t, 0.0);
    t += 0.1;
    return kept;
  };
  // The first ten stalled cycles in a row are all rescued (none finds anything).
  for (int k = 0; k < RescuePolicy::kFreeRescues; ++k)
    EXPECT_EQ(cycle(false), KeptPlan::kWarm) << k;
  // Then every fifth: four passed over, the fifth rescued, and so on.
  for (int round = 0; round < 2; ++round) {
    for (int k = 1; k < RescuePolicy::kRescueEvery; ++k) EXPECT_FALSE(cycle(false)) << round << k;
    EXPECT_EQ(cycle(false), KeptPlan::kWarm) << round;
  }
  // A rescue that drives on starts the count again: the next stalled cycles are rescued.
  for (int k = 1; k < RescuePolicy::kRescueEvery; ++k) EXPECT_FALSE(cycle(false));
  EXPECT_EQ(cycle(true), KeptPlan::kCold);
  for (int k = 0; k < RescuePolicy::kFreeRescues; ++k)
    EXPECT_EQ(cycle(false), KeptPlan::kWarm) << k;
  EXPECT_FALSE(cycle(false));
}

TEST(RescuePolicy, APlanEndingSlowOnAStraightButNotBeforeALead) {
  const auto p = problem(0.0, 5.0, 8.0);
  PlanResult r = cruise(0.0, 5.0, true);
  r.states.back().v = 2.0;  // below 30 % of 8 m/s
  EXPECT_TRUE(plan_ends_slow(r, p, false, kCentri));
  EXPECT_FALSE(plan_ends_slow(r, p, true, kCentri));
  // The plan travels 5 m/s x 6 s = 30 m: a limit 30 or 39 m ahead explains its slow end, the
  // route's end 95 m ahead does not.
  EXPECT_FALSE(plan_ends_slow(r, problem(0.0, 5.0, 8.0, 30.0), false, kCentri));
  EXPECT_FALSE(plan_ends_slow(r, problem(0.0, 5.0, 8.0, 39.0), false, kCentri));
  EXPECT_TRUE(plan_ends_slow(r, problem(0.0, 5.0, 8.0, 41.0), false, kCentri));
  EXPECT_TRUE(plan_ends_slow(r, problem(0.0, 5.0, 8.0, 95.0), false, kCentri));
  r.states.back().v = 2.5;
  EXPECT_FALSE(plan_ends_slow(r, p, false, kCentri));
}

TEST(WarmStartMemory, OffersTheLastPlanUntilASecondOfFailures) {
  WarmStartMemory m;
  EXPECT_EQ(m.offer(), nullptr);
  EXPECT_EQ(m.elapsed(3.0), 0.0);
  PlanResult r = cruise(0.0, 5.0, false);
  r.warm_start.reference_id = "ref#0";
  m.keep(r, 1.0);
  ASSERT_NE(m.offer(), nullptr);
  EXPECT_EQ(m.offer()->reference_id, "ref#0");
  EXPECT_NEAR(m.elapsed(1.3), 0.3, 1e-12);
  m.plan_failed(2.0);  // 1 s after it: still offered
  EXPECT_NE(m.offer(), nullptr);
  m.plan_failed(2.1);
  EXPECT_EQ(m.offer(), nullptr);
}

TEST(FallbackPolicy, DrivesTheRestOfThePlanThenBrakes) {
  FallbackPolicy f(0.1);
  const State moving{0, 0, 0, 0, 5.0, 0.0};
  // No plan yet: brake (jerk towards -2 m/s^2, at most 2 m/s^3).
  EXPECT_TRUE(f.exhausted(0.0));
  EXPECT_DOUBLE_EQ(f.control(moving, 0.0, 0.01).j, -2.0);
  std::vector<Control> plan;
  for (int k = 0; k < 60; ++k) plan.push_back({0.1 * (k + 1), 0.0});
  f.adopt(plan, 1.0);
  f.plan_failed();
  f.plan_failed();
  EXPECT_EQ(f.failed_in_row(), 2);
  EXPECT_DOUBLE_EQ(f.control(moving, 1.0, 0.01).j, 0.1);
  EXPECT_DOUBLE_EQ(f.control(moving, 1.35, 0.01).j, 0.4);  // step 3 of the plan
  EXPECT_DOUBLE_EQ(f.control(moving, 6.95, 0.01).j, 6.0);  // its last step
  EXPECT_TRUE(f.exhausted(7.0));
  EXPECT_DOUBLE_EQ(f.control(moving, 7.0, 0.01).j, -2.0);
  // Standing, braking holds zero acceleration (jerk from -0.01 back to 0 within the step).
  EXPECT_NEAR(f.control({0, 0, 0, 0, 0.0, -0.01}, 7.0, 0.01).j, 1.0, 1e-12);
  f.adopt(plan, 7.0);
  EXPECT_EQ(f.failed_in_row(), 0);
}

}  // namespace
}  // namespace sim
