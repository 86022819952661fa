// The initial guess of one plan() call.

#include "plan_guess.hpp"

#include <algorithm>
#include <cmath>

#include "moving_obstacles.hpp"
#include "planner/nlp.hpp"

namespace planner {

bool warm_start_usable(const SolverOptions& opt, const WarmStart* warm, const PlanningProblem& p,
                       int n, double elapsed_s) {
  return opt.warm_start && warm != nullptr && warm->valid && warm->reference_id == p.reference_id &&
         warm->n == n && std::abs(warm->dt - p.dt) < 1e-12 && std::isfinite(elapsed_s) &&
         elapsed_s >= 0.0 && warm->z_lower.size() == static_cast<size_t>(kBlockSize * (n - 1));
}

namespace {

// The P-controller's rollout for s, limited to travel_s, that yielding_guess runs.
Trajectory cold_guess(const ProblemSetup& s, const PlanningProblem& p, const SolverOptions& opt,
                      const PreparedCorridor& cor, const Deadline& budget) {
  const NlpData& d = s.nlp;
  const Projection& p0 = s.start_projection;
  const StepModel step(d.dt, opt.quadrature_order);
  PControllerParams pc;
  pc.speed_gain = opt.p_gain_speed;
  pc.preview_min = opt.p_preview_min;
  pc.preview_time = opt.p_preview_time;
  LateralTarget target;
  if (opt.guess_follows_corridor) {
    const double reach = std::max(p.start.v, p.target_speed) * p.horizon + 20.0;
    target = corridor_target(cor, p0.s - 5.0, p0.s + reach,
                             d.circles.radius + std::max(cor.left_margin, cor.right_margin) + 0.3,
                             12.0, &budget);
  }
  const double travel_s = d.travel_limited ? d.travel_limit_s : INFINITY;
  return yielding_guess(d, travel_s, [&](double travel) {
    return p_controller_rollout(d.start, cor.reference, p.vehicle, p.limits, p.target_speed, d.n,
                                step, opt.projection, pc, travel,
                                opt.guess_follows_corridor ? &target : nullptr, &budget);
  });
}

}  // namespace

InitialGuess initial_guess(const ProblemSetup& s, const PlanningProblem& p,
                           const SolverOptions& opt, const PreparedCorridor& cor,
                           const WarmStart* warm, double elapsed_s, const GaussLegendre& gl,
                           const Deadline& budget) {
  const NlpData& d = s.nlp;
  InitialGuess g;
  g.warm = warm_start_usable(opt, warm, p, d.n, elapsed_s);
  if (g.warm) {
    Trajectory prev{warm->states, warm->controls};
    const TailBounds tail{p.limits.a_min, p.limits.a_max, p.limits.kappa_max(p.vehicle)};
    g.trajectory =
        shift_trajectory(prev, d.dt, elapsed_s, d.start, d.n, gl, tail, opt.warm_tail_steps);
    // A previous plan that runs into a vehicle it did not know of (or not there) is no start:
    // the cold guess yields to it.
    constexpr double kWarmConflict = 0.5;  // [m]
    if (first_obstacle_conflict(d, g.trajectory.states, kWarmConflict) >= 0) g.warm = false;
  }
  if (!g.warm) g.trajectory = cold_guess(s, p, opt, cor, budget);
  return g;
}

}  // namespace planner
