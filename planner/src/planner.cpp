// The planner's entry point: plan() composed of its phases (validation, corridor preparation,
// problem set-up, pre-check, initial guess, dual warm start, solve, result interpretation), each
// in its own file (plan_setup, plan_precheck, plan_guess, plan_solve, plan_result).
#include "planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "corridor_cache.hpp"
#include "plan_guess.hpp"
#include "plan_precheck.hpp"
#include "plan_result.hpp"
#include "plan_setup.hpp"
#include "plan_solve.hpp"
#include "planner/corridor.hpp"

namespace planner {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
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
  CorridorCache corridors;
  SolverSession session;  ///< the NLP and Ipopt, kept between cycles
};

Planner::Planner(SolverOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->opt = std::move(options);
}
Planner::~Planner() = default;

const SolverOptions& Planner::options() const { return impl_->opt; }

namespace {

// One plan() call's clock, wall-clock budget and result under construction.
struct PlanCall {
  explicit PlanCall(const SolverOptions& o) : opt(o) {}
  const SolverOptions& opt;
  const Clock::time_point t_start = Clock::now();
  Deadline budget;  ///< never passes until start_budget()
  PlanResult r;

  // The budget counts from the call's start; without one, it never passes.
  void start_budget() {
    if (!opt.time_budget_ms) return;
    const double ms = std::clamp(*opt.time_budget_ms, 0.0, kMaxTimeBudgetMs);
    budget.at = t_start + std::chrono::microseconds(static_cast<long long>(ms * 1000.0));
  }
  PlanResult finish(PlanStatus s, std::string msg) {
    r.status = s;
    r.message = std::move(msg);
    r.timing.total_ms = ms_since(t_start);
    return r;
  }
  // A cut-off before Ipopt starts: no trajectory, and the message says where.
  PlanResult cut_off(const char* where) {
    r.cut_off_by_time = true;
    std::ostringstream os;
    os << "time budget (" << opt.time_budget_ms.value_or(INFINITY) << " ms) reached " << where
       << ", before Ipopt";
    return finish(PlanStatus::kTimeout, os.str());
  }
  // The corridor as the planner prepared it, for the record.
  void record_corridor(const PreparedCorridor& cor, const CorridorOptions& options) {
    r.used_reference = cor.reference.points();
    r.used_left = cor.left.points();
    r.used_right = cor.right.points();
    r.used_left_margin = cor.left_margin;
    r.used_right_margin = cor.right_margin;
    r.corridor_options = options;
    r.timing.prepare_ms = ms_since(t_start);
  }
};

std::string validate(const PlanningProblem& p, const SolverOptions& opt) {
  if (std::string err = validate_problem(p); !err.empty()) return err;
  if (std::string err = validate_options(opt); !err.empty()) return "options." + err;
  return "";
}

// The checks between the set-up and the initial guess: the travel limit's note, the start band's
// record, the corridor width pre-check and standing at the travel limit. The call's result if the
// plan ends here.
std::optional<PlanResult> precheck(PlanCall& call, const ProblemSetup& setup,
                                   const PlanningProblem& p, const PreparedCorridor& cor) {
  PlanResult& r = call.r;
  if (setup.travel.moved)
    r.message = "travel limit closer than the stopping distance; stopping as soon as possible";
  if (setup.start_outside()) {
    r.start_outside_corridor = true;
    r.start_violation_m = setup.start_deficit;
  } else {
    const WidthCheck width = check_corridor_width(setup, p, cor, call.budget);
    if (width.outcome == WidthCheck::Outcome::kCutOff)
      return call.cut_off("in the corridor width check");
    if (width.outcome == WidthCheck::Outcome::kTooNarrow) {
      r.timing.guess_ms = 0.0;
      return call.finish(PlanStatus::kInfeasible, width.message);
    }
  }
  if (standing_at_travel_limit(setup, p)) {
    set_standing_plan(setup.nlp, &r);
    return call.finish(PlanStatus::kOptimal, "standing at the travel limit");
  }
  return std::nullopt;
}

// What the solve cost and did, for the record.
void record_solve(const SolveRun& run, const SolverSession& session, const TrajectoryNlp& nlp,
                  PlanResult& r) {
  const IpoptAdapter& a = session.adapter();
  r.solver_structure_kept = session.kept_structure();
  r.timing.solve_ms = run.solve_ms;
  r.timing.eval_ms = a.eval_ms;
  r.timing.projection_ms = nlp.projection_ms();
  r.iterations = a.iterations;
  r.trace = a.trace;
  r.cut_off_by_time = a.cut_off;
}

}  // namespace

PlanResult Planner::plan(const PlanningProblem& p, const WarmStart* warm, double elapsed_s) {
  Impl& I = *impl_;
  const SolverOptions& opt = I.opt;
  PlanCall call(opt);
  PlanResult& r = call.r;
  if (std::string err = validate(p, opt); !err.empty())
    return call.finish(PlanStatus::kInvalidInput, err);
  call.start_budget();
  const PreparedCorridor* prepared = nullptr;
  try {
    prepared = &I.corridors.prepare(p, corridor_options(opt, p.vehicle));
  } catch (const std::invalid_argument& e) {
    return call.finish(PlanStatus::kInvalidInput, e.what());
  }
  if (call.budget.passed()) return call.cut_off("in the corridor preparation");
  const PreparedCorridor& cor = *prepared;
  call.record_corridor(cor, I.corridors.options());

  ProblemSetup setup = set_up_problem(p, opt, cor);
  if (std::optional<PlanResult> done = precheck(call, setup, p, cor)) return std::move(*done);

  const auto t_guess = Clock::now();
  if (I.gl.nodes.size() != static_cast<size_t>(opt.quadrature_order))
    I.gl = GaussLegendre::make(opt.quadrature_order);
  const InitialGuess guess = initial_guess(setup, p, opt, cor, warm, elapsed_s, I.gl, call.budget);
  if (call.budget.passed() || static_cast<int>(guess.trajectory.states.size()) != setup.nlp.n)
    return call.cut_off("in the initial guess");
  r.guess_states = guess.trajectory.states;
  r.guess_controls = guess.trajectory.controls;
  TrajectoryNlp& nlp = I.session.bind(std::move(setup.nlp), guess.trajectory);
  const bool dual_warm = guess.warm && I.session.shift_duals(*warm, elapsed_s, opt.warm_tail_steps);
  r.warm_started = dual_warm;
  r.timing.guess_ms = ms_since(t_guess);

  const SolveRun run = I.session.solve(opt, dual_warm, call.budget.at);
  if (!run.error.empty()) return call.finish(PlanStatus::kSolverError, run.error);
  const IpoptAdapter& a = I.session.adapter();
  record_solve(run, I.session, nlp, r);
  const PlanStatus status = interpret_result(run.status, a, nlp, p, &r);
  return call.finish(status, r.message);
}

}  // namespace planner
