#pragma once
// Thin Ipopt TNLP adapter: delegates every callback to TrajectoryNlp, copies x once per new
// point, tracks wall-clock time and the best feasible iterate. No modelling here.

#include <IpTNLP.hpp>
#include <chrono>
#include <vector>

#include "planner/nlp.hpp"

namespace planner {

class IpoptAdapter : public Ipopt::TNLP {
 public:
  using Clock = std::chrono::steady_clock;

  /// Binds the adapter to an NLP and a starting point for the next solve. The vectors must
  /// outlive the solve; z/lambda may be empty (no dual warm start).
  void prepare(TrajectoryNlp* nlp, const std::vector<double>* x0, const std::vector<double>* z_l,
               const std::vector<double>* z_u, const std::vector<double>* lambda,
               Clock::time_point deadline, double feasibility_tol);

  // Results of the last solve.
  std::vector<double> x, z_l, z_u, lambda;
  bool finalized = false;
  std::vector<double> best_x;
  bool have_best = false;
  int iterations = 0;
  bool cut_off = false;
  double eval_ms = 0.0;
  bool tracing = false;  ///< fill trace in intermediate_callback
  /// True if the NLP's evaluation is at v: the last point Ipopt evaluated (the solution usually
  /// is), so that reading the solution's values needs no new projections.
  bool evaluated_at(const std::vector<double>& v) const { return have_x_ && v == xbuf_; }
  /// Evaluates the objective's gradient and the constraints' Jacobian at the starting point
  /// and keeps them for Ipopt's evaluations there (the NLP's first point).
  void evaluate_start_derivatives();
  /// What evaluate_start_derivatives computed (valid until the next prepare()).
  const std::vector<double>& start_gradient() const { return grad0_; }
  const std::vector<double>& start_jacobian() const { return jac0_; }
  std::vector<IterationTrace> trace;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  void use(const Ipopt::Number* x, bool new_x);
  void record_trace(Ipopt::Index iter, Ipopt::Number mu, Ipopt::Number alpha_du,
                    Ipopt::Number alpha_pr, const Ipopt::IpoptData* ip_data,
                    Ipopt::IpoptCalculatedQuantities* ip_cq);
  TrajectoryNlp* nlp_ = nullptr;
  const std::vector<double>* x0_ = nullptr;
  const std::vector<double>* z_l0_ = nullptr;
  const std::vector<double>* z_u0_ = nullptr;
  const std::vector<double>* lambda0_ = nullptr;
  Clock::time_point deadline_;
  double feas_tol_ = 1e-6;
  std::vector<double> xbuf_;
  bool have_x_ = false;
  double best_objective_ = 0.0;
  // evaluate_start_derivatives' values, served while the evaluation point is still x0.
  std::vector<double> grad0_, jac0_;
  bool derivatives_at_x_ = false;
};

}  // namespace planner
