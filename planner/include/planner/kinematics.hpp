#pragma once
/// @file kinematics.hpp
/// The paper's kinematic model: constant jerk j and curvature rate dkappa over a step of length
/// h. a, v, kappa and theta have closed forms; the position increments are integrated with
/// N-point Gauss-Legendre quadrature. Exact first and second derivatives of the increments with
/// respect to the step's local variables (theta0, kappa0, v0, a0, j, dkappa).

#include <array>
#include <vector>

#include "planner/types.hpp"

namespace planner {

/// Nodes and weights of N-point Gauss-Legendre quadrature on [-1, 1].
struct GaussLegendre {
  std::vector<double> nodes;
  std::vector<double> weights;
  /// Throws std::invalid_argument unless 1 <= order <= 64.
  static GaussLegendre make(int order);
};

/// Local variables of one step, in this order.
enum StepVar { kStepTheta = 0, kStepKappa, kStepV, kStepA, kStepJ, kStepDkappa, kStepVars };

/// Increment of every state component over one step.
struct StepIncrement {
  double dx = 0, dy = 0, dtheta = 0, dkappa = 0, dv = 0, da = 0;
};

/// Value and gradient of the three nonlinear increments (dx, dy, dtheta).
struct StepGradient {
  double dx = 0, dy = 0, dtheta = 0;
  std::array<double, kStepVars> gx{}, gy{}, gtheta{};
};

using StepHessian = std::array<std::array<double, kStepVars>, kStepVars>;

/// One step of fixed length h with precomputed quadrature times.
class StepModel {
 public:
  StepModel(double h, int order);

  double h() const { return h_; }
  int order() const { return static_cast<int>(t_.size()); }

  StepIncrement increment(const State& s0, const Control& u) const;
  State integrate(const State& s0, const Control& u) const;
  StepGradient gradient(const State& s0, const Control& u) const;
  /// Full symmetric Hessian of wx*dx + wy*dy + wtheta*dtheta.
  void weighted_hessian(const State& s0, const Control& u, double wx, double wy, double wtheta,
                        StepHessian& out) const;

 private:
  double h_;
  std::vector<double> t_;  ///< quadrature times in [0, h]
  std::vector<double> w_;  ///< weights scaled by h/2
};

/// Closed form heading increment over time t (the paper's equation for theta).
double heading_increment(const State& s0, const Control& u, double t);

/// State after time h from s0 with controls u (quadrature of the given order).
State integrate_step(const State& s0, const Control& u, double h, int order = 10);
/// Same with precomputed quadrature nodes.
State integrate_step(const State& s0, const Control& u, double h, const GaussLegendre& q);

}  // namespace planner
