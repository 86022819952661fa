// The collision circles (SolverOptions::num_circles, issue 8 class 7): their geometry against
// the car's rectangle, and a gap that two circles cannot pass and four can, checked with the
// car's rectangle against the obstacle.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "planner/builtin_problems.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

// Cars of different proportions: the default, a van, a small car with a short rear overhang.
const VehicleParams kCars[] = {{}, {5.9, 2.1, 3.6, 1.0}, {3.6, 1.6, 2.4, 0.5}};

// Distance from (x, y) in the body frame (rear axle, x forward) to the nearest circle centre.
double nearest_centre(const CollisionCircles& c, double x, double y) {
  double best = INFINITY;
  for (double o : c.offsets) best = std::min(best, std::hypot(x - o, y));
  return best;
}

TEST(Circles, ThreeToEightCoverTheRectangleWithTheSmallestRadiusOfTheirLayout) {
  std::mt19937 rng(7);
  for (const VehicleParams& v : kCars) {
    for (int k = 3; k <= 8; ++k) {
      const CollisionCircles c = collision_circles(v, k);
      ASSERT_EQ(static_cast<int>(c.offsets.size()), k);
      // Each circle covers a length / k slice: centres at the slices' middles.
      const double slice = v.length / k;
      for (int i = 0; i < k; ++i)
        EXPECT_NEAR(c.offsets[i], -v.rear_overhang + (i + 0.5) * slice, 1e-12);
      EXPECT_NEAR(c.radius, std::sqrt(slice * slice / 4.0 + v.width * v.width / 4.0), 1e-12);
      // Random points of the rectangle (and its corners) are inside a circle.
      std::uniform_real_distribution<double> ux(-v.rear_overhang, v.length - v.rear_overhang);
      std::uniform_real_distribution<double> uy(-0.5 * v.width, 0.5 * v.width);
      for (int q = 0; q < 20000; ++q)
        ASSERT_LE(nearest_centre(c, ux(rng), uy(rng)), c.radius + 1e-12);
      // Minimal: the corners of the slices (body corners and where two slices meet on the sides)
      // are exactly at the radius from the nearest centre, so a smaller one leaves them out.
      for (int i = 0; i <= k; ++i) {
        const double x = -v.rear_overhang + i * slice;
        EXPECT_NEAR(nearest_centre(c, x, 0.5 * v.width), c.radius, 1e-12) << "k " << k;
        EXPECT_NEAR(nearest_centre(c, x, -0.5 * v.width), c.radius, 1e-12) << "k " << k;
      }
    }
  }
}

TEST(Circles, TwoAreThePapersAtTheAxlesCoveringTheCorners) {
  for (const VehicleParams& v : kCars) {
    const CollisionCircles c = collision_circles(v, 2);
    ASSERT_EQ(c.offsets.size(), 2u);
    EXPECT_EQ(c.offsets[0], 0.0);
    EXPECT_EQ(c.offsets[1], v.wheelbase);
    const double hw = 0.5 * v.width;
    const double rear = std::hypot(v.rear_overhang, hw);
    const double front = std::hypot(v.length - v.wheelbase - v.rear_overhang, hw);
    EXPECT_NEAR(c.radius, std::max(rear, front), 1e-12);
    for (double y : {-hw, hw}) {
      EXPECT_LE(nearest_centre(c, -v.rear_overhang, y), c.radius + 1e-12);
      EXPECT_LE(nearest_centre(c, v.length - v.rear_overhang, y), c.radius + 1e-12);
    }
  }
  // The default car's two circles are 2 x 1.379 m wide, four 2 x 1.130 m.
  EXPECT_NEAR(2.0 * collision_circles(VehicleParams{}, 2).radius, 2.0 * std::hypot(1.0, 0.95),
              1e-12);
  EXPECT_NEAR(2.0 * collision_circles(VehicleParams{}, 4).radius, 2.0 * std::hypot(4.9 / 8.0, 0.95),
              1e-12);
}

TEST(Circles, OtherCountsAreErrorsNamingTheOption) {
  EXPECT_THROW(collision_circles(VehicleParams{}, 1), std::invalid_argument);
  EXPECT_THROW(collision_circles(VehicleParams{}, 9), std::invalid_argument);
  SolverOptions o;
  o.num_circles = 9;
  EXPECT_EQ(validate_options(o), "num_circles: must be in [2, 8], got 9");
  Planner pl(o);
  const PlanResult r = pl.plan(builtin_problem("cruise_6s").problem);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_EQ(r.message, "options.num_circles: must be in [2, 8], got 9");
}

// A straight road between curbs at y = +-2 m with a car parked at the right curb from s = 20 to
// 25 m, leaving `gap` to the left curb; the corridor keeps a 0.2 m margin from the car.
constexpr double kCurb = 2.0, kBoxS0 = 20.0, kBoxS1 = 25.0, kMargin = 0.2;
PlanningProblem gap_problem(double gap) {
  const double L = 100.0, top = kCurb - gap;
  PlanningProblem p;
  p.reference = make_path({0, 0}, 0.0, {{L, 0.0}}, 0.5);
  p.left = offset_polyline(p.reference, {{0.0, kCurb}, {L, kCurb}}, 1.0);
  p.right = offset_polyline(p.reference,
                            {{0.0, -kCurb},
                             {kBoxS0 - kMargin, -kCurb},
                             {kBoxS0 - kMargin, top + kMargin},
                             {kBoxS1 + kMargin, top + kMargin},
                             {kBoxS1 + kMargin, -kCurb},
                             {L, -kCurb}},
                            1.0);
  p.start = {0.0, 0.0, 0.0, 0.0, 6.0, 0.0};
  p.target_speed = 6.0;
  p.reference_id = "ref";
  return p;
}

// The car's footprint corners at a state (rear-axle reference).
std::array<Point2, 4> footprint(const State& s, const VehicleParams& v) {
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const double xs[2] = {-v.rear_overhang, v.length - v.rear_overhang};
  const double ys[2] = {-0.5 * v.width, 0.5 * v.width};
  std::array<Point2, 4> out;
  for (int i = 0; i < 4; ++i) {
    const double bx = xs[i / 2], by = ys[(i / 2) ^ (i % 2)];
    out[i] = {s.x + bx * c - by * sn, s.y + bx * sn + by * c};
  }
  return out;
}

// Separating axes of two convex quadrilaterals: true when they overlap.
bool overlap(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (int e = 0; e < 4; ++e) {
      const Point2 p = (*poly)[e], q = (*poly)[(e + 1) % 4];
      const double nx = q.y - p.y, ny = p.x - q.x;
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const Point2& u : a) {
        amin = std::min(amin, nx * u.x + ny * u.y);
        amax = std::max(amax, nx * u.x + ny * u.y);
      }
      for (const Point2& u : b) {
        bmin = std::min(bmin, nx * u.x + ny * u.y);
        bmax = std::max(bmax, nx * u.x + ny * u.y);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

// The plan's footprint, at its states and 10 poses linearly between each two, never overlaps
// the parked car and stays between the curbs; returns the rear bumper's last x.
double check_plan(const PlanResult& r, const VehicleParams& v, double gap) {
  const std::array<Point2, 4> parked = {{{kBoxS0, -kCurb - 1.0},
                                         {kBoxS1, -kCurb - 1.0},
                                         {kBoxS1, kCurb - gap},
                                         {kBoxS0, kCurb - gap}}};
  for (size_t i = 0; i + 1 < r.states.size(); ++i) {
    for (int q = 0; q < 10; ++q) {
      const double u = q / 10.0;
      const State& a = r.states[i];
      const State& b = r.states[i + 1];
      const State s{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
                    a.theta + u * (b.theta - a.theta)};
      const std::array<Point2, 4> car = footprint(s, v);
      EXPECT_FALSE(overlap(car, parked)) << "state " << i << " + " << u;
      for (const Point2& c : car) EXPECT_LE(c.y, kCurb + 1e-6) << "state " << i;
    }
  }
  const State& e = r.states.back();
  return e.x - v.rear_overhang * std::cos(e.theta);
}

// A gap of 2.5 m between the parked car and the curb plus the margin: the corridor is 2.5 m wide
// there, narrower than two circles (2.76 m) and three (2.51 m), wider than four (2.26 m).
TEST(Circles, FourPassAGapThatTwoCannot) {
  const double gap = 2.5 + kMargin;
  const PlanningProblem p = gap_problem(gap);
  const VehicleParams& v = p.vehicle;
  for (int k : {2, 3}) {
    SolverOptions o;
    o.num_circles = k;
    o.time_budget_ms = 1e9;
    Planner pl(o);
    const PlanResult r = pl.plan(p);
    // Infeasible (the cold guess drives into the gap, and Ipopt converges to a point of local
    // infeasibility), or a plan that stops before the parked car.
    if (r.status == PlanStatus::kInfeasible) continue;
    ASSERT_TRUE(has_trajectory(r.status)) << k << ": " << to_string(r.status) << " " << r.message;
    // The front bumper never reaches the parked car.
    for (const State& s : r.states)
      ASSERT_LT(s.x + (v.length - v.rear_overhang) * std::cos(s.theta), kBoxS0) << k;
    EXPECT_LT(r.states.back().v, 0.05) << k;
    check_plan(r, v, gap);
  }
  SolverOptions o;
  o.num_circles = 4;
  o.time_budget_ms = 1e9;
  Planner pl(o);
  const PlanResult r = pl.plan(p);
  ASSERT_EQ(r.status, PlanStatus::kOptimal) << r.message;
  EXPECT_GT(check_plan(r, v, gap), kBoxS1) << "past the parked car at the end of the horizon";
  EXPECT_LE(r.iterations, 60);
}

// A gap of 2.2 m plus the margin: narrower than four circles (2.26 m), wider than six (2.07 m).
TEST(Circles, SixPassAGapThatFourCannot) {
  const double gap = 2.2 + kMargin;
  const PlanningProblem p = gap_problem(gap);
  const VehicleParams& v = p.vehicle;
  SolverOptions o;
  o.time_budget_ms = 1e9;
  o.num_circles = 4;
  const PlanResult r4 = Planner(o).plan(p);
  if (r4.status != PlanStatus::kInfeasible) {
    ASSERT_TRUE(has_trajectory(r4.status)) << to_string(r4.status) << " " << r4.message;
    for (const State& s : r4.states)
      ASSERT_LT(s.x + (v.length - v.rear_overhang) * std::cos(s.theta), kBoxS0);
  }
  o.num_circles = 6;
  const PlanResult r6 = Planner(o).plan(p);
  ASSERT_EQ(r6.status, PlanStatus::kOptimal) << r6.message;
  EXPECT_GT(check_plan(r6, v, gap), kBoxS1) << "past the parked car at the end of the horizon";
  EXPECT_LE(r6.iterations, 60);
}

}  // namespace
}  // namespace planner
