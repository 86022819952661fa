// The solve of one plan() call: Ipopt's application, its options and the run.

#include "plan_solve.hpp"

#include <IpIpoptNLP.hpp>
#include <cstdlib>
#include <stdexcept>

#include "ipopt_clock.hpp"
#include "ipopt_structure.hpp"
#include "ma27_shim.hpp"
#include "multiplier_shift.hpp"
#include "planner/planner.hpp"

namespace planner {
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

// Ipopt's options that stay for the application's life.
void set_app_options(const SolverOptions& opt, Ipopt::OptionsList& o) {
  o.SetIntegerValue("print_level", opt.print_level);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("print_user_options", "no");
  // SolverSession keeps the main algorithm's structures between solves where it can; the
  // restoration phase builds a new NLP each time it starts and must not be told it kept one
  // (3.11.9 restores fine either way, test RestorationPhaseStartsOnAKeptStructure; this keeps
  // its linear solver from refusing a structure it never had under other versions).
  o.SetStringValue("resto.warm_start_same_structure", "no");
  if (opt.linear_solver == "ldl") {
    std::string err;
    if (!ldl_install_as_ma27(&err)) throw std::runtime_error(err);
    o.SetStringValue("linear_solver", "ma27");
    o.SetStringValue("linear_system_scaling", "none");
    // Our LDL^T refines its own solves against the unregularized matrix until Ipopt's
    // residual test passes by far; Ipopt's obligatory extra step (a residual through its
    // compound KKT matrix and another solve) then changes nothing. Ipopt still checks the
    // residual of every solve and refines when it is too large.
    o.SetIntegerValue("min_refinement_steps", 0);
  } else {
    if (opt.linear_solver == "ma27") ldl_uninstall_ma27();
    o.SetStringValue("linear_solver", opt.linear_solver);
  }
  o.SetStringValue("hessian_approximation", opt.exact_hessian ? "exact" : "limited-memory");
  o.SetNumericValue("tol", opt.tol);
  o.SetNumericValue("constr_viol_tol", opt.constr_viol_tol);
  o.SetNumericValue("acceptable_tol", 1e-4);
  o.SetNumericValue("acceptable_constr_viol_tol", opt.constr_viol_tol);
  o.SetIntegerValue("acceptable_iter", 5);
  o.SetStringValue("mu_strategy", opt.mu_strategy);
  o.SetStringValue("nlp_scaling_method", opt.nlp_scaling);
  // A cold start from the P-controller's rollout is often close to the optimum: keep it
  // close (Ipopt's default pushes it 1e-2 into the bounds). Measured over the built-in
  // problems: 89 instead of 141 iterations.
  o.SetNumericValue("bound_push", opt.cold_bound_push);
  o.SetNumericValue("bound_frac", opt.cold_bound_push);
  if (opt.linear_solver == "mumps") o.SetIntegerValue("mumps_mem_percent", opt.mumps_mem_percent);
  for (const auto& [key, value] : opt.ipopt_options) {
    char* end = nullptr;
    const long iv = std::strtol(value.c_str(), &end, 10);
    if (end != value.c_str() && *end == '\0' && o.SetIntegerValue(key, static_cast<int>(iv)))
      continue;
    const double dv = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && *end == '\0' && o.SetNumericValue(key, dv)) continue;
    o.SetStringValue(key, value);
  }
}

}  // namespace

TrajectoryNlp& SolverSession::bind(NlpData d, const Trajectory& guess) {
  pack(guess, x0_);
  // The NLP keeps its sparsity between cycles of the same size.
  const bool same_structure = nlp_ && nlp_->data().n == d.n &&
                              nlp_->data().num_circles() == d.num_circles() &&
                              nlp_->data().num_obstacles() == d.num_obstacles();
  if (same_structure) {
    nlp_->reset_data(std::move(d));
  } else {
    nlp_ = std::make_unique<TrajectoryNlp>(std::move(d));
    app_ = nullptr;
  }
  return *nlp_;
}

bool SolverSession::shift_duals(const WarmStart& warm, double elapsed_s, int tail_steps) {
  return shift_multipliers(*nlp_, warm, elapsed_s, tail_steps, &zl0_, &zu0_, &lam0_);
}

std::string SolverSession::make_app(const SolverOptions& opt) {
  if (std::string err = linear_solver_unavailable(opt.linear_solver); !err.empty()) return err;
  try {
    app_ = new Ipopt::IpoptApplication(opt.print_level > 0);
    set_app_options(opt, *app_->Options());
    app_->Initialize("");
  } catch (const std::exception& e) {
    app_ = nullptr;
    return e.what();
  }
  app_solved_once_ = false;
  built_scaling_identity_ = false;
  adapter_ = new IpoptAdapter();
  return "";
}

namespace {

// The bound pattern of nlp as Ipopt reads it with the application's options.
void ipopt_bound_pattern(const Ipopt::OptionsList& o, const TrajectoryNlp& nlp,
                         std::vector<unsigned char>* out) {
  double lower_inf = 0.0, upper_inf = 0.0;
  o.GetNumericValue("nlp_lower_bound_inf", lower_inf, "");
  o.GetNumericValue("nlp_upper_bound_inf", upper_inf, "");
  bound_pattern(nlp, lower_inf, upper_inf, out);
}

// Whether the NLP scaling Ipopt computed in its last full set-up is the identity.
bool held_scaling_is_identity(Ipopt::IpoptApplication& app) {
  const Ipopt::SmartPtr<Ipopt::IpoptNLP> ip_nlp = app.IpoptNLPObject();
  if (!Ipopt::IsValid(ip_nlp)) return false;
  const Ipopt::SmartPtr<Ipopt::NLPScalingObject> s = ip_nlp->NLP_scaling();
  return Ipopt::IsValid(s) && !s->have_x_scaling() && !s->have_c_scaling() &&
         !s->have_d_scaling() && s->apply_obj_scaling(1.0) == 1.0;
}

}  // namespace

// Ipopt may keep its vector spaces and scaling (warm_start_same_structure) if they were built
// for the same bound pattern, with an identity scaling, and its scaling at this start would be
// the identity again: then the kept ones are exactly what it would build anew.
bool SolverSession::can_keep_structure(const SolverOptions& opt) {
  if (!opt.reuse_structure || !app_solved_once_ || !built_scaling_identity_) return false;
  const Ipopt::OptionsList& o = *app_->Options();
  ipopt_bound_pattern(o, *nlp_, &pattern_);
  if (pattern_ != built_pattern_) return false;
  std::string method;
  o.GetStringValue("nlp_scaling_method", method, "");
  if (method == "none") return true;
  if (method != "gradient-based") return false;
  double max_gradient = 0.0, obj_target = 0.0, constr_target = 0.0, min_value = 0.0;
  o.GetNumericValue("nlp_scaling_max_gradient", max_gradient, "");
  o.GetNumericValue("nlp_scaling_obj_target_gradient", obj_target, "");
  o.GetNumericValue("nlp_scaling_constr_target_gradient", constr_target, "");
  o.GetNumericValue("nlp_scaling_min_value", min_value, "");
  if (obj_target > 0.0 || constr_target > 0.0 || min_value > 1.0) return false;
  return gradient_scaling_is_identity(adapter_->start_gradient(), adapter_->start_jacobian(),
                                      max_gradient);
}

// After a solve: what Ipopt now holds. A status below -9 (invalid problem or option, invalid
// number, an exception) may have left its set-up half done: the next solve builds anew.
void SolverSession::note_structure(bool kept, Ipopt::ApplicationReturnStatus status) {
  kept_structure_ = kept;
  // Ipopt builds its augmented system and its linear solver's structure at the first step: a
  // solve that rebuilt and took none (converged at the start) leaves nothing to keep.
  if (static_cast<int>(status) <= -10 || (!kept && adapter_->iterations == 0)) {
    built_scaling_identity_ = false;
    return;
  }
  if (kept) return;
  ipopt_bound_pattern(*app_->Options(), *nlp_, &built_pattern_);
  built_scaling_identity_ = held_scaling_is_identity(*app_);
}

// The options of this solve's start: cold, or warm from the shifted multipliers.
void SolverSession::set_start_options(const SolverOptions& opt, bool dual_warm) {
  auto o = app_->Options();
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
}

void SolverSession::prepare_adapter(const SolverOptions& opt, bool dual_warm,
                                    Clock::time_point deadline) {
  adapter_->tracing = opt.trace_iterations;
  adapter_->prepare(nlp_.get(), &x0_, dual_warm ? &zl0_ : nullptr, dual_warm ? &zu0_ : nullptr,
                    dual_warm ? &lam0_ : nullptr, deadline, opt.constr_viol_tol);
}

Ipopt::ApplicationReturnStatus SolverSession::run_ipopt(bool keep_structure) {
  app_->Options()->SetStringValue("warm_start_same_structure", keep_structure ? "yes" : "no");
  const Ipopt::ApplicationReturnStatus status =
      app_solved_once_ ? app_->ReOptimizeTNLP(adapter_) : app_->OptimizeTNLP(adapter_);
  app_solved_once_ = true;
  return status;
}

SolveRun SolverSession::solve(const SolverOptions& opt, bool dual_warm,
                              Clock::time_point deadline) {
  SolveRun run;
  if (!opt.reuse_solver) app_ = nullptr;
  if (!Ipopt::IsValid(app_)) {
    run.error = make_app(opt);
    if (!run.error.empty()) return run;
  }
  set_start_options(opt, dual_warm);
  prepare_adapter(opt, dual_warm, deadline);
  // The KKT matrix's primal/dual split for our LDL^T: Ipopt's equality rows are those with equal
  // bounds, wherever they stand in g.
  const int m_eq = nlp_->num_equality_rows();
  ldl_set_kkt_layout(nlp_->num_vars(), m_eq, nlp_->num_constraints() - m_eq);
  ipopt_clock::fast.store(opt.fast_ipopt_clock, std::memory_order_relaxed);
  const auto t_solve = Clock::now();
  // The derivatives at x0 for can_keep_structure; Ipopt's evaluations there (its scaling's,
  // when it rebuilds, and its first iteration's) take them instead of computing them again.
  if (opt.reuse_structure) adapter_->evaluate_start_derivatives();
  bool keep = can_keep_structure(opt);
  try {
    run.status = run_ipopt(keep);
    if (keep && static_cast<int>(run.status) <= -10) {
      // Ipopt refused the kept structure (a part it builds only when needed was never built,
      // e.g. after a restoration phase that ended the solve): solve again from scratch.
      keep = false;
      prepare_adapter(opt, dual_warm, deadline);
      adapter_->evaluate_start_derivatives();
      run.status = run_ipopt(false);
    }
    if (opt.reuse_structure) note_structure(keep, run.status);
  } catch (const std::exception& e) {
    app_ = nullptr;
    run.error = std::string("Ipopt threw: ") + e.what();
  } catch (...) {
    app_ = nullptr;
    run.error = "Ipopt threw an exception";
  }
  run.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_solve).count();
  return run;
}

}  // namespace planner
