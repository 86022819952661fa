// Initial guesses on their own: the P-controller rollout (its dynamics, bounds, convergence and
// travel limit) and the warm-start shift, each checked against an independent integration or a
// closed form.

#include <gtest/gtest.h>

#include <cmath>

#include "planner/initial_guess.hpp"

namespace planner {
namespace {

Polyline straight_line() { return Polyline(Polyline2{{-10.0, 0.0}, {300.0, 0.0}}); }

TEST(InitialGuess, RolloutSatisfiesTheStepModelAndTheBounds) {
  const double dt = 0.1;
  const int n = 81;
  const StepModel step(dt, 2);
  const Limits lim;
  const VehicleParams veh;
  const State start{0.0, 1.5, 0.1, 0.0, 4.0, 0.0};  // 1.5 m left of the line, heading away
  const Trajectory g = p_controller_rollout(start, straight_line(), veh, lim, 10.0, n, step,
                                            ProjectionMethod::kIndex, PControllerParams{});
  ASSERT_EQ(g.states.size(), static_cast<size_t>(n));
  ASSERT_EQ(g.controls.size(), static_cast<size_t>(n - 1));
  for (int k = 0; k + 1 < n; ++k) {
    // Each state follows from the one before by an independent, finer integration.
    const State ref = integrate_step(g.states[k], g.controls[k], dt, 10);
    EXPECT_NEAR(g.states[k + 1].x, ref.x, 1e-6) << k;
    EXPECT_NEAR(g.states[k + 1].y, ref.y, 1e-6) << k;
    EXPECT_NEAR(g.states[k + 1].v, ref.v, 1e-9) << k;
    const Control& u = g.controls[k];
    EXPECT_LE(u.j, lim.j_max + 1e-9);
    EXPECT_GE(u.j, lim.j_min - 1e-9);
    EXPECT_LE(std::abs(u.dkappa), lim.dkappa_max(veh) + 1e-9);
    EXPECT_LE(std::abs(g.states[k].kappa), lim.kappa_max(veh) + 1e-9);
  }
  // It converges towards the line and the target speed.
  EXPECT_LT(std::abs(g.states.back().y), 0.3);
  EXPECT_GT(g.states.back().v, 8.0);
  EXPECT_LE(g.states.back().v, 10.0 + 1e-6);
}

TEST(InitialGuess, RolloutStopsBeforeATravelLimit) {
  const StepModel step(0.1, 2);
  const VehicleParams veh;
  const State start{0.0, 0.0, 0.0, 0.0, 8.0, 0.0};
  const double limit_s = 30.0;  // the front bumper's arc length
  const Trajectory g = p_controller_rollout(start, straight_line(), veh, Limits{}, 10.0, 101, step,
                                            ProjectionMethod::kIndex, PControllerParams{}, limit_s);
  const double front = veh.wheelbase + veh.front_overhang();
  for (const State& s : g.states) EXPECT_LE(s.x + front, limit_s + 0.5) << s.x;
  EXPECT_LT(g.states.back().v, 0.5);
}

TEST(InitialGuess, ShiftedTrajectoryIsThePreviousOneLater) {
  const double dt = 0.1;
  const int n = 61;
  const StepModel step(dt, 2);
  const GaussLegendre q = GaussLegendre::make(2);
  const State start{0.0, 0.5, 0.0, 0.0, 6.0, 0.5};
  const Trajectory prev =
      p_controller_rollout(start, straight_line(), VehicleParams{}, Limits{}, 10.0, n, step,
                           ProjectionMethod::kIndex, PControllerParams{});
  // Shifted by two steps: the states are the previous ones two steps on (the start re-anchored
  // at the previous state 2 itself changes nothing).
  const Trajectory s = shift_trajectory(prev, dt, 2 * dt, prev.states[2], n, q);
  ASSERT_EQ(s.states.size(), static_cast<size_t>(n));
  for (int k = 0; k + 2 < n; ++k) {
    EXPECT_NEAR(s.states[k].x, prev.states[k + 2].x, 1e-6) << k;
    EXPECT_NEAR(s.states[k].v, prev.states[k + 2].v, 1e-6) << k;
  }
  // Between samples, the state is the integration of the controls from the sample before.
  const State mid = trajectory_state_at(prev, dt, 0.35, q);
  const State ref = integrate_step(prev.states[3], prev.controls[3], 0.05, 10);
  EXPECT_NEAR(mid.x, ref.x, 1e-6);
  EXPECT_NEAR(mid.v, ref.v, 1e-9);
  // Beyond the end: continued with zero jerk and curvature rate, never rolling back.
  const State far = trajectory_state_at(prev, dt, 100.0, q);
  EXPECT_GE(far.v, 0.0);
  EXPECT_GE(far.x, prev.states.back().x);
}

}  // namespace
}  // namespace planner
