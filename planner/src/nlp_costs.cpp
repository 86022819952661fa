// The objective's terms (the paper's cost function plus an optional terminal alignment).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "nlp_blocks.hpp"
#include "planner/nlp.hpp"

namespace planner {
namespace {

using nlp_detail::centri_acc;
using nlp_detail::centri_jerk;
using nlp_detail::dense_pattern;
using nlp_detail::dense_values;
using nlp_detail::kMaxLocal;

// ---------------------------------------------------------------------------------------------
// Objective terms that are sums over the states i = 1..n-1 of a function of a few variables of
// that state's block.
class StateCost : public CostTerm {
 public:
  void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const override {
    int v[kMaxLocal], g[kMaxLocal];
    const int m = local_vars(v);
    for (int i = 1; i < d.n; ++i) {
      for (int a = 0; a < m; ++a) g[a] = var_index(i, v[a]);
      dense_pattern(g, m, out);
    }
  }
  double value(const Evaluation& e) const override {
    double f = 0.0;
    for (int i = 1; i < e.data->n; ++i) f += local(e, i, 0, nullptr, nullptr);
    return f;
  }
  void add_gradient(const Evaluation& e, double* grad) const override {
    int v[kMaxLocal];
    const int m = local_vars(v);
    double lg[kMaxLocal];
    for (int i = 1; i < e.data->n; ++i) {
      std::fill(lg, lg + m, 0.0);
      local(e, i, 1, lg, nullptr);
      for (int a = 0; a < m; ++a) grad[var_index(i, v[a])] += lg[a];
    }
  }
  void fill_hessian(const Evaluation& e, double scale, double* values) const override {
    int v[kMaxLocal], g[kMaxLocal];
    const int m = local_vars(v);
    double lg[kMaxLocal], H[kMaxLocal * kMaxLocal];
    for (int i = 1; i < e.data->n; ++i) {
      std::fill(lg, lg + m, 0.0);
      std::fill(H, H + m * m, 0.0);
      local(e, i, 2, lg, H);
      for (int a = 0; a < m; ++a) g[a] = var_index(i, v[a]);
      values = dense_values(g, m, H, scale, values);
    }
  }

 protected:
  /// Codes (BlockVar) of the local variables; returns their count.
  virtual int local_vars(int* v) const = 0;
  /// Value at state i; for level >= 1 the local gradient, for level 2 the full local Hessian
  /// (row-major, both triangles).
  virtual double local(const Evaluation& e, int i, int level, double* g, double* H) const = 0;
};

// f = w c^2 for a scalar c with local gradient gc and Hessian Hc.
double square_of(double w, double c, const double* gc, const double* Hc, int m, int level,
                 double* g, double* H) {
  if (level >= 1) {
    for (int a = 0; a < m; ++a) g[a] = 2.0 * w * c * gc[a];
  }
  if (level >= 2) {
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) H[a * m + b] = 2.0 * w * (gc[a] * gc[b] + c * Hc[a * m + b]);
    }
  }
  return w * c * c;
}

class CentriAccCost final : public StateCost {
 public:
  const char* name() const override { return "centri_acc"; }

 protected:
  int local_vars(int* v) const override {
    v[0] = kKappa;
    v[1] = kV;
    return 2;
  }
  double local(const Evaluation& e, int i, int level, double* g, double* H) const override {
    double gc[2], Hc[4];
    const double c = centri_acc(e.state(i), gc, Hc);
    return square_of(e.data->weights.centri_acc, c, gc, Hc, 2, level, g, H);
  }
};

class CentriJerkCost final : public StateCost {
 public:
  const char* name() const override { return "centri_jerk"; }

 protected:
  int local_vars(int* v) const override {
    v[0] = kKappa;
    v[1] = kV;
    v[2] = kA;
    v[3] = kDkappa;
    return 4;
  }
  double local(const Evaluation& e, int i, int level, double* g, double* H) const override {
    double gc[4], Hc[16];
    const double c = centri_jerk(e.state(i), e.control(i).dkappa, gc, Hc);
    return square_of(e.data->weights.centri_jerk, c, gc, Hc, 4, level, g, H);
  }
};

// w * u^2 of one variable of the block.
class SquareCost final : public StateCost {
 public:
  SquareCost(const char* name, int var, double Weights::*weight)
      : name_(name), var_(var), weight_(weight) {}
  const char* name() const override { return name_; }

 protected:
  int local_vars(int* v) const override {
    v[0] = var_;
    return 1;
  }
  double local(const Evaluation& e, int i, int level, double* g, double* H) const override {
    const double w = e.data->weights.*weight_;
    const double u = e.x[var_index(i, var_)];
    if (level >= 1) g[0] = 2.0 * w * u;
    if (level >= 2) H[0] = 2.0 * w;
    return w * u * u;
  }

 private:
  const char* name_;
  int var_;
  double Weights::*weight_;
};

class LateralCost final : public StateCost {
 public:
  const char* name() const override { return "lat_distance"; }

 protected:
  int local_vars(int* v) const override {
    v[0] = kX;
    v[1] = kY;
    return 2;
  }
  double local(const Evaluation& e, int i, int level, double* g, double* H) const override {
    const Projection& p = e.ref[i - 1];
    const double w = e.data->weights.lat, delta = e.data->weights.huber_lat;
    const bool sm = e.data->smooth_huber;
    if (level >= 1) {
      const double d1 = w * huber_d1(p.dist, delta, sm);
      g[0] = d1 * p.grad[0];
      g[1] = d1 * p.grad[1];
      if (level >= 2) {
        const double d2 = w * huber_d2(p.dist, delta, sm);
        H[0] = d2 * p.grad[0] * p.grad[0] + d1 * p.hess[0];
        H[1] = H[2] = d2 * p.grad[0] * p.grad[1] + d1 * p.hess[1];
        H[3] = d2 * p.grad[1] * p.grad[1] + d1 * p.hess[2];
      }
    }
    return w * huber(p.dist, delta, sm);
  }
};

class SpeedCost final : public StateCost {
 public:
  const char* name() const override { return "speed"; }

 protected:
  int local_vars(int* v) const override {
    v[0] = kV;
    return 1;
  }
  double local(const Evaluation& e, int i, int level, double* g, double* H) const override {
    const double w = e.data->weights.speed, delta = e.data->weights.huber_speed;
    const bool sm = e.data->smooth_huber;
    const double r = e.x[var_index(i, kV)] - e.data->target_speed;
    if (level >= 1) g[0] = w * huber_d1(r, delta, sm);
    if (level >= 2) H[0] = w * huber_d2(r, delta, sm);
    return w * huber(r, delta, sm);
  }
};

// Terminal alignment (not in the paper; weight 0 disables it): the last state's heading and
// curvature towards the reference line's, w (theta_N - h_ref)^2 + w L^2 (kappa_N - kappa_ref)^2
// with L = 10 m. Without a terminal term the plan's end is myopic and bends out of the road.
class TerminalCost final : public CostTerm {
 public:
  const char* name() const override { return "terminal"; }
  void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const override {
    int g[4] = {var_index(d.n - 1, kX), var_index(d.n - 1, kY), var_index(d.n - 1, kTheta),
                var_index(d.n - 1, kKappa)};
    dense_pattern(g, 4, out);
  }
  double value(const Evaluation& e) const override { return local(e, 0, nullptr, nullptr); }
  void add_gradient(const Evaluation& e, double* grad) const override {
    double g[4] = {0, 0, 0, 0};
    local(e, 1, g, nullptr);
    const int n = e.data->n;
    const int idx[4] = {var_index(n - 1, kX), var_index(n - 1, kY), var_index(n - 1, kTheta),
                        var_index(n - 1, kKappa)};
    for (int a = 0; a < 4; ++a) grad[idx[a]] += g[a];
  }
  void fill_hessian(const Evaluation& e, double scale, double* values) const override {
    double g[4] = {0, 0, 0, 0}, H[16] = {0};
    local(e, 2, g, H);
    const int n = e.data->n;
    const int idx[4] = {var_index(n - 1, kX), var_index(n - 1, kY), var_index(n - 1, kTheta),
                        var_index(n - 1, kKappa)};
    dense_values(idx, 4, H, scale, values);
  }

 private:
  double local(const Evaluation& e, int level, double* g, double* H) const {
    const int n = e.data->n;
    const double w = e.data->weights.terminal;
    const Projection& p = e.ref[n - 2];
    const double dth = e.x[var_index(n - 1, kTheta)] - p.heading;
    const double L2 = 100.0;
    const double dk = e.x[var_index(n - 1, kKappa)] - p.curvature;
    if (level >= 1) {
      g[0] = -2.0 * w * dth * p.heading_grad[0];
      g[1] = -2.0 * w * dth * p.heading_grad[1];
      g[2] = 2.0 * w * dth;
      g[3] = 2.0 * w * L2 * dk;
      if (level >= 2) {
        const double hg[3] = {-p.heading_grad[0], -p.heading_grad[1], 1.0};
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) H[a * 4 + b] = 2.0 * w * hg[a] * hg[b];
        }
        H[0] -= 2.0 * w * dth * p.heading_hess[0];
        H[1] -= 2.0 * w * dth * p.heading_hess[1];
        H[4] -= 2.0 * w * dth * p.heading_hess[1];
        H[5] -= 2.0 * w * dth * p.heading_hess[2];
        H[15] = 2.0 * w * L2;
      }
    }
    return w * (dth * dth + L2 * dk * dk);
  }
};

}  // namespace

double huber(double r, double delta, bool smooth) {
  if (!smooth) {
    const double a = std::abs(r);
    return a <= delta ? 0.5 * r * r : delta * (a - 0.5 * delta);
  }
  const double q = r / delta;
  return delta * delta * (std::sqrt(1.0 + q * q) - 1.0);
}
double huber_d1(double r, double delta, bool smooth) {
  if (!smooth) return std::abs(r) <= delta ? r : (r > 0 ? delta : -delta);
  const double q = r / delta;
  return r / std::sqrt(1.0 + q * q);
}
double huber_d2(double r, double delta, bool smooth) {
  if (!smooth) return std::abs(r) <= delta ? 1.0 : 0.0;
  const double w = 1.0 + (r / delta) * (r / delta);
  return 1.0 / (w * std::sqrt(w));
}

std::vector<std::unique_ptr<CostTerm>> make_cost_terms() {
  std::vector<std::unique_ptr<CostTerm>> t;
  t.push_back(std::make_unique<CentriAccCost>());
  t.push_back(std::make_unique<CentriJerkCost>());
  t.push_back(std::make_unique<SquareCost>("dkappa", kDkappa, &Weights::dkappa));
  t.push_back(std::make_unique<SquareCost>("jerk", kJ, &Weights::jerk));
  t.push_back(std::make_unique<LateralCost>());
  t.push_back(std::make_unique<SpeedCost>());
  t.push_back(std::make_unique<TerminalCost>());
  return t;
}

}  // namespace planner
