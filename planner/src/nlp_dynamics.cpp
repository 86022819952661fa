// The dynamics: consecutive states tied by the step model's closed forms and quadrature.
#include <algorithm>
#include <memory>
#include <vector>

#include "nlp_blocks.hpp"
#include "planner/kinematics.hpp"
#include "planner/nlp.hpp"

namespace planner {
namespace nlp_detail {
namespace {

// X_i - X_{i-1} - Delta X(state_{i-1}, controls_i) = 0 for X in (x, y, theta, kappa, v, a).
class DynamicsConstraints final : public ConstraintSet {
 public:
  const char* name() const override { return kDynamicsSet; }
  int rows(const NlpData& d) const override { return 6 * (d.n - 1); }
  void bounds(const NlpData& d, double* lo, double* hi) const override {
    std::fill(lo, lo + rows(d), 0.0);
    std::fill(hi, hi + rows(d), 0.0);
  }
  void jacobian_pattern(const NlpData& d, std::vector<JacEntry>& out) const override {
    for (int i = 1; i < d.n; ++i) {
      const int r = 6 * (i - 1);
      const bool prev = i >= 2;
      auto add = [&](int row, int state, int var) {
        if (state == i || prev) out.push_back({r + row, var_index(state, var)});
      };
      for (int row = 0; row < 2; ++row) {  // x, y
        add(row, i, row == 0 ? kX : kY);
        add(row, i - 1, row == 0 ? kX : kY);
        for (int v : {kTheta, kKappa, kV, kA}) add(row, i - 1, v);
        add(row, i, kJ);
        add(row, i, kDkappa);
      }
      add(2, i, kTheta);
      for (int v : {kTheta, kKappa, kV, kA}) add(2, i - 1, v);
      add(2, i, kJ);
      add(2, i, kDkappa);
      add(3, i, kKappa);
      add(3, i - 1, kKappa);
      add(3, i, kDkappa);
      add(4, i, kV);
      add(4, i - 1, kV);
      add(4, i - 1, kA);
      add(4, i, kJ);
      add(5, i, kA);
      add(5, i - 1, kA);
      add(5, i, kJ);
    }
  }
  void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const override {
    int g[kStepVars];
    for (int i = 1; i < d.n; ++i) {
      local_indices(i, g);
      dense_pattern(g, kStepVars, out);
    }
  }
  void values(const Evaluation& e, double* g) const override {
    const StepModel& step = model(*e.data);
    for (int i = 1; i < e.data->n; ++i) {
      const State s0 = e.state(i - 1), s1 = e.state(i);
      const StepIncrement d = step.increment(s0, e.control(i));
      double* r = g + 6 * (i - 1);
      r[0] = s1.x - s0.x - d.dx;
      r[1] = s1.y - s0.y - d.dy;
      r[2] = s1.theta - s0.theta - d.dtheta;
      r[3] = s1.kappa - s0.kappa - d.dkappa;
      r[4] = s1.v - s0.v - d.dv;
      r[5] = s1.a - s0.a - d.da;
    }
  }
  void fill_jacobian(const Evaluation& e, double* v) const override {
    const StepModel& step = model(*e.data);
    const double dt = e.data->dt;
    for (int i = 1; i < e.data->n; ++i) {
      const bool prev = i >= 2;
      const StepGradient sg = step.gradient(e.state(i - 1), e.control(i));
      for (const auto* gp : {&sg.gx, &sg.gy}) {
        *v++ = 1.0;
        if (prev) {
          *v++ = -1.0;
          for (int k = kStepTheta; k <= kStepA; ++k) *v++ = -(*gp)[k];
        }
        *v++ = -(*gp)[kStepJ];
        *v++ = -(*gp)[kStepDkappa];
      }
      *v++ = 1.0;
      if (prev) {
        *v++ = -1.0;  // d theta_{i-1}; dtheta does not depend on theta0
        for (int k = kStepKappa; k <= kStepA; ++k) *v++ = -sg.gtheta[k];
      }
      *v++ = -sg.gtheta[kStepJ];
      *v++ = -sg.gtheta[kStepDkappa];
      // kappa
      *v++ = 1.0;
      if (prev) *v++ = -1.0;
      *v++ = -dt;
      // v
      *v++ = 1.0;
      if (prev) {
        *v++ = -1.0;
        *v++ = -dt;
      }
      *v++ = -0.5 * dt * dt;
      // a
      *v++ = 1.0;
      if (prev) *v++ = -1.0;
      *v++ = -dt;
    }
  }
  void fill_hessian(const Evaluation& e, const double* lambda, double* values) const override {
    const StepModel& step = model(*e.data);
    int g[kStepVars];
    StepHessian H;
    for (int i = 1; i < e.data->n; ++i) {
      const double* l = lambda + 6 * (i - 1);
      step.weighted_hessian(e.state(i - 1), e.control(i), -l[0], -l[1], -l[2], H);
      local_indices(i, g);
      values = dense_values(g, kStepVars, &H[0][0], 1.0, values);
    }
  }

 private:
  static void local_indices(int i, int* g) {
    g[kStepTheta] = var_index(i - 1, kTheta);
    g[kStepKappa] = var_index(i - 1, kKappa);
    g[kStepV] = var_index(i - 1, kV);
    g[kStepA] = var_index(i - 1, kA);
    g[kStepJ] = var_index(i, kJ);
    g[kStepDkappa] = var_index(i, kDkappa);
  }
  // The step model is derived from the data; rebuilt only when dt or the order changes.
  const StepModel& model(const NlpData& d) const {
    if (!model_ || model_->h() != d.dt || model_->order() != d.quadrature_order) {
      model_ = std::make_unique<StepModel>(d.dt, d.quadrature_order);
    }
    return *model_;
  }
  mutable std::unique_ptr<StepModel> model_;
};

}  // namespace

std::unique_ptr<ConstraintSet> make_dynamics_constraints() {
  return std::make_unique<DynamicsConstraints>();
}

}  // namespace nlp_detail
}  // namespace planner
