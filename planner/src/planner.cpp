#include "planner/planner.hpp"

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "ipopt_adapter.hpp"
#include "ipopt_clock.hpp"
#include "ma27_shim.hpp"
#include "moving_obstacles.hpp"
#include "multiplier_shift.hpp"
#include "planner/corridor.hpp"
#include "planner/initial_guess.hpp"
#include "planner/nlp.hpp"
#include "planner/sparse_ldl.hpp"

namespace planner {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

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

namespace {

void pack(const Trajectory& t, std::vector<double>& x) {
  const int n = static_cast<int>(t.states.size());
  x.resize(kBlockSize * (n - 1));
  for (int i = 1; i < n; ++i) {
    double* b = x.data() + var_index(i, 0);
    const State& s = t.states[i];
    b[kX] = s.x;
    b[kY] = s.y;
    b[kTheta] = s.theta;
    b[kKappa] = s.kappa;
    b[kV] = s.v;
    b[kA] = s.a;
    b[kJ] = t.controls[i - 1].j;
    b[kDkappa] = t.controls[i - 1].dkappa;
  }
}

Trajectory unpack(const State& start, const std::vector<double>& x, int n) {
  Trajectory t;
  t.states.resize(n);
  t.controls.resize(n - 1);
  t.states[0] = start;
  for (int i = 1; i < n; ++i) {
    const double* b = x.data() + var_index(i, 0);
    t.states[i] = {b[kX], b[kY], b[kTheta], b[kKappa], b[kV], b[kA]};
    t.controls[i - 1] = {b[kJ], b[kDkappa]};
  }
  return t;
}

}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOptimal:
      return "optimal";
    case PlanStatus::kAcceptable:
      return "acceptable";
    case PlanStatus::kFeasibleCutoff:
      return "feasible_cutoff";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kInvalidInput:
      return "invalid_input";
    case PlanStatus::kSolverError:
      return "solver_error";
  }
  return "unknown";
}

bool has_trajectory(PlanStatus s) {
  return s == PlanStatus::kOptimal || s == PlanStatus::kAcceptable ||
         s == PlanStatus::kFeasibleCutoff;
}

CollisionCircles default_circles(const VehicleParams& veh) {
  return collision_circles(veh, SolverOptions{}.num_circles);
}

double corridor_min_radius(const SolverOptions& o, const VehicleParams& veh) {
  return o.smoothing_min_radius >= 0.0 ? o.smoothing_min_radius
                                       : collision_circles(veh, o.num_circles).radius + 0.5;
}

CorridorOptions corridor_options(const SolverOptions& opt, const VehicleParams& veh) {
  CorridorOptions c;
  c.smoothing.min_radius = corridor_min_radius(opt, veh);
  c.smooth = opt.smooth_corridor;
  c.resample = opt.resample_corridor;
  c.step = opt.resample_step;
  c.smoothing.max_cut = opt.smoothing_max_cut;
  c.smoothing.max_bulge = opt.smoothing_max_bulge;
  c.smoothing.step = opt.resample_step;
  c.build_index = opt.projection == ProjectionMethod::kIndex;
  return c;
}

int num_states(const PlanningProblem& p) {
  return static_cast<int>(std::lround(p.horizon / p.dt)) + 1;
}

struct Planner::Impl {
  SolverOptions opt;
  GaussLegendre gl = GaussLegendre::make(SolverOptions{}.quadrature_order);
  // Corridor cache: reused while the raw polylines and the preprocessing options are the same.
  Polyline2 raw_ref, raw_left, raw_right;
  CorridorOptions raw_copt;
  std::unique_ptr<PreparedCorridor> corridor;
  // Solver kept between cycles.
  std::unique_ptr<TrajectoryNlp> nlp;
  Ipopt::SmartPtr<IpoptAdapter> adapter;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool app_solved_once = false;
  std::vector<double> x0, zl0, zu0, lam0;

  static bool same(const Polyline2& a, const Polyline2& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
    }
    return true;
  }

  void prepare(const PlanningProblem& p) {
    const CorridorOptions c = corridor_options(opt, p.vehicle);
    const bool same_opts = c.smooth == raw_copt.smooth && c.resample == raw_copt.resample &&
                           c.step == raw_copt.step &&
                           c.smoothing.min_radius == raw_copt.smoothing.min_radius &&
                           c.smoothing.max_cut == raw_copt.smoothing.max_cut &&
                           c.smoothing.max_bulge == raw_copt.smoothing.max_bulge &&
                           c.build_index == raw_copt.build_index;
    if (corridor && same_opts && same(p.reference, raw_ref) && same(p.left, raw_left) &&
        same(p.right, raw_right)) {
      return;
    }
    corridor.reset();
    auto prepared = prepare_corridor(p.reference, p.left, p.right, c);
    check_corridor_orientation(*prepared, p.left, p.right);
    corridor = std::move(prepared);
    raw_ref = p.reference;
    raw_left = p.left;
    raw_right = p.right;
    raw_copt = c;
  }

  void make_app() {
    app = new Ipopt::IpoptApplication(opt.print_level > 0);
    auto o = app->Options();
    o->SetIntegerValue("print_level", opt.print_level);
    o->SetStringValue("sb", "yes");
    o->SetStringValue("print_user_options", "no");
    if (opt.linear_solver == "ldl") {
      std::string err;
      if (!ldl_install_as_ma27(&err)) throw std::runtime_error(err);
      o->SetStringValue("linear_solver", "ma27");
      o->SetStringValue("linear_system_scaling", "none");
      // Our LDL^T refines its own solves against the unregularized matrix until Ipopt's
      // residual test passes by far; Ipopt's obligatory extra step (a residual through its
      // compound KKT matrix and another solve) then changes nothing. Ipopt still checks the
      // residual of every solve and refines when it is too large.
      o->SetIntegerValue("min_refinement_steps", 0);
    } else {
      if (opt.linear_solver == "ma27") ldl_uninstall_ma27();
      o->SetStringValue("linear_solver", opt.linear_solver);
    }
    o->SetStringValue("hessian_approximation", opt.exact_hessian ? "exact" : "limited-memory");
    o->SetNumericValue("tol", opt.tol);
    o->SetNumericValue("constr_viol_tol", opt.constr_viol_tol);
    o->SetNumericValue("acceptable_tol", 1e-4);
    o->SetNumericValue("acceptable_constr_viol_tol", opt.constr_viol_tol);
    o->SetIntegerValue("acceptable_iter", 5);
    o->SetStringValue("mu_strategy", opt.mu_strategy);
    // A cold start from the P-controller's rollout is often close to the optimum: keep it
    // close (Ipopt's default pushes it 1e-2 into the bounds). Measured over the built-in
    // problems: 89 instead of 141 iterations.
    o->SetNumericValue("bound_push", opt.cold_bound_push);
    o->SetNumericValue("bound_frac", opt.cold_bound_push);
    if (opt.linear_solver == "mumps")
      o->SetIntegerValue("mumps_mem_percent", opt.mumps_mem_percent);
    for (const auto& [key, value] : opt.ipopt_options) {
      char* end = nullptr;
      const long iv = std::strtol(value.c_str(), &end, 10);
      if (end != value.c_str() && *end == '\0' && o->SetIntegerValue(key, static_cast<int>(iv)))
        continue;
      const double dv = std::strtod(value.c_str(), &end);
      if (end != value.c_str() && *end == '\0' && o->SetNumericValue(key, dv)) continue;
      o->SetStringValue(key, value);
    }
    app->Initialize("");
    app_solved_once = false;
  }
};

Planner::Planner(SolverOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->opt = std::move(options);
}
Planner::~Planner() = default;

const SolverOptions& Planner::options() const { return impl_->opt; }

void Planner::set_options(const SolverOptions& options) {
  impl_->opt = options;
  impl_->app = nullptr;
  impl_->corridor.reset();
}

PlanResult Planner::plan(const PlanningProblem& p, const WarmStart* warm, double elapsed_s) {
  const auto t_start = Clock::now();
  Impl& I = *impl_;
  const SolverOptions& opt = I.opt;
  const auto deadline = t_start + std::chrono::microseconds(static_cast<long long>(
                                      (std::isfinite(opt.time_budget_ms)
                                           ? std::clamp(opt.time_budget_ms, 0.0, kMaxTimeBudgetMs)
                                           : 0.0) *
                                      1000.0));
  PlanResult r;
  auto finish = [&](PlanStatus s, std::string msg) {
    r.status = s;
    r.message = std::move(msg);
    r.timing.total_ms = ms_since(t_start);
    return r;
  };
  Deadline budget;
  // A cut-off before Ipopt starts: no trajectory, and the message says where.
  auto cut_off = [&](const char* where) {
    r.cut_off_by_time = true;
    std::ostringstream os;
    os << "time budget (" << opt.time_budget_ms << " ms) reached " << where << ", before Ipopt";
    return finish(PlanStatus::kTimeout, os.str());
  };

  if (std::string err = validate_problem(p); !err.empty()) {
    return finish(PlanStatus::kInvalidInput, err);
  }
  if (std::string err = validate_options(opt); !err.empty()) {
    return finish(PlanStatus::kInvalidInput, "options." + err);
  }
  budget.at = deadline;
  try {
    I.prepare(p);
  } catch (const std::invalid_argument& e) {
    return finish(PlanStatus::kInvalidInput, e.what());
  }
  if (budget.passed()) return cut_off("in the corridor preparation");
  const PreparedCorridor& cor = *I.corridor;
  r.used_reference = cor.reference.points();
  r.used_left = cor.left.points();
  r.used_right = cor.right.points();
  r.used_left_margin = cor.left_margin;
  r.used_right_margin = cor.right_margin;
  r.corridor_options = I.raw_copt;
  r.timing.prepare_ms = ms_since(t_start);

  const int n = num_states(p);
  const double dt = p.dt;
  NlpData d;
  d.n = n;
  d.dt = dt;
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
  d.start = p.start;
  d.start.theta = p0.heading + std::remainder(p.start.theta - p0.heading, 2.0 * kPi);

  // Travel limit on the front bumper's arc length. If the start is already past it, the car
  // can only stop as soon as it can: move the limit to where that is possible.
  const double lf = p.vehicle.wheelbase + p.vehicle.front_overhang();
  double t_stop = 0.0;
  const double d_stop = min_stopping_distance(p.start.v, p.start.a, p.limits, &t_stop);
  if (std::isfinite(p.max_travel) && p.max_travel >= 0.0) {
    d.travel_limited = true;
    d.travel_limit_s = p0.s + p.max_travel;
    const double front_now = p0.s + lf * std::cos(d.start.theta - p0.heading);
    // A limit the hardest stop only just reaches leaves the interior-point method an almost
    // empty feasible set (and the step model's 0.1 s grid loses a few cm against the continuous
    // stop): within kTravelBand of it, the limit is moved to the band's edge, like the start
    // band of the corridor below.
    constexpr double kTravelBand = 0.25;  // [m]
    const double earliest = front_now + d_stop + kTravelBand;
    if (earliest > d.travel_limit_s) {
      r.message = "travel limit closer than the stopping distance; stopping as soon as possible";
      d.travel_limit_s = earliest;
    }
    // The end of the horizon must be able to stop before the limit at a moderate deceleration.
    // Where the hardest stop ends within the horizon, that stop (at rest at its end) satisfies
    // this too, so the term never makes a feasible problem infeasible.
    constexpr double kTerminalDecel = 2.0;  // [m/s^2]
    if (t_stop < p.horizon - 0.5) d.travel_stop_coef = 0.5 / kTerminalDecel;
  }

  // Collision circles of the start: relax their bounds near the start when outside.
  const int nc = d.num_circles();
  const double R = d.circles.radius;
  // How far each circle of a state is short of its clearance from each boundary (< 0: inside).
  auto deficits = [&](const State& st) {
    std::vector<double> out(2 * nc, 0.0);
    const double c = std::cos(st.theta), s = std::sin(st.theta);
    for (int k = 0; k < nc; ++k) {
      const Point2 centre{st.x + d.circles.offsets[k] * c, st.y + d.circles.offsets[k] * s};
      out[2 * k] = R + cor.left_margin + cor.left.project(centre, opt.projection).dist;
      out[2 * k + 1] = R + cor.right_margin - cor.right.project(centre, opt.projection).dist;
    }
    return out;
  };
  const std::vector<double> deficit = deficits(d.start);
  const double worst = *std::max_element(deficit.begin(), deficit.end());
  // Where the circles will be after the first step whatever the controls (within one step the
  // curvature and acceleration barely change): a start heading at a boundary can be inside now
  // and unavoidably too close after 0.1 s.
  const std::vector<double> deficit1 =
      deficits(integrate_step(d.start, Control{0.0, 0.0}, dt, opt.quadrature_order));
  // The smoothing's margins widen the clearance from each boundary.
  const double side_lower[2] = {R + cor.left_margin, R + cor.right_margin};
  d.corridor_lower.resize((n - 1) * 2 * nc);
  for (size_t q = 0; q < d.corridor_lower.size(); ++q) d.corridor_lower[q] = side_lower[q % 2];
  // A start within kStartBand of a circle's bound (inside), now or after the first step, is
  // treated like one just outside: a car heading towards the boundary cannot turn away within the
  // first step (its curvature changes only at the curvature rate), and the strict bound would
  // make the problem infeasible by fractions of a millimetre.
  constexpr double kStartBand = 0.02;  // [m]
  if (worst > 1e-9) {
    r.start_outside_corridor = true;
    r.start_violation_m = worst;
  }
  const double worst1 = *std::max_element(deficit1.begin(), deficit1.end());
  if (worst > -kStartBand || worst1 > -kStartBand) {
    // The allowed deficit fades out along a smootherstep (zero slope and curvature at the
    // start): a car cannot move sideways at once, its lateral motion starts with the jerk.
    for (int q = 0; q < 2 * nc; ++q) {
      const double def = std::max(deficit[q], deficit1[q]) + kStartBand;
      if (def <= 0.0) continue;
      const double t_rec = std::clamp(def / opt.recovery_rate + 1.5, 2.0, 0.8 * p.horizon);
      for (int i = 1; i < n; ++i) {
        const double u = std::min(1.0, i * dt / t_rec);
        const double fade = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
        d.corridor_lower[(i - 1) * 2 * nc + q] = side_lower[q % 2] - def * (1.0 - fade);
      }
    }
  }
  set_obstacle_bounds(p, opt.quadrature_order, opt.recovery_rate, &d);
  if (worst <= 1e-9) {
    // A corridor narrower than the circles within the shortest stopping distance cannot be
    // passed: report it without solving.
    const double progress =
        p.limits.theta_diff_max < 0.5 * kPi ? d_stop * std::cos(p.limits.theta_diff_max) : 0.0;
    // Up to where the front circle's centre can get (the travel limit holds the front bumper,
    // ahead of that centre): the builder stops the bumper just before a narrowing, and the
    // corner rounding there must not make the stop infeasible (issue 8, class 3).
    const double s_hi = p0.s + lf * std::cos(d.start.theta - p0.heading) + progress;
    const double s_end = std::min(s_hi, d.travel_limited ? d.travel_limit_s : s_hi) -
                         (lf - d.circles.offsets.back());
    for (double s = p0.s; s <= s_end; s += 0.5) {
      if (budget.passed()) return cut_off("in the corridor width check");
      const double w = corridor_width_at(cor, s);
      if (w < 2.0 * R) {
        std::ostringstream os;
        os << "corridor " << w << " m wide at " << (s - p0.s)
           << " m ahead, narrower than the collision circles (" << 2.0 * R
           << " m), within the shortest stopping distance";
        r.timing.guess_ms = 0.0;
        return finish(PlanStatus::kInfeasible, os.str());
      }
    }
  }

  // At rest against the travel limit the only feasible plans move a few centimetres: the
  // standing plan is optimal, and the nearly empty feasible set would cost the interior-point
  // method dozens of iterations. Return it directly.
  if (d.travel_limited && !r.start_outside_corridor && p.start.v < 0.05 &&
      std::abs(p.start.a) < 0.05) {
    const double front_s = p0.s + lf * std::cos(d.start.theta - p0.heading);
    if (d.travel_limit_s - front_s < 0.3) {
      State hold = d.start;
      hold.v = 0.0;
      hold.a = 0.0;
      r.states.assign(n, hold);
      r.states[0] = d.start;
      r.controls.assign(n - 1, Control{0.0, 0.0});
      r.t.resize(n);
      for (int k = 0; k < n; ++k) r.t[k] = k * dt;
      r.guess_states = r.states;
      r.guess_controls = r.controls;
      return finish(PlanStatus::kOptimal, "standing at the travel limit");
    }
  }

  // Initial guess: the previous solution shifted, or the P-controller.
  const auto t_guess = Clock::now();
  if (I.gl.nodes.size() != static_cast<size_t>(opt.quadrature_order)) {
    I.gl = GaussLegendre::make(opt.quadrature_order);
  }
  bool use_warm = opt.warm_start && warm != nullptr && warm->valid &&
                  warm->reference_id == p.reference_id && warm->n == n &&
                  std::abs(warm->dt - dt) < 1e-12 && std::isfinite(elapsed_s) && elapsed_s >= 0.0 &&
                  warm->z_lower.size() == static_cast<size_t>(kBlockSize * (n - 1));
  Trajectory guess;
  const StepModel step(dt, opt.quadrature_order);
  PControllerParams pc;
  pc.speed_gain = opt.p_gain_speed;
  pc.preview_min = opt.p_preview_min;
  pc.preview_time = opt.p_preview_time;
  const double travel_s = d.travel_limited ? d.travel_limit_s : INFINITY;
  if (use_warm) {
    Trajectory prev{warm->states, warm->controls};
    const TailBounds tail{p.limits.a_min, p.limits.a_max, p.limits.kappa_max(p.vehicle)};
    guess = shift_trajectory(prev, dt, elapsed_s, d.start, n, I.gl, tail);
    // A previous plan that runs into a vehicle it did not know of (or not there) is no start:
    // the cold guess below yields to it.
    constexpr double kWarmConflict = 0.5;  // [m]
    if (first_obstacle_conflict(d, guess.states, kWarmConflict) >= 0) use_warm = false;
  }
  if (!use_warm) {
    LateralTarget target;
    if (opt.guess_follows_corridor) {
      const double reach = std::max(p.start.v, p.target_speed) * p.horizon + 20.0;
      target =
          corridor_target(cor, p0.s - 5.0, p0.s + reach,
                          R + std::max(cor.left_margin, cor.right_margin) + 0.3, 12.0, &budget);
    }
    guess = yielding_guess(d, travel_s, [&](double travel) {
      return p_controller_rollout(d.start, cor.reference, p.vehicle, p.limits, p.target_speed, n,
                                  step, opt.projection, pc, travel,
                                  opt.guess_follows_corridor ? &target : nullptr, &budget);
    });
  }
  if (budget.passed() || static_cast<int>(guess.states.size()) != n)
    return cut_off("in the initial guess");
  r.guess_states = guess.states;
  r.guess_controls = guess.controls;
  pack(guess, I.x0);

  // The NLP keeps its sparsity between cycles of the same size.
  const bool same_structure =
      I.nlp && I.nlp->data().n == n && I.nlp->data().num_circles() == nc &&
      I.nlp->data().num_obstacles() == static_cast<int>(p.moving_obstacles.size());
  if (same_structure) {
    I.nlp->reset_data(std::move(d));
  } else {
    I.nlp = std::make_unique<TrajectoryNlp>(std::move(d));
    I.app = nullptr;
  }
  TrajectoryNlp& nlp = *I.nlp;
  const int nv = nlp.num_vars(), m = nlp.num_constraints();

  const bool dual_warm =
      use_warm && shift_multipliers(nlp, *warm, elapsed_s, &I.zl0, &I.zu0, &I.lam0);
  r.warm_started = dual_warm;
  r.timing.guess_ms = ms_since(t_guess);

  // Solve.
  if (!opt.reuse_solver) I.app = nullptr;
  if (!Ipopt::IsValid(I.app)) {
    if (std::string err = linear_solver_unavailable(opt.linear_solver); !err.empty())
      return finish(PlanStatus::kSolverError, err);
    try {
      I.make_app();
    } catch (const std::exception& e) {
      I.app = nullptr;
      return finish(PlanStatus::kSolverError, e.what());
    }
    I.adapter = new IpoptAdapter();
  }
  auto o = I.app->Options();
  o->SetIntegerValue("max_iter", opt.max_iterations);
  if (dual_warm) {
    o->SetStringValue("warm_start_init_point", "yes");
    o->SetNumericValue("mu_init", opt.warm_mu_init);
    o->SetNumericValue("warm_start_bound_push", opt.warm_bound_push);
    o->SetNumericValue("warm_start_bound_frac", opt.warm_bound_push);
    o->SetNumericValue("warm_start_slack_bound_push", opt.warm_slack_push);
    o->SetNumericValue("warm_start_slack_bound_frac", opt.warm_slack_push);
    o->SetNumericValue("warm_start_mult_bound_push", opt.warm_mult_push);
  } else {
    o->SetStringValue("warm_start_init_point", "no");
    o->SetNumericValue("mu_init", 0.1);
  }
  I.adapter->prepare(&nlp, &I.x0, dual_warm ? &I.zl0 : nullptr, dual_warm ? &I.zu0 : nullptr,
                     dual_warm ? &I.lam0 : nullptr, deadline, opt.constr_viol_tol);
  {
    const int m_eq = nlp.constraint_sets().front()->rows(nlp.data());  // dynamics
    ldl_set_kkt_layout(nv, m_eq, m - m_eq);
  }
  ipopt_clock::fast.store(opt.fast_ipopt_clock, std::memory_order_relaxed);
  const auto t_solve = Clock::now();
  Ipopt::ApplicationReturnStatus app_status;
  try {
    app_status =
        I.app_solved_once ? I.app->ReOptimizeTNLP(I.adapter) : I.app->OptimizeTNLP(I.adapter);
    I.app_solved_once = true;
  } catch (const std::exception& e) {
    I.app = nullptr;
    return finish(PlanStatus::kSolverError, std::string("Ipopt threw: ") + e.what());
  } catch (...) {
    I.app = nullptr;
    return finish(PlanStatus::kSolverError, "Ipopt threw an exception");
  }
  r.timing.solve_ms = ms_since(t_solve);
  IpoptAdapter& A = *I.adapter;
  r.timing.eval_ms = A.eval_ms;
  r.timing.projection_ms = nlp.projection_ms();
  r.iterations = A.iterations;
  r.cut_off_by_time = A.cut_off;

  // Pick the trajectory to return.
  const std::vector<double>* xs = nullptr;
  PlanStatus st = PlanStatus::kSolverError;
  std::string why;
  switch (app_status) {
    case Ipopt::Solve_Succeeded:
      st = PlanStatus::kOptimal;
      xs = &A.x;
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      st = PlanStatus::kAcceptable;
      xs = &A.x;
      break;
    case Ipopt::User_Requested_Stop:
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      why = app_status == Ipopt::User_Requested_Stop ? "time budget reached"
                                                     : "iteration or CPU limit reached";
      st = A.have_best ? PlanStatus::kFeasibleCutoff : PlanStatus::kTimeout;
      xs = A.have_best ? &A.best_x : nullptr;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      st = PlanStatus::kInfeasible;
      why = "Ipopt: converged to a point of local infeasibility";
      break;
    case Ipopt::Restoration_Failed:
      st = A.have_best ? PlanStatus::kFeasibleCutoff : PlanStatus::kInfeasible;
      xs = A.have_best ? &A.best_x : nullptr;
      why = "Ipopt: restoration phase failed";
      break;
    default:
      st = A.have_best ? PlanStatus::kFeasibleCutoff : PlanStatus::kSolverError;
      xs = A.have_best ? &A.best_x : nullptr;
      why = "Ipopt return status " + std::to_string(static_cast<int>(app_status));
      break;
  }
  if (xs != nullptr && static_cast<int>(xs->size()) == nv) {
    nlp.set_x(xs->data());
    r.max_violation = nlp.max_violation();
    r.objective = nlp.objective();
    if (!std::isfinite(r.max_violation) || !std::isfinite(r.objective)) {
      st = PlanStatus::kSolverError;
      why = "non-finite values in the solution";
      xs = nullptr;
    }
  } else {
    xs = nullptr;
    if (has_trajectory(st)) st = PlanStatus::kSolverError;
  }
  if (xs == nullptr && A.finalized && static_cast<int>(A.x.size()) == nv) {
    // Where the last iterate fails: the worst violated constraints, for the message.
    nlp.set_x(A.x.data());
    r.last_iterate = unpack(nlp.data().start, A.x, n).states;
    std::ostringstream os;
    os << "last iterate violates";
    bool any = false;
    for (const auto& v : nlp.worst_violations(2)) {
      os << (any ? ";" : "") << " " << v.what << " by " << v.amount;
      any = true;
    }
    if (any) why = why.empty() ? os.str() : why + "; " + os.str();
  }
  if (xs != nullptr) {
    Trajectory sol = unpack(nlp.data().start, *xs, n);
    r.states = sol.states;
    r.controls = sol.controls;
    r.t.resize(n);
    for (int k = 0; k < n; ++k) r.t[k] = k * dt;
    if (A.finalized && A.z_l.size() == static_cast<size_t>(nv)) {
      WarmStart& w = r.warm_start;
      w.valid = true;
      w.reference_id = p.reference_id;
      w.n = n;
      w.dt = dt;
      w.states = std::move(sol.states);
      w.controls = std::move(sol.controls);
      w.z_lower = A.z_l;
      w.z_upper = A.z_u;
      w.lambda = A.lambda;
      for (const MovingObstacle& o : p.moving_obstacles) w.obstacle_ids.push_back(o.id);
    }
  }
  std::string msg = r.message;
  if (!why.empty()) msg = msg.empty() ? why : why + "; " + msg;
  if (r.start_outside_corridor) {
    std::ostringstream os;
    os << "start outside the corridor by " << r.start_violation_m
       << " m: clearance relaxed near the start";
    msg = msg.empty() ? os.str() : msg + "; " + os.str();
  }
  return finish(st, msg);
}

}  // namespace planner
