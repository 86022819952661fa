// The problem set-up of plan() as its own unit: the shortest stop against the jerk-limited stop
// worked out by hand, the travel limit's relaxation, the corridor's start band against circle
// positions and clearances computed here on a straight corridor, and the pre-checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "plan_precheck.hpp"
#include "plan_setup.hpp"
#include "planner/corridor.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

// The smootherstep of the start band's fade.
double smootherstep(double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); }

TEST(PlanSetup, StoppingDistanceIsTheJerkLimitedStop) {
  const Limits l;  // a_min = -4, j_min = -4, j_max = 4
  // From 10 m/s at a = 0: 1 s ramping to -4 (to 8 m/s, 10 - 4/6 m), 1.5 s at -4 (to 2 m/s,
  // 12 - 4.5 m), 1 s releasing (2 - 2 + 4/6 m): 17.5 m in 3.5 s. (The 1 ms steps switch the
  // release on and off along v = a^2 / (2 j_max) and reach v = 0 some 40 ms early, at a speed
  // of millimetres per second: the distance is within a centimetre.)
  double t = 0.0;
  EXPECT_NEAR(min_stopping_distance(10.0, 0.0, l, &t), 17.5, 0.01);
  EXPECT_NEAR(t, 3.5, 0.05);
  // From 4 m/s at a = -4: braking on to 2 m/s (0.5 s, 1.5 m), then releasing (1 s, 2/3 m).
  EXPECT_NEAR(min_stopping_distance(4.0, -4.0, l, &t), 1.5 + 2.0 / 3.0, 0.01);
  EXPECT_NEAR(t, 1.5, 0.05);
  EXPECT_EQ(min_stopping_distance(0.0, 0.0, l, &t), 0.0);
  EXPECT_EQ(t, 0.0);
}

TEST(PlanSetup, TravelLimitIsMovedOutToTheEarliestStop) {
  // No limit: negative or NaN.
  for (double none : {-1.0, static_cast<double>(NAN)}) {
    const TravelLimitSetup t = travel_limit_setup(none, 100.0, 103.5, 17.5, 3.5, 6.0);
    EXPECT_FALSE(t.limited);
    EXPECT_EQ(t.stop_coef, 0.0);
  }
  // Far enough: max_travel from the start's projection, unchanged.
  TravelLimitSetup t = travel_limit_setup(40.0, 100.0, 103.5, 17.5, 3.5, 6.0);
  EXPECT_TRUE(t.limited);
  EXPECT_FALSE(t.moved);
  EXPECT_DOUBLE_EQ(t.limit_s, 140.0);
  EXPECT_DOUBLE_EQ(t.stop_coef, 1.0 / (2.0 * 2.0));  // v^2 / (2 b) at b = 2 m/s^2
  // Closer than the front bumper's stop plus the 0.25 m band: moved there.
  t = travel_limit_setup(20.0, 100.0, 103.5, 17.5, 3.5, 6.0);
  EXPECT_TRUE(t.moved);
  EXPECT_DOUBLE_EQ(t.limit_s, 103.5 + 17.5 + 0.25);
  // Just beyond the band's edge: kept.
  t = travel_limit_setup(21.3, 100.0, 103.5, 17.5, 3.5, 6.0);
  EXPECT_FALSE(t.moved);
  EXPECT_DOUBLE_EQ(t.limit_s, 121.3);
  // A stop that does not end 0.5 s before the horizon: no terminal term.
  EXPECT_EQ(travel_limit_setup(40.0, 100.0, 103.5, 17.5, 3.5, 3.9).stop_coef, 0.0);
  EXPECT_GT(travel_limit_setup(40.0, 100.0, 103.5, 17.5, 3.5, 4.1).stop_coef, 0.0);
}

// A straight corridor along +x, its left side at y = 2 and its right at y = -2, with two circles
// of radius 1.2 at 0 and 2.7 m ahead of the rear axle.
struct Straight {
  Polyline left{Polyline2{{-50.0, 2.0}, {150.0, 2.0}}};
  Polyline right{Polyline2{{-50.0, -2.0}, {150.0, -2.0}}};
  NlpData d;
  Straight(double y, double theta, double v, double horizon) {
    d.n = static_cast<int>(std::lround(horizon / 0.1)) + 1;
    d.dt = 0.1;
    d.start = {0.0, y, theta, 0.0, v, 0.0};
    d.circles.offsets = {0.0, 2.7};
    d.circles.radius = 1.2;
    d.left = &left;
    d.right = &right;
  }
  // How far circle k of a car at (x, y, theta) is short of its clearance R + margin from the
  // left side (y = 2) and from the right side (y = -2).
  double left_deficit(double y, double theta, int k, double margin) const {
    return d.circles.radius + margin - (2.0 - (y + d.circles.offsets[k] * std::sin(theta)));
  }
  double right_deficit(double y, double theta, int k, double margin) const {
    return d.circles.radius + margin - (y + d.circles.offsets[k] * std::sin(theta) + 2.0);
  }
};

// The expected bound of corridor row (state i, circle k, side) for a deficit def (band included).
double faded(double full, double def, double t_rec, int i, double dt) {
  return full - def * (1.0 - smootherstep(std::min(1.0, i * dt / t_rec)));
}

TEST(PlanSetup, StartBandInsideTheCorridorKeepsTheFullClearance) {
  const Straight s(0.0, 0.0, 5.0, 6.0);
  const StartBand b = start_band(s.d, 0.05, 0.1, 0.5, 6.0);
  EXPECT_FALSE(b.outside());
  // The right side's larger margin makes its deficit the worst: 1.3 - 2 m.
  EXPECT_NEAR(b.worst, s.right_deficit(0.0, 0.0, 0, 0.1), 1e-12);
  ASSERT_EQ(b.corridor_lower.size(), static_cast<size_t>((s.d.n - 1) * 2 * 2));
  for (size_t q = 0; q < b.corridor_lower.size(); ++q)
    EXPECT_DOUBLE_EQ(b.corridor_lower[q], q % 2 == 0 ? 1.25 : 1.3);
}

TEST(PlanSetup, StartBandRelaxesACircleOutsideOrWithinTheBand) {
  // 0.05 m outside the left clearance (1.25 m from y = 2), then 0.01 m inside it (within the
  // 0.02 m band): both circles' left rows start at deficit + band below the bound and fade back
  // within 2 s (the clamp's lower end: def / 0.5 m/s + 1.5 s < 2 s); the right rows keep theirs.
  for (const double y : {0.8, 0.74}) {
    SCOPED_TRACE(y);
    const Straight s(y, 0.0, 5.0, 6.0);
    const StartBand b = start_band(s.d, 0.05, 0.1, 0.5, 6.0);
    const double deficit = s.left_deficit(y, 0.0, 0, 0.05);
    EXPECT_NEAR(b.worst, deficit, 1e-12);
    EXPECT_EQ(b.outside(), y == 0.8);
    const double def = deficit + kStartBand;
    for (int i = 1; i < s.d.n; ++i) {
      for (int k = 0; k < 2; ++k) {
        const size_t q = (i - 1) * 4 + 2 * k;
        EXPECT_NEAR(b.corridor_lower[q], faded(1.25, def, 2.0, i, 0.1), 1e-12) << i << " " << k;
        EXPECT_DOUBLE_EQ(b.corridor_lower[q + 1], 1.3);
      }
    }
    EXPECT_DOUBLE_EQ(b.corridor_lower[19 * 4], 1.25);  // state 20: t = 2 s, faded out
  }
}

TEST(PlanSetup, StartBandSeesWhereTheFirstStepTakesTheCircles) {
  // Heading 0.1 rad towards the left side at 5 m/s: the first 0.1 s (zero controls: a straight
  // line) brings each circle 0.5 sin(0.1) m closer. The front circle (2.7 sin(0.1) m further
  // left) is 0.06 m inside its clearance now, beyond the band, and 0.01 m inside after the step,
  // within it: its left rows are relaxed by that deficit plus the band; the rear circle's, well
  // inside either way, are not.
  const double theta = 0.1, dy = 5.0 * 0.1 * std::sin(theta);
  const double y = 2.0 - 1.2 - 0.06 - 2.7 * std::sin(theta);
  const Straight s(y, theta, 5.0, 6.0);
  const StartBand b = start_band(s.d, 0.0, 0.0, 0.5, 6.0);
  EXPECT_NEAR(b.worst, -0.06, 1e-12);
  EXPECT_FALSE(b.outside());
  const double next_front = s.left_deficit(y + dy, theta, 1, 0.0);
  EXPECT_NEAR(next_front, -0.06 + dy, 1e-12);
  ASSERT_GT(next_front, -kStartBand);
  ASSERT_LT(s.left_deficit(y + dy, theta, 0, 0.0), -kStartBand);
  const double def = next_front + kStartBand;
  const double t_rec = std::clamp(def / 0.5 + 1.5, 2.0, 0.8 * 6.0);
  for (int i = 1; i < s.d.n; ++i) {
    EXPECT_DOUBLE_EQ(b.corridor_lower[(i - 1) * 4], 1.2) << i;  // rear circle, left
    EXPECT_NEAR(b.corridor_lower[(i - 1) * 4 + 2], faded(1.2, def, t_rec, i, 0.1), 1e-9) << i;
  }
}

TEST(PlanSetup, StartBandRecoveryTimeIsClampedToTheHorizon) {
  // 1 m outside: def / rate + 1.5 s = 3.54 s, more than 0.8 of a 4 s horizon (3.2 s).
  const double y = 1.8;
  const Straight s(y, 0.0, 5.0, 4.0);
  const StartBand b = start_band(s.d, 0.0, 0.0, 0.5, 4.0);
  const double def = s.left_deficit(y, 0.0, 0, 0.0) + kStartBand;
  EXPECT_NEAR(def, 1.02, 1e-12);
  for (int i = 1; i < s.d.n; ++i)
    EXPECT_NEAR(b.corridor_lower[(i - 1) * 4], faded(1.2, def, 3.2, i, 0.1), 1e-12) << i;
}

// A straight problem on the corridor above (no smoothing, no resampling: the polylines as given).
struct StraightProblem {
  PlanningProblem p;
  std::unique_ptr<PreparedCorridor> cor;
  SolverOptions opt;
  explicit StraightProblem(double max_travel) {
    p.reference = {{-50.0, 0.0}, {150.0, 0.0}};
    p.left = {{-50.0, 2.0}, {150.0, 2.0}};
    p.right = {{-50.0, -2.0}, {150.0, -2.0}};
    p.start = {10.0, 0.0, 2.0 * kPi + 0.05, 0.0, 0.0, 0.0};
    p.max_travel = max_travel;
    CorridorOptions co;
    co.smooth = false;
    co.resample = false;
    cor = prepare_corridor(p.reference, p.left, p.right, co);
  }
};

TEST(PlanSetup, SetUpProblemUnwrapsTheHeadingAndLimitsTheFrontBumper) {
  const StraightProblem sp(0.1);  // at rest, 0.1 m before the limit
  const ProblemSetup s = set_up_problem(sp.p, sp.opt, *sp.cor);
  EXPECT_NEAR(s.nlp.start.theta, 0.05, 1e-12);  // the reference's branch of 2 pi
  EXPECT_NEAR(s.start_projection.s, 60.0, 1e-9);
  const double lf = sp.p.vehicle.wheelbase + sp.p.vehicle.front_overhang();
  EXPECT_NEAR(s.front_s, 60.0 + lf * std::cos(0.05), 1e-9);
  EXPECT_EQ(s.stop_distance, 0.0);
  // 0.1 m of travel from the start's projection is behind the front bumper: moved to its band.
  EXPECT_TRUE(s.nlp.travel_limited);
  EXPECT_TRUE(s.travel.moved);
  EXPECT_NEAR(s.nlp.travel_limit_s, s.front_s + kTravelBand, 1e-9);
  EXPECT_EQ(s.nlp.n, num_states(sp.p));
  EXPECT_EQ(s.nlp.corridor_lower.size(),
            static_cast<size_t>((s.nlp.n - 1) * 2 * s.nlp.num_circles()));
  EXPECT_FALSE(s.start_outside());
  // At rest, inside, 0.25 m from the limit: the standing plan.
  EXPECT_TRUE(standing_at_travel_limit(s, sp.p));
  PlanResult r;
  set_standing_plan(s.nlp, &r);
  ASSERT_EQ(r.states.size(), static_cast<size_t>(s.nlp.n));
  EXPECT_DOUBLE_EQ(r.states.back().x, sp.p.start.x);
  EXPECT_DOUBLE_EQ(r.t.back(), (s.nlp.n - 1) * 0.1);
  // Moving, it is no standing plan.
  StraightProblem moving(0.1);
  moving.p.start.v = 1.0;
  EXPECT_FALSE(
      standing_at_travel_limit(set_up_problem(moving.p, moving.opt, *moving.cor), moving.p));
}

TEST(PlanSetup, WidthCheckFindsANarrowingWithinTheStop) {
  // The corridor narrows from 4 m to 2 m, less than the default car's circles (2 x 1.38 m), 3 m
  // ahead of the front bumper. From 10 m/s the stop takes 17.5 m, of which the check counts
  // cos(theta_diff_max) = 0.36 along the reference (6.3 m, less the front overhang): the
  // narrowing is within it; from 1 m/s (a stop of a few decimetres) it is not.
  StraightProblem sp(-1.0);
  sp.p.left = {{-50.0, 2.0}, {80.0, 2.0}, {80.0, 1.0}, {150.0, 1.0}};
  sp.p.right = {{-50.0, -2.0}, {80.0, -2.0}, {80.0, -1.0}, {150.0, -1.0}};
  CorridorOptions co;
  co.smooth = false;
  co.resample = false;
  sp.cor = prepare_corridor(sp.p.reference, sp.p.left, sp.p.right, co);
  sp.p.start.theta = 0.0;
  sp.p.start.x = 80.0 - 3.0 - (sp.p.vehicle.wheelbase + sp.p.vehicle.front_overhang());
  const Deadline never;
  sp.p.start.v = 10.0;
  ProblemSetup s = set_up_problem(sp.p, sp.opt, *sp.cor);
  WidthCheck w = check_corridor_width(s, sp.p, *sp.cor, never);
  EXPECT_EQ(w.outcome, WidthCheck::Outcome::kTooNarrow);
  EXPECT_NE(w.message.find("corridor 2 m wide at"), std::string::npos) << w.message;
  sp.p.start.v = 1.0;
  s = set_up_problem(sp.p, sp.opt, *sp.cor);
  EXPECT_EQ(check_corridor_width(s, sp.p, *sp.cor, never).outcome, WidthCheck::Outcome::kPassable);
  // A passed deadline cuts the check off.
  sp.p.start.v = 10.0;
  s = set_up_problem(sp.p, sp.opt, *sp.cor);
  Deadline passed;
  passed.at = std::chrono::steady_clock::now();
  EXPECT_EQ(check_corridor_width(s, sp.p, *sp.cor, passed).outcome, WidthCheck::Outcome::kCutOff);
}

}  // namespace
}  // namespace planner
