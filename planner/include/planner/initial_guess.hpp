#pragma once
/// @file initial_guess.hpp
/// Initial guesses for the optimizer: the paper's P-controller rollout, and the previous cycle's
/// solution shifted by the elapsed time (the primal part of a warm start).

#include <vector>

#include "planner/deadline.hpp"
#include "planner/kinematics.hpp"
#include "planner/polyline.hpp"
#include "planner/types.hpp"

namespace planner {

struct Trajectory {
  std::vector<State> states;      ///< n states, states[0] = start
  std::vector<Control> controls;  ///< n-1 controls
};

/// Lateral offsets from the reference line (positive left) to track instead of the line itself,
/// sampled every `step` metres of the reference's arc length from `s0`.
struct LateralTarget {
  double s0 = 0.0;
  double step = 1.0;
  std::vector<double> offset;
  double at(double s) const;
};

struct PControllerParams {
  double speed_gain = 0.6;    ///< a_cmd = gain * (v_target - v) [1/s]
  double preview_min = 6.0;   ///< lateral preview distance, lower bound [m]
  double preview_time = 1.2;  ///< preview = max(min, v * time) [s]
  double stop_decel = 2.0;    ///< comfortable deceleration towards a travel limit [m/s^2]
};

/// Rolls out a proportional controller with the planner's own step model, so that the guess
/// satisfies the dynamics constraints exactly: longitudinal acceleration proportional to the
/// speed error, curvature from the lateral distance to the reference line (and the heading error,
/// which damps it), both rate-limited by the jerk and curvature-rate bounds and clamped to the
/// acceleration and curvature bounds. With a travel limit (travel_limit_s on the reference's arc
/// length for the front bumper), the commanded speed is also capped so that the car can stop
/// before it. With a lateral target, the lateral distance is measured to the reference shifted by
/// the target's offset (the paper's controller tracks the reference itself). Once `deadline` has
/// passed, it returns the states so far (fewer than n).
Trajectory p_controller_rollout(const State& start, const Polyline& reference,
                                const VehicleParams& vehicle, const Limits& limits,
                                double target_speed, int n, const StepModel& step,
                                ProjectionMethod projection, const PControllerParams& params,
                                double travel_limit_s = INFINITY,
                                const LateralTarget* target = nullptr,
                                const Deadline* deadline = nullptr);

/// Bounds that the continuation of a trajectory beyond its end keeps (acceleration and
/// curvature); the defaults keep none.
struct TailBounds {
  double a_min = -INFINITY, a_max = INFINITY;
  double kappa_max = INFINITY;
};

/// State of a previous trajectory (uniform step dt) at time t, integrating its controls from the
/// state before t; beyond its end, the last state is continued with the last step's jerk and
/// curvature rate (the plan's own trend: zero controls would hold the end's curvature and carry
/// it off a bend), reduced where they would take the acceleration or curvature past `bounds`,
/// and standing still once the speed would reach zero.
State trajectory_state_at(const Trajectory& traj, double dt, double t, const GaussLegendre& q,
                          const TailBounds& bounds = {});

/// The previous solution shifted by `elapsed` seconds, re-anchored at `start` (heading brought to
/// the start's branch of 2 pi); beyond the previous end as trajectory_state_at continues it.
///
/// With tail_steps = L > 0 the shift happens L steps before the end instead: states 0..n-1-L
/// are the previous plan's at elapsed + k dt, and the last L steps repeat the previous plan's
/// last L controls at the same steps before the end (the same time to go), rolled out from
/// there with the bounds kept as trajectory_state_at keeps them. Without a terminal cost the
/// optimum's last second depends on the time to go (its "leaving arc"), not on the time since
/// the start: this keeps that arc where the new optimum has it, and puts the extension where
/// the plan is steady. L >= n - 1 (or elapsed below dt / 2) is the plain shift.
Trajectory shift_trajectory(const Trajectory& prev, double dt, double elapsed, const State& start,
                            int n, const GaussLegendre& q, const TailBounds& bounds = {},
                            int tail_steps = 0);

/// The first state of shift_trajectory's kept tail (n - 1 - tail_steps), or n - 1 when it keeps
/// none (tail_steps <= 0 or too long for n).
int kept_tail_start(int n, int tail_steps);

}  // namespace planner
