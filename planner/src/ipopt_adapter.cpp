#include "ipopt_adapter.hpp"

#include <IpDenseVector.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <algorithm>
#include <cmath>

namespace planner {
namespace {

// Adds the wall time of its scope to a counter.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& acc) : acc_(acc), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    acc_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  double& acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

void IpoptAdapter::prepare(TrajectoryNlp* nlp, const std::vector<double>* x0,
                           const std::vector<double>* z_l0, const std::vector<double>* z_u0,
                           const std::vector<double>* lambda0, Clock::time_point deadline,
                           double feasibility_tol) {
  nlp_ = nlp;
  x0_ = x0;
  z_l0_ = z_l0;
  z_u0_ = z_u0;
  lambda0_ = lambda0;
  deadline_ = deadline;
  feas_tol_ = feasibility_tol;
  const int n = nlp->num_vars();
  xbuf_.assign(n, 0.0);
  best_x.assign(n, 0.0);
  have_x_ = false;
  derivatives_at_x_ = false;
  have_best = false;
  finalized = false;
  iterations = 0;
  cut_off = false;
  eval_ms = 0.0;
  trace.clear();
  nlp_->reset_projection_time();
}

void IpoptAdapter::use(const Ipopt::Number* x, bool new_x) {
  // Ipopt flags a new x also when it returns to the point it evaluated last (about one in 12
  // evaluations on the closed-loop replays, e.g. after a rejected trial): the projections of
  // that point are still there.
  if (new_x && have_x_ && std::equal(x, x + xbuf_.size(), xbuf_.begin())) return;
  if (new_x || !have_x_) {
    std::copy(x, x + xbuf_.size(), xbuf_.begin());
    nlp_->set_x(xbuf_.data());
    have_x_ = true;
    derivatives_at_x_ = false;
  }
}

void IpoptAdapter::evaluate_start_derivatives() {
  ScopedTimer t(eval_ms);
  use(x0_->data(), true);
  grad0_.resize(xbuf_.size());
  jac0_.resize(nlp_->jacobian_nnz());
  nlp_->objective_gradient(grad0_.data());
  nlp_->jacobian(jac0_.data());
  derivatives_at_x_ = true;
}

bool IpoptAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = nlp_->num_vars();
  m = nlp_->num_constraints();
  nnz_jac_g = nlp_->jacobian_nnz();
  nnz_h_lag = nlp_->hessian_nnz();
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                   Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  nlp_->variable_bounds(x_l, x_u);
  nlp_->constraint_bounds(g_l, g_u);
  return true;
}

bool IpoptAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                      Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                      bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) std::copy(x0_->begin(), x0_->end(), x);
  if (init_z) {
    if (!z_l0_ || !z_u0_ || static_cast<int>(z_l0_->size()) != n) return false;
    std::copy(z_l0_->begin(), z_l0_->end(), z_L);
    std::copy(z_u0_->begin(), z_u0_->end(), z_U);
  }
  if (init_lambda) {
    if (lambda0_ && static_cast<int>(lambda0_->size()) == m) {
      std::copy(lambda0_->begin(), lambda0_->end(), lambda);
    } else {
      std::fill(lambda, lambda + m, 0.0);
    }
  }
  return true;
}

bool IpoptAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                          Ipopt::Number& obj_value) {
  ScopedTimer t(eval_ms);
  use(x, new_x);
  obj_value = nlp_->objective();
  return std::isfinite(obj_value);
}

bool IpoptAdapter::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                               Ipopt::Number* grad_f) {
  ScopedTimer t(eval_ms);
  use(x, new_x);
  if (derivatives_at_x_) {
    std::copy(grad0_.begin(), grad0_.end(), grad_f);
  } else {
    nlp_->objective_gradient(grad_f);
  }
  return true;
}

bool IpoptAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                          Ipopt::Number* g) {
  ScopedTimer t(eval_ms);
  use(x, new_x);
  nlp_->constraints(g);
  return true;
}

bool IpoptAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                              Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                              Ipopt::Number* values) {
  ScopedTimer t(eval_ms);
  if (values == nullptr) {
    std::copy(nlp_->jacobian_rows().begin(), nlp_->jacobian_rows().end(), iRow);
    std::copy(nlp_->jacobian_cols().begin(), nlp_->jacobian_cols().end(), jCol);
    return true;
  }
  use(x, new_x);
  if (derivatives_at_x_) {
    std::copy(jac0_.begin(), jac0_.end(), values);
  } else {
    nlp_->jacobian(values);
  }
  return true;
}

bool IpoptAdapter::eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                          Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number* lambda, bool,
                          Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                          Ipopt::Number* values) {
  ScopedTimer t(eval_ms);
  if (values == nullptr) {
    std::copy(nlp_->hessian_rows().begin(), nlp_->hessian_rows().end(), iRow);
    std::copy(nlp_->hessian_cols().begin(), nlp_->hessian_cols().end(), jCol);
    return true;
  }
  use(x, new_x);
  nlp_->hessian(obj_factor, lambda, values);
  return true;
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* xs,
                                     const Ipopt::Number* zl, const Ipopt::Number* zu,
                                     Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lam,
                                     Ipopt::Number, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  finalized = xs != nullptr;
  if (!finalized) return;
  x.assign(xs, xs + n);
  z_l.assign(zl, zl + n);
  z_u.assign(zu, zu + n);
  lambda.assign(lam, lam + m);
}

// Ipopt's optimality error scaling (IpIpoptCalculatedQuantities.cpp, s_max = 100): s_d from the
// mean of all multipliers, s_c from the mean of the bound multipliers.
void IpoptAdapter::record_trace(Ipopt::Index iter, Ipopt::Number mu, Ipopt::Number alpha_du,
                                Ipopt::Number alpha_pr, const Ipopt::IpoptData* ip_data,
                                Ipopt::IpoptCalculatedQuantities* ip_cq) {
  if (ip_data == nullptr || ip_cq == nullptr) return;
  const Ipopt::IteratesVector& it = *ip_data->curr();
  const double z_sum = it.z_L()->Asum() + it.z_U()->Asum() + it.v_L()->Asum() + it.v_U()->Asum();
  const int nz = it.z_L()->Dim() + it.z_U()->Dim() + it.v_L()->Dim() + it.v_U()->Dim();
  const double y_sum = it.y_c()->Asum() + it.y_d()->Asum();
  const int ny = it.y_c()->Dim() + it.y_d()->Dim();
  const double s_max = 100.0;
  const double s_d = std::max(s_max, (y_sum + z_sum) / std::max(1, ny + nz)) / s_max;
  const double s_c = std::max(s_max, z_sum / std::max(1, nz)) / s_max;
  IterationTrace t;
  t.iter = iter;
  t.mu = mu;
  t.nlp_error = ip_cq->curr_nlp_error();
  t.dual_inf = ip_cq->curr_dual_infeasibility(Ipopt::NORM_MAX) / s_d;
  t.constr_viol = ip_cq->curr_primal_infeasibility(Ipopt::NORM_MAX);
  t.compl_inf = ip_cq->curr_complementarity(0.0, Ipopt::NORM_MAX) / s_c;
  t.barrier_error = ip_cq->curr_barrier_error();
  const Ipopt::SmartPtr<const Ipopt::Vector> gx = ip_cq->curr_grad_lag_x();
  t.dual_inf_x = gx->Amax() / s_d;
  const auto* dx = dynamic_cast<const Ipopt::DenseVector*>(Ipopt::GetRawPtr(gx));
  if (dx != nullptr && !dx->IsHomogeneous()) {
    const Ipopt::Number* v = dx->Values();
    int at = 0;
    for (int i = 1; i < dx->Dim(); ++i)
      if (std::abs(v[i]) > std::abs(v[at])) at = i;
    t.dual_inf_at = at;
  }
  t.compl_x = std::max(ip_cq->curr_compl_x_L()->Amax(), ip_cq->curr_compl_x_U()->Amax()) / s_c;
  t.alpha_pr = iter == 0 ? 0.0 : alpha_pr;
  t.alpha_du = iter == 0 ? 0.0 : alpha_du;
  if (iter == 0 && have_x_ && x0_ != nullptr && x0_->size() == xbuf_.size())
    for (size_t i = 0; i < xbuf_.size(); ++i)
      t.x_push = std::max(t.x_push, std::abs(xbuf_[i] - (*x0_)[i]));
  trace.push_back(t);
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                         Ipopt::Number, Ipopt::Number, Ipopt::Number mu,
                                         Ipopt::Number, Ipopt::Number, Ipopt::Number alpha_du,
                                         Ipopt::Number alpha_pr, Ipopt::Index,
                                         const Ipopt::IpoptData* ip_data,
                                         Ipopt::IpoptCalculatedQuantities* ip_cq) {
  iterations = iter;
  if (tracing) record_trace(iter, mu, alpha_du, alpha_pr, ip_data, ip_cq);
  if (have_x_) {
    // The last point evaluated is the iterate Ipopt just accepted; keep it if it is feasible
    // for the original problem and better than what we have.
    double viol;
    double obj;
    {
      ScopedTimer t(eval_ms);
      viol = nlp_->max_violation();
      obj = viol <= feas_tol_ ? nlp_->objective() : 0.0;
    }
    if (viol <= feas_tol_ && (!have_best || obj <= best_objective_)) {
      best_x = xbuf_;
      best_objective_ = obj;
      have_best = true;
    }
  }
  if (Clock::now() >= deadline_) {
    cut_off = true;
    return false;
  }
  return true;
}

}  // namespace planner
