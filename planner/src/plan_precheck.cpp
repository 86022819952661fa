// The checks of one plan() call before the initial guess.

#include "plan_precheck.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace planner {

WidthCheck check_corridor_width(const ProblemSetup& s, const PlanningProblem& p,
                                const PreparedCorridor& cor, const Deadline& budget) {
  const Projection& p0 = s.start_projection;
  const double R = s.nlp.circles.radius;
  // A corridor narrower than the circles within the shortest stopping distance cannot be
  // passed: report it without solving.
  const double progress = p.limits.theta_diff_max < 0.5 * kPi
                              ? s.stop_distance * std::cos(p.limits.theta_diff_max)
                              : 0.0;
  // Up to where the front circle's centre can get (the travel limit holds the front bumper,
  // ahead of that centre): the builder stops the bumper just before a narrowing, and the corner
  // rounding there must not make the stop infeasible (issue 8, class 3).
  const double lf = p.vehicle.wheelbase + p.vehicle.front_overhang();
  const double s_hi = s.front_s + progress;
  const double s_end = std::min(s_hi, s.nlp.travel_limited ? s.nlp.travel_limit_s : s_hi) -
                       (lf - s.nlp.circles.offsets.back());
  WidthCheck out;
  for (double at = p0.s; at <= s_end; at += 0.5) {
    if (budget.passed()) {
      out.outcome = WidthCheck::Outcome::kCutOff;
      return out;
    }
    const double w = corridor_width_at(cor, at);
    if (w < 2.0 * R) {
      std::ostringstream os;
      os << "corridor " << w << " m wide at " << (at - p0.s)
         << " m ahead, narrower than the collision circles (" << 2.0 * R
         << " m), within the shortest stopping distance";
      out.outcome = WidthCheck::Outcome::kTooNarrow;
      out.message = os.str();
      return out;
    }
  }
  return out;
}

// At rest against the travel limit the only feasible plans move a few centimetres: the
// standing plan is optimal, and the nearly empty feasible set would cost the interior-point
// method dozens of iterations.
bool standing_at_travel_limit(const ProblemSetup& s, const PlanningProblem& p) {
  return s.nlp.travel_limited && !s.start_outside() && p.start.v < 0.05 &&
         std::abs(p.start.a) < 0.05 && s.nlp.travel_limit_s - s.front_s < 0.3;
}

void set_standing_plan(const NlpData& d, PlanResult* r) {
  State hold = d.start;
  hold.v = 0.0;
  hold.a = 0.0;
  r->states.assign(d.n, hold);
  r->states[0] = d.start;
  r->controls.assign(d.n - 1, Control{0.0, 0.0});
  r->t.resize(d.n);
  for (int k = 0; k < d.n; ++k) r->t[k] = k * d.dt;
  r->guess_states = r->states;
  r->guess_controls = r->controls;
}

}  // namespace planner
