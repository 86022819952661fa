// Problem set-up of one plan() call: NlpData, the travel limit and the start band.

#include "plan_setup.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "moving_obstacles.hpp"
#include "planner/kinematics.hpp"
#include "planner/planner.hpp"

namespace planner {

// Shortest distance to come to rest from (v, a) within the jerk and deceleration bounds [m].
// At rest the acceleration must be back at zero (v >= 0 at every state, and the jerk bound
// keeps a braking car from dropping its deceleration at once), so the hardest stop ramps the
// deceleration up at j_min to a_min and releases it at j_max to reach a = 0 when v = 0: braking
// at a_min until v = 0 alone is 0.17 m shorter from 4 m/s^2 and not feasible (issue 8: a travel
// limit moved to that distance left the NLP infeasible, and the solver ran out of iterations).
double min_stopping_distance(double v, double a, const Limits& l, double* time) {
  const double h = 0.001;
  double d = 0.0;
  int k = 0;
  for (; k < 100000 && v > 1e-9; ++k) {
    // Releasing from a < 0 at j_max sheds a^2 / (2 j_max) of speed.
    const bool release = a < 0.0 && v <= a * a / (2.0 * l.j_max);
    const double an = release ? std::min(0.0, a + l.j_max * h) : std::max(l.a_min, a + l.j_min * h);
    const double vn = std::max(0.0, v + 0.5 * (a + an) * h);
    d += 0.5 * (v + vn) * h;
    v = vn;
    a = an;
  }
  if (time != nullptr) *time = k * h;
  return d;
}

TravelLimitSetup travel_limit_setup(double max_travel, double start_s, double front_s,
                                    double d_stop, double t_stop, double horizon) {
  TravelLimitSetup t;
  if (!(std::isfinite(max_travel) && max_travel >= 0.0)) return t;
  t.limited = true;
  t.limit_s = start_s + max_travel;
  // A limit the hardest stop only just reaches leaves the interior-point method an almost
  // empty feasible set (and the step model's 0.1 s grid loses a few cm against the continuous
  // stop): within kTravelBand of it, the limit is moved to the band's edge, like the start
  // band of the corridor.
  const double earliest = front_s + d_stop + kTravelBand;
  if (earliest > t.limit_s) {
    t.moved = true;
    t.limit_s = earliest;
  }
  // The end of the horizon must be able to stop before the limit at a moderate deceleration.
  // Where the hardest stop ends within the horizon, that stop (at rest at its end) satisfies
  // this too, so the term never makes a feasible problem infeasible.
  if (t_stop < horizon - 0.5) t.stop_coef = 0.5 / kTerminalDecel;
  return t;
}

namespace {

// How far each circle of a state is short of its clearance from each boundary (< 0: inside),
// (circle, side) with the left side first.
std::vector<double> deficits(const NlpData& d, const State& st, double left_margin,
                             double right_margin) {
  const int nc = d.num_circles();
  const double R = d.circles.radius;
  std::vector<double> out(2 * nc, 0.0);
  const double c = std::cos(st.theta), s = std::sin(st.theta);
  for (int k = 0; k < nc; ++k) {
    const Point2 centre{st.x + d.circles.offsets[k] * c, st.y + d.circles.offsets[k] * s};
    out[2 * k] = R + left_margin + d.left->project(centre, d.projection).dist;
    out[2 * k + 1] = R + right_margin - d.right->project(centre, d.projection).dist;
  }
  return out;
}

}  // namespace

StartBand start_band(const NlpData& d, double left_margin, double right_margin,
                     double recovery_rate, double horizon) {
  const int n = d.n, nc = d.num_circles();
  const double R = d.circles.radius;
  StartBand b;
  const std::vector<double> deficit = deficits(d, d.start, left_margin, right_margin);
  b.worst = *std::max_element(deficit.begin(), deficit.end());
  // Where the circles will be after the first step whatever the controls (within one step the
  // curvature and acceleration barely change): a start heading at a boundary can be inside now
  // and unavoidably too close after 0.1 s.
  const std::vector<double> deficit1 =
      deficits(d, integrate_step(d.start, Control{0.0, 0.0}, d.dt, d.quadrature_order), left_margin,
               right_margin);
  // The smoothing's margins widen the clearance from each boundary.
  const double side_lower[2] = {R + left_margin, R + right_margin};
  b.corridor_lower.resize((n - 1) * 2 * nc);
  for (size_t q = 0; q < b.corridor_lower.size(); ++q) b.corridor_lower[q] = side_lower[q % 2];
  // A start within kStartBand of a circle's bound (inside), now or after the first step, is
  // treated like one just outside: a car heading towards the boundary cannot turn away within the
  // first step (its curvature changes only at the curvature rate), and the strict bound would
  // make the problem infeasible by fractions of a millimetre.
  const double worst1 = *std::max_element(deficit1.begin(), deficit1.end());
  if (!(b.worst > -kStartBand || worst1 > -kStartBand)) return b;
  // The allowed deficit fades out along a smootherstep (zero slope and curvature at the
  // start): a car cannot move sideways at once, its lateral motion starts with the jerk.
  for (int q = 0; q < 2 * nc; ++q) {
    const double def = std::max(deficit[q], deficit1[q]) + kStartBand;
    if (def <= 0.0) continue;
    const double t_rec = std::clamp(def / recovery_rate + 1.5, 2.0, 0.8 * horizon);
    for (int i = 1; i < n; ++i) {
      const double u = std::min(1.0, i * d.dt / t_rec);
      const double fade = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
      b.corridor_lower[(i - 1) * 2 * nc + q] = side_lower[q % 2] - def * (1.0 - fade);
    }
  }
  return b;
}

ProblemSetup set_up_problem(const PlanningProblem& p, const SolverOptions& opt,
                            const PreparedCorridor& cor) {
  ProblemSetup s;
  NlpData& d = s.nlp;
  d.n = num_states(p);
  d.dt = p.dt;
  d.vehicle = p.vehicle;
  d.circles = collision_circles(p.vehicle, opt.num_circles);
  d.limits = p.limits;
  d.weights = p.weights;
  d.target_speed = p.target_speed;
  d.reference = &cor.reference;
  d.left = &cor.left;
  d.right = &cor.right;
  d.projection = opt.projection;
  d.quadrature_order = opt.quadrature_order;
  d.smooth_huber = opt.smooth_huber;

  // The start's heading on the reference line's branch of 2 pi (headings are unwrapped).
  const Projection p0 = cor.reference.project({p.start.x, p.start.y}, opt.projection);
  s.start_projection = p0;
  d.start = p.start;
  d.start.theta = p0.heading + std::remainder(p.start.theta - p0.heading, 2.0 * kPi);

  // Travel limit on the front bumper's arc length. If the start is already past it, the car
  // can only stop as soon as it can: the limit moves to where that is possible.
  const double lf = p.vehicle.wheelbase + p.vehicle.front_overhang();
  s.front_s = p0.s + lf * std::cos(d.start.theta - p0.heading);
  double t_stop = 0.0;
  s.stop_distance = min_stopping_distance(p.start.v, p.start.a, p.limits, &t_stop);
  s.travel = travel_limit_setup(p.max_travel, p0.s, s.front_s, s.stop_distance, t_stop, p.horizon);
  d.travel_limited = s.travel.limited;
  if (s.travel.limited) d.travel_limit_s = s.travel.limit_s;
  d.travel_stop_coef = s.travel.stop_coef;

  // Collision circles of the start: relax their bounds near the start when outside.
  StartBand band = start_band(d, cor.left_margin, cor.right_margin, opt.recovery_rate, p.horizon);
  s.start_deficit = band.worst;
  d.corridor_lower = std::move(band.corridor_lower);
  set_obstacle_bounds(p, opt.quadrature_order, opt.recovery_rate, &d);
  return s;
}

}  // namespace planner
