#include "planner/kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace planner {
namespace {

// d theta / d (theta0, kappa0, v0, a0, j, dkappa) at time t.
std::array<double, kStepVars> heading_gradient(const State& s0, const Control& u, double t) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  return {1.0,
          s0.v * t + 0.5 * s0.a * t2 + u.j * t3 / 6.0,
          s0.kappa * t + 0.5 * u.dkappa * t2,
          0.5 * s0.kappa * t2 + u.dkappa * t3 / 3.0,
          s0.kappa * t3 / 6.0 + u.dkappa * t4 / 8.0,
          0.5 * s0.v * t2 + s0.a * t3 / 3.0 + u.j * t4 / 8.0};
}

// Adds c * (second derivatives of theta at time t) to H (both triangles).
void add_heading_hessian(double t, double c, StepHessian& H) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  auto put = [&H](int i, int j, double v) {
    H[i][j] += v;
    H[j][i] += v;
  };
  put(kStepKappa, kStepV, c * t);
  put(kStepKappa, kStepA, c * 0.5 * t2);
  put(kStepKappa, kStepJ, c * t3 / 6.0);
  put(kStepV, kStepDkappa, c * 0.5 * t2);
  put(kStepA, kStepDkappa, c * t3 / 3.0);
  put(kStepJ, kStepDkappa, c * t4 / 8.0);
}

}  // namespace

GaussLegendre GaussLegendre::make(int order) {
  if (order < 1 || order > 64) {
    throw std::invalid_argument("quadrature order must be in [1, 64], got " +
                                std::to_string(order));
  }
  GaussLegendre q;
  q.nodes.resize(order);
  q.weights.resize(order);
  for (int i = 0; i < order; ++i) {
    // Newton's method on P_n from the Chebyshev-like first guess.
    double x = std::cos(kPi * (i + 0.75) / (order + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= order; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (order == 1) p0 = 1.0;
      const double pn = order == 1 ? x : p1;
      const double pn1 = order == 1 ? 1.0 : p0;
      dp = order * (x * pn - pn1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    q.nodes[i] = x;
    q.weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return q;
}

double heading_increment(const State& s0, const Control& u, double t) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  return s0.kappa * s0.v * t + 0.5 * (s0.kappa * s0.a + s0.v * u.dkappa) * t2 +
         (0.5 * s0.kappa * u.j + s0.a * u.dkappa) * t3 / 3.0 + u.dkappa * u.j * t4 / 8.0;
}

StepModel::StepModel(double h, int order) : h_(h) {
  const GaussLegendre q = GaussLegendre::make(order);
  t_.resize(order);
  w_.resize(order);
  for (int i = 0; i < order; ++i) {
    t_[i] = 0.5 * h * (q.nodes[i] + 1.0);
    w_[i] = 0.5 * h * q.weights[i];
  }
}

StepIncrement StepModel::increment(const State& s0, const Control& u) const {
  StepIncrement d;
  const double h = h_;
  d.da = u.j * h;
  d.dv = s0.a * h + 0.5 * u.j * h * h;
  d.dkappa = u.dkappa * h;
  d.dtheta = heading_increment(s0, u, h);
  for (size_t i = 0; i < t_.size(); ++i) {
    const double t = t_[i];
    const double th = s0.theta + heading_increment(s0, u, t);
    const double sp = s0.v + s0.a * t + 0.5 * u.j * t * t;
    d.dx += w_[i] * std::cos(th) * sp;
    d.dy += w_[i] * std::sin(th) * sp;
  }
  return d;
}

State StepModel::integrate(const State& s0, const Control& u) const {
  const StepIncrement d = increment(s0, u);
  return {s0.x + d.dx,         s0.y + d.dy, s0.theta + d.dtheta,
          s0.kappa + d.dkappa, s0.v + d.dv, s0.a + d.da};
}

StepGradient StepModel::gradient(const State& s0, const Control& u) const {
  StepGradient g;
  g.dtheta = heading_increment(s0, u, h_);
  g.gtheta = heading_gradient(s0, u, h_);
  g.gtheta[kStepTheta] = 0.0;  // the increment, not theta itself, is differentiated
  for (size_t i = 0; i < t_.size(); ++i) {
    const double t = t_[i];
    const double th = s0.theta + heading_increment(s0, u, t);
    const double c = std::cos(th), s = std::sin(th);
    const double sp = s0.v + s0.a * t + 0.5 * u.j * t * t;
    const auto gth = heading_gradient(s0, u, t);
    const double w = w_[i];
    g.dx += w * c * sp;
    g.dy += w * s * sp;
    // d(cos th * sp) = -sin th * sp * gth + cos th * gsp, gsp = (0, 0, 1, t, t^2/2, 0)
    for (int k = 0; k < kStepVars; ++k) {
      g.gx[k] -= w * s * sp * gth[k];
      g.gy[k] += w * c * sp * gth[k];
    }
    const double gsp[3] = {1.0, t, 0.5 * t * t};
    for (int k = 0; k < 3; ++k) {
      g.gx[kStepV + k] += w * c * gsp[k];
      g.gy[kStepV + k] += w * s * gsp[k];
    }
  }
  return g;
}

void StepModel::weighted_hessian(const State& s0, const Control& u, double wx, double wy,
                                 double wtheta, StepHessian& H) const {
  for (auto& row : H) row.fill(0.0);
  for (size_t i = 0; i < t_.size(); ++i) {
    const double t = t_[i];
    const double th = s0.theta + heading_increment(s0, u, t);
    const double c = std::cos(th), s = std::sin(th);
    const double sp = s0.v + s0.a * t + 0.5 * u.j * t * t;
    const auto gth = heading_gradient(s0, u, t);
    const double w = w_[i];
    // f = wx cos(th) sp + wy sin(th) sp
    // d2f = sp (-wx c - wy s) gth gth^T + sp (-wx s + wy c) d2th + (-wx s + wy c)(gth gsp^T + gsp
    // gth^T)
    const double q = -wx * s + wy * c;
    const double c1 = w * sp * (-wx * c - wy * s);
    const double c2 = w * sp * q;
    const double c3 = w * q;
    for (int a = 0; a < kStepVars; ++a) {
      for (int b = 0; b <= a; ++b) H[a][b] += c1 * gth[a] * gth[b];
    }
    const double gsp[3] = {1.0, t, 0.5 * t * t};
    for (int a = 0; a < kStepVars; ++a) {
      for (int k = 0; k < 3; ++k) {
        const int b = kStepV + k;
        const double v = c3 * gth[a] * gsp[k];
        // gth gsp^T + gsp gth^T, accumulated into the lower triangle
        if (a >= b)
          H[a][b] += v;
        else
          H[b][a] += v;
        if (a == b) H[a][b] += v;
      }
    }
    // heading's own second derivatives (only off-diagonal entries), lower triangle only
    const double t2 = t * t, t3 = t2 * t, t4 = t3 * t;
    H[kStepV][kStepKappa] += c2 * t;
    H[kStepA][kStepKappa] += c2 * 0.5 * t2;
    H[kStepJ][kStepKappa] += c2 * t3 / 6.0;
    H[kStepDkappa][kStepV] += c2 * 0.5 * t2;
    H[kStepDkappa][kStepA] += c2 * t3 / 3.0;
    H[kStepDkappa][kStepJ] += c2 * t4 / 8.0;
  }
  // wtheta * d2(dtheta)
  StepHessian Ht{};
  add_heading_hessian(h_, wtheta, Ht);
  for (int a = 0; a < kStepVars; ++a) {
    for (int b = 0; b <= a; ++b) H[a][b] += Ht[a][b];
  }
  for (int a = 0; a < kStepVars; ++a) {
    for (int b = a + 1; b < kStepVars; ++b) H[a][b] = H[b][a];
  }
}

State integrate_step(const State& s0, const Control& u, double h, int order) {
  return integrate_step(s0, u, h, GaussLegendre::make(order));
}

State integrate_step(const State& s0, const Control& u, double h, const GaussLegendre& q) {
  double dx = 0.0, dy = 0.0;
  for (size_t i = 0; i < q.nodes.size(); ++i) {
    const double t = 0.5 * h * (q.nodes[i] + 1.0);
    const double w = 0.5 * h * q.weights[i];
    const double th = s0.theta + heading_increment(s0, u, t);
    const double sp = s0.v + s0.a * t + 0.5 * u.j * t * t;
    dx += w * std::cos(th) * sp;
    dy += w * std::sin(th) * sp;
  }
  return {s0.x + dx,
          s0.y + dy,
          s0.theta + heading_increment(s0, u, h),
          s0.kappa + u.dkappa * h,
          s0.v + s0.a * h + 0.5 * u.j * h * h,
          s0.a + u.j * h};
}

}  // namespace planner
