#include "planner/initial_guess.hpp"

#include <algorithm>
#include <cmath>

namespace planner {

double LateralTarget::at(double s) const {
  if (offset.empty()) return 0.0;
  const double u = (s - s0) / step;
  if (u <= 0.0) return offset.front();
  const size_t k = static_cast<size_t>(u);
  if (k + 1 >= offset.size()) return offset.back();
  const double f = u - k;
  return (1.0 - f) * offset[k] + f * offset[k + 1];
}

namespace {

// The speed the controller aims for at state s (projected onto the reference at p): the target,
// lowered for the bends ahead when slow_for_bends, and capped by a stop before the travel limit
// (lf: from the rear axle to the front bumper).
double commanded_speed(const State& s, const Projection& p, const Polyline& reference,
                       const Limits& limits, double target_speed, const PControllerParams& params,
                       double travel_limit_s, double lf, bool slow_for_bends) {
  double v_cmd = target_speed;
  if (slow_for_bends) {
    // Slow down for the bends ahead (within a braking distance): |v^2 kappa| <= 80 % of the
    // limit at the sharpest point.
    const double reach = s.v * s.v / (2.0 * params.stop_decel) + 10.0;
    double kmax_ahead = 0.0;
    double h_prev = reference.heading_at(p.s);
    for (double ds = 1.0; ds <= reach; ds += 1.0) {
      const double h = reference.heading_at(p.s + ds);
      kmax_ahead = std::max(kmax_ahead, std::abs(h - h_prev));
      h_prev = h;
    }
    if (kmax_ahead > 1e-6)
      v_cmd = std::min(v_cmd, std::sqrt(0.8 * limits.centri_acc_max / kmax_ahead));
  }
  if (std::isfinite(travel_limit_s)) {
    const double remaining = std::max(0.0, travel_limit_s - p.s - lf - 0.5);
    v_cmd = std::min(v_cmd, std::sqrt(2.0 * params.stop_decel * remaining));
  }
  return v_cmd;
}

// Longitudinal: the jerk of the proportional control of the speed error, never planning a
// negative speed (then the jerk that ends the step at standstill).
double speed_jerk(const State& s, double v_cmd, double dt, const Limits& limits,
                  const PControllerParams& params) {
  double a_cmd = std::clamp(params.speed_gain * (v_cmd - s.v), limits.a_min, limits.a_max);
  double j = std::clamp((a_cmd - s.a) / dt, limits.j_min, limits.j_max);
  if (s.v + s.a * dt + 0.5 * j * dt * dt < 0.0) {
    j = std::clamp(-2.0 * (s.v + s.a * dt) / (dt * dt), limits.j_min, limits.j_max);
  }
  return j;
}

// Lateral: the curvature rate of a second-order response to the lateral offset from lat_target
// over a speed-dependent preview, kept within the centripetal limits where it can: |v^2 kappa|
// and |2 v a kappa + v^2 dkappa| bound the curvature and its rate at speed.
double steering_rate(const State& s, const Projection& p, double lat_target, double dt,
                     const Limits& limits, double kmax, double dkmax,
                     const PControllerParams& params) {
  const double preview = std::max(params.preview_min, s.v * params.preview_time);
  const double w = 1.0 / preview;
  double heading_err = s.theta - p.heading;
  heading_err = std::remainder(heading_err, 2.0 * kPi);
  const double v2 = std::max(s.v * s.v, 1e-6);
  const double k_lim = std::min(kmax, limits.centri_acc_max / v2);
  const double lat_err = p.dist - lat_target;
  const double k_cmd =
      std::clamp(p.curvature - w * w * lat_err - 2.0 * w * std::sin(heading_err), -k_lim, k_lim);
  const double cj = 2.0 * s.v * s.a * s.kappa;
  const double dk_lo = std::max(-dkmax, (-limits.centri_jerk_max - cj) / v2);
  const double dk_hi = std::min(dkmax, (limits.centri_jerk_max - cj) / v2);
  return dk_lo <= dk_hi ? std::clamp((k_cmd - s.kappa) / dt, dk_lo, dk_hi)
                        : std::clamp((k_cmd - s.kappa) / dt, -dkmax, dkmax);
}

}  // namespace

Trajectory p_controller_rollout(const State& start, const Polyline& reference,
                                const VehicleParams& vehicle, const Limits& limits,
                                double target_speed, int n, const StepModel& step,
                                ProjectionMethod projection, const PControllerParams& params,
                                double travel_limit_s, const LateralTarget* target,
                                const Deadline* deadline) {
  Trajectory out;
  out.states.reserve(n);
  out.controls.reserve(n - 1);
  out.states.push_back(start);
  const double dt = step.h();
  const double kmax = limits.kappa_max(vehicle), dkmax = limits.dkappa_max(vehicle);
  const double lf = vehicle.wheelbase + vehicle.front_overhang();
  State s = start;
  for (int k = 1; k < n; ++k) {
    if (deadline != nullptr && deadline->passed()) break;
    const Projection p = reference.project({s.x, s.y}, projection);
    const double v_cmd = commanded_speed(s, p, reference, limits, target_speed, params,
                                         travel_limit_s, lf, target != nullptr);
    const double j = speed_jerk(s, v_cmd, dt, limits, params);
    const double lat_target = target ? target->at(p.s) : 0.0;
    const double dk = steering_rate(s, p, lat_target, dt, limits, kmax, dkmax, params);
    const Control u{j, dk};
    State next = step.integrate(s, u);
    out.controls.push_back(u);
    out.states.push_back(next);
    s = next;
  }
  return out;
}

namespace {

// Controls u from state s for h seconds, reduced where they would take the acceleration or the
// curvature past b (never below holding them).
Control bounded_control(const State& s, Control u, double h, const TailBounds& b) {
  if (h <= 0.0) return {0.0, 0.0};
  u.j = std::clamp(u.j, std::min(0.0, (b.a_min - s.a) / h), std::max(0.0, (b.a_max - s.a) / h));
  u.dkappa = std::clamp(u.dkappa, std::min(0.0, (-b.kappa_max - s.kappa) / h),
                        std::max(0.0, (b.kappa_max - s.kappa) / h));
  return u;
}

// The controls that continue a trajectory beyond its end for h seconds.
Control tail_control(const Trajectory& traj, double h, const TailBounds& b) {
  if (traj.controls.empty()) return {0.0, 0.0};
  return bounded_control(traj.states.back(), traj.controls.back(), h, b);
}

}  // namespace

State trajectory_state_at(const Trajectory& traj, double dt, double t, const GaussLegendre& q,
                          const TailBounds& bounds) {
  const int n = static_cast<int>(traj.states.size());
  if (t <= 0.0) return traj.states.front();
  const double t_end = (n - 1) * dt;
  if (t >= t_end) {
    State s = traj.states.back();
    const double h = t - t_end;
    const Control u = tail_control(traj, h, bounds);
    if (s.v + s.a * h + 0.5 * u.j * h * h < 0.0) {
      // It would stop: stand still where the speed reaches zero (under the end's acceleration).
      const double ts = s.a < 0.0 ? std::min(h, -s.v / s.a) : 0.0;
      s = integrate_step(s, {0.0, 0.0}, ts, q);
      s.v = 0.0;
      s.a = 0.0;
      return s;
    }
    return integrate_step(s, u, h, q);
  }
  const int m = std::min(n - 2, static_cast<int>(std::floor(t / dt)));
  return integrate_step(traj.states[m], traj.controls[m], t - m * dt, q);
}

int kept_tail_start(int n, int tail_steps) {
  return tail_steps > 0 && tail_steps < n - 1 ? n - 1 - tail_steps : n - 1;
}

namespace {

// Rolls out states j+1..n-1 of out from its state j with prev's controls of the same steps, each
// reduced as tail_control reduces the continuation's (acceleration and curvature kept within b),
// standing still from where the speed would reach zero.
void roll_out_kept_tail(const Trajectory& prev, double dt, int j, const GaussLegendre& q,
                        const TailBounds& b, Trajectory* out) {
  const int n = static_cast<int>(out->states.size());
  for (int k = j; k + 1 < n; ++k) {
    const State& s = out->states[k];
    const Control u = bounded_control(s, prev.controls[k], dt, b);
    if (s.v + s.a * dt + 0.5 * u.j * dt * dt < 0.0) {
      const double ts = s.a < 0.0 ? std::min(dt, -s.v / s.a) : 0.0;
      State next = integrate_step(s, {0.0, 0.0}, ts, q);
      next.v = 0.0;
      next.a = 0.0;
      out->states[k + 1] = next;
      out->controls[k] = {0.0, 0.0};
      continue;
    }
    out->states[k + 1] = integrate_step(s, u, dt, q);
    out->controls[k] = u;
  }
}

}  // namespace

Trajectory shift_trajectory(const Trajectory& prev, double dt, double elapsed, const State& start,
                            int n, const GaussLegendre& q, const TailBounds& bounds,
                            int tail_steps) {
  Trajectory out;
  out.states.resize(n);
  out.controls.resize(n - 1);
  const int np = static_cast<int>(prev.states.size());
  const double at_start = trajectory_state_at(prev, dt, elapsed, q, bounds).theta;
  const double branch = 2.0 * kPi * std::round((start.theta - at_start) / (2.0 * kPi));
  out.states[0] = start;
  for (int k = 1; k < n; ++k) {
    out.states[k] = trajectory_state_at(prev, dt, elapsed + k * dt, q, bounds);
    out.states[k].theta += branch;
  }
  for (int k = 0; k + 1 < n; ++k) {
    const double tm = elapsed + (k + 0.5) * dt;
    const int m = static_cast<int>(std::floor(tm / dt));
    if (m >= 0 && m < np - 1) {
      out.controls[k] = prev.controls[m];
    } else {
      // The step between two continued states: the controls that produce the second.
      const double h = elapsed + (k + 1) * dt - (np - 1) * dt;
      const bool standing = out.states[k + 1].v == 0.0 && out.states[k + 1].a == 0.0;
      out.controls[k] = standing ? Control{0.0, 0.0} : tail_control(prev, h, bounds);
    }
  }
  const int j = kept_tail_start(n, tail_steps);
  if (j < n - 1 && elapsed >= 0.5 * dt && static_cast<int>(prev.controls.size()) == n - 1)
    roll_out_kept_tail(prev, dt, j, q, bounds, &out);
  return out;
}

}  // namespace planner
