// Moving obstacles: the box distance against the outline computed here, the planner yielding to
// oncoming traffic (the same problem without it passes earlier), the warm start across changing
// obstacle lists, and the validation of the input.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/box_distance.hpp"
#include "planner/builtin_problems.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

// Distance from p to segment ab.
double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t =
      std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

// Signed distance to the box's outline: + outside, - inside (by the point-in-polygon test).
double outline_distance(Point2 p, const PredictedBox& b) {
  const double c = std::cos(b.heading), s = std::sin(b.heading);
  Point2 q[4];
  const double fl[4] = {0.5, -0.5, -0.5, 0.5}, fw[4] = {0.5, 0.5, -0.5, -0.5};
  for (int k = 0; k < 4; ++k) {
    q[k] = {b.x + fl[k] * b.length * c - fw[k] * b.width * s,
            b.y + fl[k] * b.length * s + fw[k] * b.width * c};
  }
  double d = INFINITY;
  bool inside = true;
  for (int k = 0; k < 4; ++k) {
    const Point2 a = q[k], e = q[(k + 1) % 4];
    d = std::min(d, segment_distance(p, a, e));
    // Counter-clockwise corners: inside is left of every edge.
    inside &= (e.x - a.x) * (p.y - a.y) - (e.y - a.y) * (p.x - a.x) > 0.0;
  }
  return inside ? -d : d;
}

TEST(BoxDistance, IsTheSignedDistanceToTheOutline) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-6.0, 6.0), h(-4.0, 4.0), ext(0.5, 6.0);
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const PredictedBox b{u(rng), u(rng), h(rng), ext(rng), ext(rng)};
    const Point2 p{u(rng), u(rng)};
    const double want = outline_distance(p, b);
    inside += want < 0.0;
    ASSERT_NEAR(box_distance(p, b).dist, want, 1e-9) << "trial " << trial;
  }
  EXPECT_GT(inside, 50);  // the inside branch was exercised
}

TEST(BoxDistance, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-6.0, 6.0), h(-4.0, 4.0), ext(0.5, 6.0);
  const double step = 1e-6;
  for (int trial = 0; trial < 500; ++trial) {
    const PredictedBox b{u(rng), u(rng), h(rng), ext(rng), ext(rng)};
    const Point2 p{u(rng), u(rng)};
    const BoxDistance d = box_distance(p, b);
    const BoxDistance dxp = box_distance({p.x + step, p.y}, b),
                      dxm = box_distance({p.x - step, p.y}, b);
    const BoxDistance dyp = box_distance({p.x, p.y + step}, b),
                      dym = box_distance({p.x, p.y - step}, b);
    ASSERT_NEAR(d.grad[0], (dxp.dist - dxm.dist) / (2 * step), 1e-6) << "trial " << trial;
    ASSERT_NEAR(d.grad[1], (dyp.dist - dym.dist) / (2 * step), 1e-6) << "trial " << trial;
    ASSERT_NEAR(d.hess[0], (dxp.grad[0] - dxm.grad[0]) / (2 * step), 1e-4) << "trial " << trial;
    ASSERT_NEAR(d.hess[1], (dyp.grad[0] - dym.grad[0]) / (2 * step), 1e-4) << "trial " << trial;
    ASSERT_NEAR(d.hess[2], (dyp.grad[1] - dym.grad[1]) / (2 * step), 1e-4) << "trial " << trial;
  }
}

SolverOptions unhurried() {
  SolverOptions o;
  o.time_budget_ms = 5000.0;
  o.guess_follows_corridor = true;  // as the closed loop plans
  return o;
}

// Where the plan's rear axle is at time t.
double x_at(const PlanResult& r, double t) {
  return r.states[static_cast<size_t>(std::lround(t / 0.1))].x;
}

TEST(MovingObstacles, ThePlanWaitsForOncomingTrafficBesideTheParkedCar) {
  const BuiltinProblem b = builtin_problem("yield_oncoming");
  Planner with(unhurried()), without(unhurried());
  const PlanResult r = with.plan(b.problem);
  ASSERT_TRUE(has_trajectory(r.status)) << r.message;
  PlanningProblem free_road = b.problem;
  free_road.moving_obstacles.clear();
  const PlanResult f = without.plan(free_road);
  ASSERT_TRUE(has_trajectory(f.status)) << f.message;
  // Every circle keeps its radius from the box of its time (distance to the outline, here).
  const CollisionCircles circles = default_circles(b.problem.vehicle);
  const MovingObstacle& car = b.problem.moving_obstacles[0];
  double closest = INFINITY;
  for (size_t i = 1; i < r.states.size(); ++i) {
    for (double o : circles.offsets) {
      const State& s = r.states[i];
      const Point2 c{s.x + o * std::cos(s.theta), s.y + o * std::sin(s.theta)};
      closest = std::min(closest, outline_distance(c, car.boxes[i]) - circles.radius);
    }
  }
  EXPECT_GE(closest, -1e-4);
  // Without the oncoming car the plan passes the parked car (35-40 m) sooner; with it, it is still
  // behind the parked car's end when the oncoming car's rear has passed the parked car's start.
  double t_clear = 0.0;
  while (car.boxes[std::lround(t_clear / 0.1)].x + 0.5 * car.boxes[0].length > 35.0) t_clear += 0.1;
  EXPECT_LT(x_at(r, t_clear) + 3.9, 40.0);
  EXPECT_GT(x_at(f, t_clear), x_at(r, t_clear) + 1.0);
  // The P-controller guess alone runs into it; the yielding guess does not.
  EXPECT_LE(r.iterations, 40);
}

TEST(MovingObstacles, WarmStartFollowsObstaclesByIdWhenTheListChanges) {
  BuiltinProblem b = builtin_problem("yield_oncoming");
  PlanningProblem p = b.problem;
  const Box far{140.0, 3.5, kPi, 4.6, 1.8};
  p.moving_obstacles.push_back(constant_velocity("far", far, 8.0, p));
  Planner planner(unhurried());
  PlanResult prev = planner.plan(p);
  ASSERT_TRUE(has_trajectory(prev.status)) << prev.message;
  ASSERT_EQ(prev.warm_start.obstacle_ids, (std::vector<std::string>{"oncoming", "far"}));
  // Next cycle: listed the other way round, and a third one appears.
  PlanningProblem q = p;
  q.start = prev.states[1];
  advance_obstacles(q, 1);
  std::swap(q.moving_obstacles[0], q.moving_obstacles[1]);
  q.moving_obstacles.push_back(constant_velocity("new", {150.0, 3.5, kPi, 4.6, 1.8}, 8.0, q));
  const PlanResult r = planner.plan(q, &prev.warm_start, 0.1);
  ASSERT_TRUE(has_trajectory(r.status)) << r.message;
  EXPECT_TRUE(r.warm_started);  // the multipliers were mapped, not dropped
  EXPECT_LE(r.iterations, 10);
}

TEST(MovingObstacles, MalformedObstaclesAreInvalidInputNamingTheField) {
  PlanningProblem p = builtin_problem("yield_oncoming").problem;
  p.moving_obstacles[0].boxes.pop_back();
  EXPECT_NE(validate_problem(p).find("moving_obstacles[0].boxes: 60 given, one per state (61)"),
            std::string::npos)
      << validate_problem(p);
  p = builtin_problem("yield_oncoming").problem;
  p.moving_obstacles[0].boxes[3].x = NAN;
  EXPECT_NE(validate_problem(p).find("moving_obstacles[0].boxes[3].x"), std::string::npos);
  p = builtin_problem("yield_oncoming").problem;
  p.moving_obstacles[0].boxes[5].width = -1.0;
  Planner planner(unhurried());
  const PlanResult r = planner.plan(p);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("moving_obstacles[0].boxes[5].width"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace planner
