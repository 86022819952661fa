// The built-in problems solved and checked independently of the solver: re-integrated controls,
// every bound, both circles inside the raw corridor, the car's rectangle clear of the obstacles.
// Plus warm starts, bad input, a start outside the corridor, the travel limit, symmetry.

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>

#include "../../planner/src/ipopt_clock.hpp"
#include "planner/builtin_problems.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

// Options for tests of outcomes and iteration counts: no wall-clock cutoff within reach, so that
// a slow machine (or a sanitizer build) gets the same answers.
SolverOptions unhurried() {
  SolverOptions o;
  o.time_budget_ms = 2000.0;
  return o;
}

// ----- independent checks (no planner code beyond the result's plain values) -----

State rk4_step(State s, const Control& u, double h, int steps) {
  auto f = [&u](const State& x) {
    return State{
        x.v * std::cos(x.theta), x.v * std::sin(x.theta), x.kappa * x.v, u.dkappa, x.a, u.j};
  };
  auto add = [](const State& a, const State& b, double k) {
    return State{a.x + k * b.x,         a.y + k * b.y, a.theta + k * b.theta,
                 a.kappa + k * b.kappa, a.v + k * b.v, a.a + k * b.a};
  };
  const double dt = h / steps;
  for (int i = 0; i < steps; ++i) {
    const State k1 = f(s), k2 = f(add(s, k1, dt / 2)), k3 = f(add(s, k2, dt / 2)),
                k4 = f(add(s, k3, dt));
    s = add(s,
            State{k1.x + 2 * k2.x + 2 * k3.x + k4.x, k1.y + 2 * k2.y + 2 * k3.y + k4.y,
                  k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta,
                  k1.kappa + 2 * k2.kappa + 2 * k3.kappa + k4.kappa,
                  k1.v + 2 * k2.v + 2 * k3.v + k4.v, k1.a + 2 * k2.a + 2 * k3.a + k4.a},
            dt / 6);
  }
  return s;
}

// Signed distance to a raw polyline, positive to its left (own implementation).
double side_distance(const Polyline2& pts, Point2 p) {
  double best = INFINITY, sign = 1.0;
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    const Point2 a = pts[k], b = pts[k + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, L2 = dx * dx + dy * dy;
    if (L2 <= 0) continue;
    double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / L2;
    const bool first = k == 0, last = k + 2 == pts.size();
    if (!(first && t < 0) && !(last && t > 1)) t = std::clamp(t, 0.0, 1.0);
    const double fx = a.x + t * dx, fy = a.y + t * dy;
    const double d = std::hypot(p.x - fx, p.y - fy);
    if (d < best - 1e-12) {
      best = d;
      double cr = dx * (p.y - a.y) - dy * (p.x - a.x);
      if (t >= 1.0 && !last) {  // vertex: use the sum of both normals
        const Point2 c = pts[k + 2];
        cr = (dx / std::sqrt(L2) + (c.x - b.x) / std::hypot(c.x - b.x, c.y - b.y)) * (p.y - b.y) -
             (dy / std::sqrt(L2) + (c.y - b.y) / std::hypot(c.x - b.x, c.y - b.y)) * (p.x - b.x);
      }
      sign = cr >= 0 ? 1.0 : -1.0;
    }
  }
  return sign * best;
}

// Separating axis test of two oriented rectangles.
bool rectangles_overlap(const Box& a, const Box& b) {
  const Box* boxes[2] = {&a, &b};
  for (const Box* axis_box : boxes) {
    for (int k = 0; k < 2; ++k) {
      const double ang = axis_box->heading + k * 0.5 * planner::kPi;
      const double ax = std::cos(ang), ay = std::sin(ang);
      double lo[2], hi[2];
      for (int q = 0; q < 2; ++q) {
        const Box& bx = *boxes[q];
        const double c = bx.x * ax + bx.y * ay;
        const double ch = std::cos(bx.heading), sh = std::sin(bx.heading);
        const double r = 0.5 * bx.length * std::abs(ch * ax + sh * ay) +
                         0.5 * bx.width * std::abs(-sh * ax + ch * ay);
        lo[q] = c - r;
        hi[q] = c + r;
      }
      if (hi[0] < lo[1] || hi[1] < lo[0]) return false;
    }
  }
  return true;
}

Box footprint(const State& s, const VehicleParams& v) {
  const double c = v.rear_axle_to_center();
  return {s.x + c * std::cos(s.theta), s.y + c * std::sin(s.theta), s.theta, v.length, v.width};
}

// Projection onto a raw polyline (own implementation): arc length, heading of the nearest
// segment (extended before the first and after the last point).
struct RawProjection {
  double s = 0.0, heading = 0.0;
};
RawProjection project_raw(const Polyline2& pts, Point2 p) {
  RawProjection out;
  double best = INFINITY, s0 = 0.0;
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    const Point2 a = pts[k], b = pts[k + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, L = std::hypot(dx, dy);
    if (L <= 0) continue;
    double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (L * L);
    const bool first = k == 0, last = k + 2 == pts.size();
    if (!(first && t < 0) && !(last && t > 1)) t = std::clamp(t, 0.0, 1.0);
    const double d = std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
    if (d < best) {
      best = d;
      out.s = s0 + t * L;
      out.heading = std::atan2(dy, dx);
    }
    s0 += L;
  }
  return out;
}

// Checks a result against the problem, independently of the NLP.
void check_trajectory(const BuiltinProblem& b, const PlanResult& r) {
  const PlanningProblem& p = b.problem;
  const int n = static_cast<int>(std::lround(p.horizon / p.dt)) + 1;
  ASSERT_EQ(static_cast<int>(r.states.size()), n);
  ASSERT_EQ(static_cast<int>(r.controls.size()), n - 1);
  const double tol = 1e-4;
  const Limits& L = p.limits;
  const double kmax = std::tan(L.steer_max) / p.vehicle.wheelbase;
  const double dkmax = L.steer_rate_max / p.vehicle.wheelbase;
  // Re-integrate the controls from the start with RK4.
  State s = p.start;
  s.theta = r.states[0].theta;
  double worst_pos = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    s = rk4_step(s, r.controls[k], p.dt, 50);
    worst_pos = std::max(worst_pos, std::hypot(s.x - r.states[k + 1].x, s.y - r.states[k + 1].y));
  }
  EXPECT_LT(worst_pos, 1e-3) << b.name;
  // Radius of the circles: the corners from each axle.
  const double hw = 0.5 * p.vehicle.width;
  const double R =
      std::max(std::hypot(p.vehicle.rear_overhang, hw), std::hypot(p.vehicle.front_overhang(), hw));
  for (int k = 1; k < n; ++k) {
    const State& x = r.states[k];
    const Control& u = r.controls[k - 1];
    SCOPED_TRACE(b.name + " state " + std::to_string(k));
    EXPECT_GE(x.v, -tol);
    EXPECT_GE(x.a, L.a_min - tol);
    EXPECT_LE(x.a, L.a_max + tol);
    EXPECT_GE(u.j, L.j_min - tol);
    EXPECT_LE(u.j, L.j_max + tol);
    EXPECT_LE(std::abs(x.kappa), kmax + tol);
    EXPECT_LE(std::abs(u.dkappa), dkmax + tol);
    EXPECT_LE(std::abs(x.v * x.v * x.kappa), L.centri_acc_max + tol);
    EXPECT_LE(std::abs(2 * x.v * x.a * x.kappa + x.v * x.v * u.dkappa), L.centri_jerk_max + tol);
    for (double off : {0.0, p.vehicle.wheelbase}) {
      const Point2 c{x.x + off * std::cos(x.theta), x.y + off * std::sin(x.theta)};
      EXPECT_LE(side_distance(p.left, c), -(R - tol)) << "circle at " << off << " vs left";
      EXPECT_GE(side_distance(p.right, c), R - tol) << "circle at " << off << " vs right";
    }
    for (const Box& o : b.obstacles) EXPECT_FALSE(rectangles_overlap(footprint(x, p.vehicle), o));
    for (const MovingObstacle& m : p.moving_obstacles) {
      const PredictedBox& q = m.boxes[k];
      EXPECT_FALSE(
          rectangles_overlap(footprint(x, p.vehicle), Box{q.x, q.y, q.heading, q.length, q.width}))
          << m.id << " at t = " << k * p.dt;
    }
    // Heading difference to the raw reference (its 0.5 m chords differ from the smoothed line's
    // heading by at most a few hundredths of a radian on the built-in bends).
    const RawProjection q = project_raw(p.reference, {x.x, x.y});
    EXPECT_LE(std::abs(std::remainder(x.theta - q.heading, 2 * M_PI)), L.theta_diff_max + 0.03);
    if (p.max_travel >= 0.0) {
      // The planner's travel measure: the rear axle's arc length plus the front reach along the
      // reference, from the start's projection.
      const double s_start = project_raw(p.reference, {p.start.x, p.start.y}).s;
      const double lf = p.vehicle.wheelbase + p.vehicle.front_overhang();
      EXPECT_LE(q.s + lf * std::cos(x.theta - q.heading) - s_start, p.max_travel + 1e-3);
    }
  }
}

class BuiltinSuite : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinSuite, SolvesAndPassesIndependentChecks) {
  const BuiltinProblem b = builtin_problem(GetParam());
  SolverOptions o;
  o.time_budget_ms = 2000.0;  // outcomes, not speed: a slow CI machine must not cut it off
  Planner planner(o);
  const PlanResult r = planner.plan(b.problem);
  if (!b.feasible) {
    EXPECT_EQ(r.status, PlanStatus::kInfeasible) << r.message;
    EXPECT_EQ(r.iterations, 0) << "should be caught before the solver";
    EXPECT_TRUE(r.states.empty());
    return;
  }
  ASSERT_TRUE(r.status == PlanStatus::kOptimal || r.status == PlanStatus::kAcceptable)
      << to_string(r.status) << ": " << r.message;
  EXPECT_LE(r.max_violation, 1e-5);
  check_trajectory(b, r);
}

INSTANTIATE_TEST_SUITE_P(Problems, BuiltinSuite,
                         ::testing::Values("fig5_obstacle", "obstacle_accelerate", "cruise_6s",
                                           "narrow_passage", "s_curve", "u_turn", "coarse_bend",
                                           "lane_change", "standstill_start", "high_speed_curve",
                                           "infeasible_narrow", "yield_oncoming"));

TEST(Planner, Fig5AsThePaperDescribesIt) {
  Planner planner(unhurried());
  const BuiltinProblem b = builtin_problem("fig5_obstacle");
  const PlanResult r = planner.plan(b.problem);
  ASSERT_TRUE(has_trajectory(r.status));
  // Measured 35 (the paper: 46); iterations are deterministic, the margin is for other compilers.
  EXPECT_LE(r.iterations, 38);
  EXPECT_GE(r.iterations, 30);
  // The optimum slows down from 3 m/s and moves sideways at the reduced speed.
  double v_min = INFINITY, y_max = -INFINITY, v_max_moving = 0.0;
  for (const State& s : r.states) {
    v_min = std::min(v_min, s.v);
    y_max = std::max(y_max, s.y);
    if (s.y > 0.3 && s.y < 1.5) v_max_moving = std::max(v_max_moving, s.v);
  }
  EXPECT_LT(v_min, b.problem.start.v - 0.3);
  EXPECT_GT(y_max, 0.6 + 1.0);  // past the obstacle's edge at y = 0.6 with margin
  EXPECT_GT(v_max_moving, 0.0);
  EXPECT_LT(v_max_moving, b.problem.start.v - 0.2);
  // The P-controller's guess drives through the obstacle (as in the paper); the plan does not.
  const Box car = builtin_problem("fig5_obstacle").obstacles[0];
  bool guess_hits = false, plan_hits = false;
  for (size_t k = 0; k < r.guess_states.size(); ++k) {
    guess_hits |= rectangles_overlap(footprint(r.guess_states[k], VehicleParams{}), car);
    plan_hits |= rectangles_overlap(footprint(r.states[k], VehicleParams{}), car);
  }
  EXPECT_TRUE(guess_hits);
  EXPECT_FALSE(plan_hits);
}

TEST(Planner, WarmStartOfTheCruiseTakesAtMostOneIteration) {
  const PlanningProblem p0 = builtin_problem("cruise_6s").problem;
  Planner planner(unhurried());
  PlanResult prev = planner.plan(p0);
  ASSERT_TRUE(has_trajectory(prev.status));
  PlanningProblem p = p0;
  for (int cycle = 0; cycle < 10; ++cycle) {
    p.start = prev.states[1];
    const PlanResult r = planner.plan(p, &prev.warm_start, 0.1);
    ASSERT_TRUE(has_trajectory(r.status)) << r.message;
    EXPECT_TRUE(r.warm_started);
    EXPECT_LE(r.iterations, 1) << "cycle " << cycle;  // measured: 0
    prev = r;
  }
  // A different reference line is a clean cold start.
  p.reference_id = "other";
  const PlanResult cold = planner.plan(p, &prev.warm_start, 0.1);
  EXPECT_FALSE(cold.warm_started);
}

TEST(Planner, WarmStartsAcrossTheSuiteStayWithinTheirMeasuredIterations) {
  // Most iterations of a warm cycle in the first 10 self-replay cycles, as measured with
  // warm_tail_steps 3 (deterministic; + 1 for other compilers' rounding; with the old shift:
  // u_turn and coarse_bend 4, lane_change and high_speed_curve 3, yield_oncoming 8).
  const std::map<std::string, int> measured = {{"fig5_obstacle", 11},   {"obstacle_accelerate", 3},
                                               {"cruise_6s", 0},        {"narrow_passage", 1},
                                               {"s_curve", 6},          {"u_turn", 2},
                                               {"coarse_bend", 2},      {"lane_change", 2},
                                               {"standstill_start", 3}, {"high_speed_curve", 2},
                                               {"yield_oncoming", 6}};
  for (const auto& b : builtin_problems()) {
    if (!b.feasible) continue;
    ASSERT_TRUE(measured.count(b.name)) << b.name;
    Planner planner(unhurried());
    PlanResult prev = planner.plan(b.problem);
    ASSERT_TRUE(has_trajectory(prev.status)) << b.name;
    PlanningProblem p = b.problem;
    int most = 0;
    for (int cycle = 0; cycle < 10; ++cycle) {
      p.start = prev.states[1];
      advance_obstacles(p, 1);
      const PlanResult r = planner.plan(p, &prev.warm_start, 0.1);
      ASSERT_TRUE(has_trajectory(r.status)) << b.name << " cycle " << cycle << ": " << r.message;
      most = std::max(most, r.iterations);
      prev = r;
    }
    EXPECT_LE(most, measured.at(b.name) + 1) << b.name;
  }
}

// Closing in on a stop 40 m ahead (a travel limit fixed on the road, as behind a queue): the
// limit's row is active at the horizon's end, and its multiplier must stay at the end of the
// shifted warm start (warm_tail_steps) instead of moving one step inwards, where the new
// optimum has the row inactive. Iterations per warm cycle, deterministic.
int most_warm_iterations_before_a_stop(int warm_tail_steps, int* total) {
  PlanningProblem p = builtin_problem("cruise_6s").problem;
  const double stop_x = p.start.x + 40.0;  // straight road along +x
  p.max_travel = stop_x - p.start.x;
  SolverOptions o = unhurried();
  o.warm_tail_steps = warm_tail_steps;
  Planner planner(o);
  PlanResult prev = planner.plan(p);
  EXPECT_TRUE(has_trajectory(prev.status)) << prev.message;
  int most = 0;
  *total = 0;
  for (int cycle = 0; cycle < 10 && has_trajectory(prev.status); ++cycle) {
    p.start = prev.states[1];
    p.max_travel = stop_x - p.start.x;
    const PlanResult r = planner.plan(p, &prev.warm_start, 0.1);
    EXPECT_TRUE(has_trajectory(r.status)) << "cycle " << cycle << ": " << r.message;
    EXPECT_TRUE(r.warm_started) << "cycle " << cycle;
    most = std::max(most, r.iterations);
    *total += r.iterations;
    prev = r;
  }
  return most;
}

TEST(Planner, WarmStartKeepsTheEndsMultipliersAtTheEnd) {
  int kept = 0, moved = 0;
  const int most_kept = most_warm_iterations_before_a_stop(3, &kept);
  const int most_moved = most_warm_iterations_before_a_stop(0, &moved);
  EXPECT_LE(most_kept, 5) << "total " << kept;    // measured: 5
  EXPECT_LE(kept, 28);                            // measured: 26 in 10 cycles
  EXPECT_GE(moved, 50) << "most " << most_moved;  // measured: 56 (most 7) with the old shift
  EXPECT_LT(kept, moved);
}

TEST(Planner, HuberKeepsTheLaneChangeGentle) {
  PlanningProblem p = builtin_problem("lane_change").problem;
  auto peak_lateral = [](const PlanResult& r) {
    double m = 0.0;
    for (const State& s : r.states) m = std::max(m, std::abs(s.v * s.v * s.kappa));
    return m;
  };
  Planner planner(unhurried());
  const PlanResult huber = planner.plan(p);
  p.weights.huber_lat = 100.0;  // the whole 3.5 m offset in the quadratic core
  const PlanResult quadratic = planner.plan(p);
  ASSERT_TRUE(has_trajectory(huber.status));
  ASSERT_TRUE(has_trajectory(quadratic.status));
  EXPECT_LT(peak_lateral(huber), 0.8 * peak_lateral(quadratic));
}

TEST(Planner, StopsBeforeTheTravelLimit) {
  PlanningProblem p = builtin_problem("cruise_6s").problem;
  p.max_travel = 25.0;
  Planner planner(unhurried());
  const PlanResult r = planner.plan(p);
  ASSERT_TRUE(has_trajectory(r.status)) << r.message;
  const VehicleParams& v = p.vehicle;
  for (const State& s : r.states) {
    // Straight road along +x from x = 0: the front bumper's x.
    EXPECT_LE(s.x + (v.wheelbase + v.front_overhang()) * std::cos(s.theta),
              p.start.x + 25.0 + 1e-3);
  }
  EXPECT_LT(r.states.back().v, 0.2);
}

// The hardest stop from 8 m/s at a = 0 with a_min = -4, j = +-4 (closed form): 1 s ramping the
// deceleration up (7.333 m, v -> 6), 1 s at -4 m/s^2 (4 m, v -> 2), 1 s releasing it (0.667 m).
TEST(Planner, HardestStopEndsAtRest) {
  Limits l;
  double t = 0.0;
  EXPECT_NEAR(min_stopping_distance(8.0, 0.0, l, &t), 12.0, 0.01);
  // The stop is integrated at 1 ms: speed reaches 0 while the release still has a few hundredths
  // of m/s^2 left (measured: 43 ms before the closed form's 3 s); the distance is what matters.
  EXPECT_NEAR(t, 3.0, 0.05);
  // From 2 m/s already braking at -4 m/s^2: only the release, 2 - 2 + 2/3 m.
  EXPECT_NEAR(min_stopping_distance(2.0, -4.0, l), 2.0 / 3.0, 0.01);
  EXPECT_EQ(min_stopping_distance(0.0, 0.0, l), 0.0);
}

// A travel limit 5 m ahead of the front bumper at 10 m/s, where the car needs 17.5 m: the plan
// stops as hard as it can, at rest within the horizon, and the front bumper goes no farther than
// that stop plus the band (checked against the closed-form stop, not the planner's own figure).
TEST(Planner, TravelLimitInsideTheStoppingDistanceStopsHardest) {
  PlanningProblem p = builtin_problem("cruise_6s").problem;
  const VehicleParams& v = p.vehicle;
  const double lf = v.wheelbase + v.front_overhang();
  p.max_travel = lf + 5.0;
  Planner planner(unhurried());
  const PlanResult r = planner.plan(p);
  ASSERT_EQ(r.status, PlanStatus::kOptimal) << r.message;
  EXPECT_LE(r.iterations, 40);
  EXPECT_NE(r.message.find("closer than the stopping distance"), std::string::npos);
  // From 10 m/s, a = 0: 1 s ramp (9.333 m, v -> 8), 1.5 s at -4 (7.5 m, v -> 2), 1 s release.
  const double hardest = 9.0 + 1.0 / 3.0 + 7.5 + 2.0 / 3.0;
  for (const State& s : r.states) {
    EXPECT_LE(s.x + lf * std::cos(s.theta) - (p.start.x + lf), hardest + 0.25 + 1e-3);
  }
  EXPECT_LT(r.states.back().v, 0.05);
}

TEST(Planner, RecoversFromAStartOutsideTheCorridor) {
  PlanningProblem p = builtin_problem("cruise_6s").problem;
  p.start.y = -1.2;  // right circle edge 1.2 + 1.38 beyond the lane edge at -1.75
  SolverOptions o;
  o.time_budget_ms = 2000.0;  // outcomes, not speed
  Planner planner(o);
  const PlanResult r = planner.plan(p);
  ASSERT_TRUE(has_trajectory(r.status)) << to_string(r.status) << ": " << r.message;
  EXPECT_TRUE(r.start_outside_corridor);
  EXPECT_GT(r.start_violation_m, 0.5);
  EXPECT_NE(r.message.find("outside"), std::string::npos);
  // By the end of the horizon both circles are back inside: their full radius from both edges.
  const State& last = r.states.back();
  const VehicleParams& veh = p.vehicle;
  const double R = std::max(std::hypot(veh.rear_overhang, 0.5 * veh.width),
                            std::hypot(veh.front_overhang(), 0.5 * veh.width));
  for (double off : {0.0, veh.wheelbase}) {
    const Point2 c{last.x + off * std::cos(last.theta), last.y + off * std::sin(last.theta)};
    EXPECT_GE(side_distance(p.right, c), R - 1e-4) << "circle at " << off;
    EXPECT_LE(side_distance(p.left, c), -(R - 1e-4)) << "circle at " << off;
  }
  // Deep outside (already across the boundary): an answer, never a crash or a hang.
  p.start.y = -4.0;
  const PlanResult deep = planner.plan(p);
  EXPECT_TRUE(deep.start_outside_corridor) << to_string(deep.status) << ": " << deep.message;
  ASSERT_TRUE(has_trajectory(deep.status)) << to_string(deep.status) << ": " << deep.message;
  EXPECT_GT(deep.start_violation_m, 2.0);
  EXPECT_GT(deep.states.back().y, deep.states.front().y + 1.0);  // on its way back in
}

TEST(Planner, ReportsInvalidInputNamingTheField) {
  const PlanningProblem good = builtin_problem("cruise_6s").problem;
  struct Bad {
    const char* field;
    std::function<void(PlanningProblem&)> edit;
  };
  const std::vector<Bad> cases = {
      {"reference", [](PlanningProblem& p) { p.reference.clear(); }},
      {"left", [](PlanningProblem& p) { p.left.resize(1); }},
      {"right", [](PlanningProblem& p) { p.right[3].y = INFINITY; }},
      {"start.x", [](PlanningProblem& p) { p.start.x = NAN; }},
      {"start.v", [](PlanningProblem& p) { p.start.v = -1.0; }},
      {"dt", [](PlanningProblem& p) { p.dt = 0.0; }},
      {"dt", [](PlanningProblem& p) { p.dt = -0.1; }},
      {"horizon", [](PlanningProblem& p) { p.horizon = 0.04; }},
      {"vehicle.width", [](PlanningProblem& p) { p.vehicle.width = -1.9; }},
      {"vehicle.length", [](PlanningProblem& p) { p.vehicle.length = 1.0; }},
      {"target_speed", [](PlanningProblem& p) { p.target_speed = NAN; }},
      {"limits.a_min", [](PlanningProblem& p) { p.limits.a_min = 1.0; }},
      {"weights.lat", [](PlanningProblem& p) { p.weights.lat = -1.0; }},
      {"left/right", [](PlanningProblem& p) { std::swap(p.left[0], p.right[0]); }},
      // Ranges that keep the work bounded and the problem plausible (issue 9).
      {"target_speed: must be in [0, 70] m/s, got 1e+06",
       [](PlanningProblem& p) { p.target_speed = 1e6; }},
      {"start.v: must be in [0, 70]", [](PlanningProblem& p) { p.start.v = 1e3; }},
      {"dt: must be in [0.01, 1] s, got 1e-09", [](PlanningProblem& p) { p.dt = 1e-9; }},
      {"horizon: must be in (0, 30] s, got 1e+06", [](PlanningProblem& p) { p.horizon = 1e6; }},
      {"vehicle.length: must be in (0, 25] m, got 100",
       [](PlanningProblem& p) { p.vehicle.length = 100.0; }},
      {"limits.a_max: must be in (0, 20]", [](PlanningProblem& p) { p.limits.a_max = -2.0; }},
      {"weights.terminal: must be in [0, 1e+06]",
       [](PlanningProblem& p) { p.weights.terminal = -1.0; }},
      {"reference: has 100001 points",
       [](PlanningProblem& p) {
         p.reference.clear();
         for (int k = 0; k <= 100000; ++k) p.reference.push_back({1e-3 * k, 0.0});
       }},
      {"left: 1e+06 m long", [](PlanningProblem& p) { p.left.back().x = 1e6; }},
      // A boundary given against the reference's direction, or both sides swapped.
      {"left: runs against the reference line",
       [](PlanningProblem& p) { std::reverse(p.left.begin(), p.left.end()); }},
      {"right: runs against the reference line",
       [](PlanningProblem& p) { std::reverse(p.right.begin(), p.right.end()); }},
      {"left/right: the left boundary lies right of the right one",
       [](PlanningProblem& p) { std::swap(p.left, p.right); }},
      {"m outside the corridor at its closest sample",
       [](PlanningProblem& p) {
         for (auto& q : p.reference) q.y += 500.0;
       }},
  };
  Planner planner(unhurried());
  for (const Bad& c : cases) {
    PlanningProblem p = good;
    c.edit(p);
    const PlanResult r = planner.plan(p);
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput) << c.field;
    EXPECT_NE(r.message.find(c.field), std::string::npos) << "message: " << r.message;
    EXPECT_TRUE(r.states.empty());
  }
  // The planner still works afterwards.
  EXPECT_TRUE(has_trajectory(planner.plan(good).status));
}

// Options outside their ranges are invalid input too, before any work is done.
TEST(Planner, ReportsInvalidOptionsNamingTheField) {
  const PlanningProblem p = builtin_problem("cruise_6s").problem;
  struct Bad {
    const char* message;
    std::function<void(SolverOptions&)> edit;
  };
  const std::vector<Bad> cases = {
      {"options.resample_step: must be in [0.02, 1] m, got 1e-09",
       [](SolverOptions& o) { o.resample_step = 1e-9; }},
      {"options.quadrature_order: must be in [1, 64], got 1000",
       [](SolverOptions& o) { o.quadrature_order = 1000; }},
      {"options.time_budget_ms: must be in (0, 1e+09] ms, got -1",
       [](SolverOptions& o) { o.time_budget_ms = -1.0; }},
      {"options.tol: must be in (0, 1]", [](SolverOptions& o) { o.tol = 0.0; }},
      {"options.linear_solver: expected ldl", [](SolverOptions& o) { o.linear_solver = "x"; }},
  };
  for (const Bad& c : cases) {
    SolverOptions o = unhurried();
    c.edit(o);
    const PlanResult r = Planner(o).plan(p);
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput) << c.message;
    EXPECT_NE(r.message.find(c.message), std::string::npos) << "message: " << r.message;
    EXPECT_EQ(r.message, "options." + validate_options(o));
  }
}

// The time budget bounds the whole call: a budget that ends before Ipopt starts gives a timeout
// that says where, with no iterations.
TEST(Planner, BudgetCutsOffBeforeIpoptAndSaysWhere) {
  SolverOptions o;
  o.time_budget_ms = 1e-3;
  o.guess_follows_corridor = true;
  const PlanResult r = Planner(o).plan(builtin_problem("fig5_obstacle").problem);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_TRUE(r.cut_off_by_time);
  EXPECT_NE(r.message.find("before Ipopt"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("reached in the"), std::string::npos) << r.message;
}

// An HSL solver without libhsl.so is reported, not an abort of the process.
TEST(Planner, UnavailableLinearSolverIsReported) {
  if (void* h = dlopen("libhsl.so", RTLD_LAZY)) {
    dlclose(h);
    GTEST_SKIP() << "libhsl.so is installed here";
  }
  for (const char* name : {"ma27", "ma57", "ma97"}) {
    EXPECT_NE(linear_solver_unavailable(name).find("libhsl.so"), std::string::npos) << name;
    SolverOptions o = unhurried();
    o.linear_solver = name;
    const PlanResult r = Planner(o).plan(builtin_problem("cruise_6s").problem);
    EXPECT_EQ(r.status, PlanStatus::kSolverError) << name;
    EXPECT_NE(r.message.find("choose linear_solver ldl or mumps"), std::string::npos) << r.message;
  }
  EXPECT_EQ(linear_solver_unavailable("ldl"), "");
  EXPECT_EQ(linear_solver_unavailable("mumps"), "");
}

TEST(Planner, IsDeterministic) {
  const PlanningProblem p = builtin_problem("narrow_passage").problem;
  SolverOptions o;
  o.time_budget_ms = 2000.0;  // the same answer, whatever the machine's speed
  Planner a(o), b(o);
  const PlanResult ra = a.plan(p), rb = b.plan(p);
  ASSERT_FALSE(ra.states.empty()) << ra.message;
  ASSERT_EQ(ra.states.size(), rb.states.size());
  for (size_t k = 0; k < ra.states.size(); ++k) {
    EXPECT_EQ(ra.states[k].x, rb.states[k].x);
    EXPECT_EQ(ra.states[k].y, rb.states[k].y);
  }
  EXPECT_EQ(ra.iterations, rb.iterations);
}

TEST(Planner, MirroredSceneGivesTheMirroredPlan) {
  const PlanningProblem p = builtin_problem("narrow_passage").problem;
  PlanningProblem m = p;
  auto flip = [](Polyline2 pts) {
    for (auto& q : pts) q.y = -q.y;
    return pts;
  };
  m.reference = flip(p.reference);
  m.left = flip(p.right);
  m.right = flip(p.left);
  m.start.y = -p.start.y;
  m.start.theta = -p.start.theta;
  Planner planner(unhurried());
  const PlanResult r = planner.plan(p), rm = planner.plan(m);
  ASSERT_TRUE(has_trajectory(r.status));
  ASSERT_TRUE(has_trajectory(rm.status));
  for (size_t k = 0; k < r.states.size(); ++k) {
    EXPECT_NEAR(rm.states[k].x, r.states[k].x, 1e-3);
    EXPECT_NEAR(rm.states[k].y, -r.states[k].y, 1e-3);
    EXPECT_NEAR(rm.states[k].kappa, -r.states[k].kappa, 1e-4);
  }
}

TEST(Planner, LinearSolversAgree) {
  for (const char* name : {"narrow_passage", "lane_change"}) {
    const PlanningProblem p = builtin_problem(name).problem;
    SolverOptions a, b;
    a.linear_solver = "ldl";
    b.linear_solver = "mumps";
    b.time_budget_ms = a.time_budget_ms = 5000.0;
    const PlanResult ra = Planner(a).plan(p), rb = Planner(b).plan(p);
    ASSERT_TRUE(has_trajectory(ra.status) && has_trajectory(rb.status)) << name;
    for (size_t k = 0; k < ra.states.size(); ++k) {
      EXPECT_NEAR(ra.states[k].x, rb.states[k].x, 1e-3) << name;
      EXPECT_NEAR(ra.states[k].y, rb.states[k].y, 1e-3) << name;
    }
  }
}

TEST(Planner, ATinyBudgetCutsTheSolveOff) {
  SolverOptions o;
  o.time_budget_ms = 0.5;
  Planner planner(o);
  const PlanResult r = planner.plan(builtin_problem("fig5_obstacle").problem);
  EXPECT_TRUE(r.status == PlanStatus::kTimeout || r.status == PlanStatus::kFeasibleCutoff)
      << to_string(r.status);
  EXPECT_LT(r.iterations, 20);
  if (r.status == PlanStatus::kFeasibleCutoff) {
    EXPECT_LE(r.max_violation, 1e-5);
  }
}

// Without a time budget only the iteration limit ends a solve: the same iterations and plan as
// with a budget far beyond the solve's time, and no cut-off.
TEST(Planner, WithoutATimeBudgetNothingIsCutOff) {
  SolverOptions o;
  o.time_budget_ms.reset();
  const PlanResult r = Planner(o).plan(builtin_problem("fig5_obstacle").problem);
  const PlanResult u = Planner(unhurried()).plan(builtin_problem("fig5_obstacle").problem);
  ASSERT_TRUE(has_trajectory(r.status)) << r.message;
  EXPECT_FALSE(r.cut_off_by_time);
  EXPECT_EQ(r.iterations, u.iterations);
  ASSERT_EQ(r.states.size(), u.states.size());
  EXPECT_EQ(r.states.back().x, u.states.back().x);
}

// The README's claims about the limited-memory Hessian: it solves the cruise with more
// iterations than the exact Hessian, and does not solve the S-curve within 300 iterations.
TEST(Planner, LimitedMemoryHessianNeedsMoreIterations) {
  SolverOptions o = unhurried();
  o.time_budget_ms = 1e5;
  o.exact_hessian = false;
  const PlanResult cruise = Planner(o).plan(builtin_problem("cruise_6s").problem);
  const PlanResult exact = Planner(unhurried()).plan(builtin_problem("cruise_6s").problem);
  ASSERT_TRUE(has_trajectory(cruise.status)) << cruise.message;
  ASSERT_TRUE(has_trajectory(exact.status)) << exact.message;
  // Measured 5 against 4 (tol 1e-4; 6 against 4 at the former tol 1e-5).
  EXPECT_EQ(exact.iterations, 4);
  EXPECT_EQ(cruise.iterations, 5);
  const PlanResult s = Planner(o).plan(builtin_problem("s_curve").problem);
  EXPECT_FALSE(s.status == PlanStatus::kOptimal || s.status == PlanStatus::kAcceptable);
  EXPECT_EQ(s.iterations, o.max_iterations);
}

// Ipopt's task timers are routed to the planner's clock (libipopt calls CpuTime through its PLT,
// so the planner's definition wins), and which clock they read changes nothing of the solution.
TEST(Planner, IpoptTimersUseThePlannersClock) {
  const auto b = builtin_problem("s_curve");
  SolverOptions fast = unhurried(), slow = unhurried();
  slow.fast_ipopt_clock = false;
  const auto before = ipopt_clock::calls.load();
  const PlanResult a = Planner(fast).plan(b.problem);
  const auto after = ipopt_clock::calls.load();
  EXPECT_GT(after - before, 10u * static_cast<unsigned>(a.iterations));
  const PlanResult c = Planner(slow).plan(b.problem);
  EXPECT_GT(ipopt_clock::calls.load(), after);
  ASSERT_EQ(a.status, c.status);
  EXPECT_EQ(a.iterations, c.iterations);
  ASSERT_EQ(a.states.size(), c.states.size());
  for (size_t k = 0; k < a.states.size(); ++k) {
    EXPECT_EQ(a.states[k].x, c.states[k].x);
    EXPECT_EQ(a.states[k].y, c.states[k].y);
  }
}

}  // namespace
}  // namespace planner
