#include "planner/nlp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "moving_obstacles.hpp"

namespace planner {
namespace {

constexpr double kInf = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf
constexpr int kMaxLocal = 8;

// Lower triangle of a dense local block over global indices g (skipping fixed variables).
void dense_pattern(const int* g, int m, std::vector<HessEntry>& out) {
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b <= a; ++b) {
      if (g[a] < 0 || g[b] < 0) continue;
      out.push_back({std::max(g[a], g[b]), std::min(g[a], g[b])});
    }
  }
}

// Writes scale * H (row-major m x m, symmetric) in dense_pattern's order; returns the end.
double* dense_values(const int* g, int m, const double* H, double scale, double* out) {
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b <= a; ++b) {
      if (g[a] < 0 || g[b] < 0) continue;
      *out++ = scale * H[a * m + b];
    }
  }
  return out;
}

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

// c = v^2 kappa over (kappa, v).
double centri_acc(const State& s, double* gc, double* Hc) {
  gc[0] = s.v * s.v;
  gc[1] = 2.0 * s.v * s.kappa;
  Hc[0] = 0.0;
  Hc[1] = Hc[2] = 2.0 * s.v;
  Hc[3] = 2.0 * s.kappa;
  return s.v * s.v * s.kappa;
}

// c = 2 v a kappa + v^2 dkappa over (kappa, v, a, dkappa).
double centri_jerk(const State& s, double dk, double* gc, double* Hc) {
  gc[0] = 2.0 * s.v * s.a;
  gc[1] = 2.0 * s.a * s.kappa + 2.0 * s.v * dk;
  gc[2] = 2.0 * s.v * s.kappa;
  gc[3] = s.v * s.v;
  std::fill(Hc, Hc + 16, 0.0);
  auto put = [Hc](int a, int b, double v) { Hc[a * 4 + b] = Hc[b * 4 + a] = v; };
  put(0, 1, 2.0 * s.a);
  put(0, 2, 2.0 * s.v);
  put(1, 1, 2.0 * dk);
  put(1, 2, 2.0 * s.kappa);
  put(1, 3, 2.0 * s.v);
  return 2.0 * s.v * s.a * s.kappa + s.v * s.v * dk;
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

// ---------------------------------------------------------------------------------------------
// Constraint families with a fixed number of rows per state i = 1..n-1, each row a function of
// the same few variables of that state's block.
class StateConstraint : public ConstraintSet {
 public:
  int rows(const NlpData& d) const override { return (d.n - 1) * rows_per_state(d); }
  void bounds(const NlpData& d, double* lo, double* hi) const override {
    const int k = rows_per_state(d);
    for (int i = 1; i < d.n; ++i) {
      for (int r = 0; r < k; ++r) row_bounds(d, i, r, &lo[(i - 1) * k + r], &hi[(i - 1) * k + r]);
    }
  }
  void jacobian_pattern(const NlpData& d, std::vector<JacEntry>& out) const override {
    int v[kMaxLocal];
    const int m = local_vars(v), k = rows_per_state(d);
    for (int i = 1; i < d.n; ++i) {
      for (int r = 0; r < k; ++r) {
        for (int a = 0; a < m; ++a) out.push_back({(i - 1) * k + r, var_index(i, v[a])});
      }
    }
  }
  void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const override {
    if (!has_hessian()) return;
    int v[kMaxLocal], g[kMaxLocal];
    const int m = local_vars(v);
    for (int i = 1; i < d.n; ++i) {
      for (int a = 0; a < m; ++a) g[a] = var_index(i, v[a]);
      dense_pattern(g, m, out);
    }
  }
  void values(const Evaluation& e, double* gout) const override {
    const int k = rows_per_state(*e.data);
    for (int i = 1; i < e.data->n; ++i) {
      for (int r = 0; r < k; ++r) gout[(i - 1) * k + r] = local(e, i, r, 0, nullptr, nullptr);
    }
  }
  void fill_jacobian(const Evaluation& e, double* values) const override {
    int v[kMaxLocal];
    const int m = local_vars(v), k = rows_per_state(*e.data);
    for (int i = 1; i < e.data->n; ++i) {
      for (int r = 0; r < k; ++r) {
        std::fill(values, values + m, 0.0);
        local(e, i, r, 1, values, nullptr);
        values += m;
      }
    }
  }
  void fill_hessian(const Evaluation& e, const double* lambda, double* values) const override {
    if (!has_hessian()) return;
    int v[kMaxLocal], g[kMaxLocal];
    const int m = local_vars(v), k = rows_per_state(*e.data);
    double lg[kMaxLocal], H[kMaxLocal * kMaxLocal], Hs[kMaxLocal * kMaxLocal];
    for (int i = 1; i < e.data->n; ++i) {
      std::fill(Hs, Hs + m * m, 0.0);
      for (int r = 0; r < k; ++r) {
        const double l = lambda[(i - 1) * k + r];
        if (l == 0.0) continue;
        std::fill(H, H + m * m, 0.0);
        local(e, i, r, 2, lg, H);
        for (int q = 0; q < m * m; ++q) Hs[q] += l * H[q];
      }
      for (int a = 0; a < m; ++a) g[a] = var_index(i, v[a]);
      values = dense_values(g, m, Hs, 1.0, values);
    }
  }

 protected:
  virtual int rows_per_state(const NlpData& d) const = 0;
  virtual int local_vars(int* v) const = 0;
  virtual bool has_hessian() const { return true; }
  virtual void row_bounds(const NlpData& d, int i, int r, double* lo, double* hi) const = 0;
  virtual double local(const Evaluation& e, int i, int r, int level, double* g,
                       double* H) const = 0;
};

// Signed clearance of each collision circle to each boundary: -d_left >= R, d_right >= R.
class CorridorConstraints final : public StateConstraint {
 public:
  const char* name() const override { return "corridor"; }

 protected:
  int rows_per_state(const NlpData& d) const override { return 2 * d.num_circles(); }
  int local_vars(int* v) const override {
    v[0] = kX;
    v[1] = kY;
    v[2] = kTheta;
    return 3;
  }
  void row_bounds(const NlpData& d, int i, int r, double* lo, double* hi) const override {
    *lo = d.corridor_lower[(i - 1) * rows_per_state(d) + r];
    *hi = kInf;
  }
  double local(const Evaluation& e, int i, int r, int level, double* g, double* H) const override {
    const NlpData& d = *e.data;
    const int c = r / 2;
    const bool left = (r % 2) == 0;
    const double sigma = left ? -1.0 : 1.0;
    const int nc = d.num_circles();
    const Projection& p = left ? e.left[(i - 1) * nc + c] : e.right[(i - 1) * nc + c];
    if (level >= 1) {
      const double o = d.circles.offsets[c];
      const double cth = e.cos_theta[i - 1], sth = e.sin_theta[i - 1];
      const double ex = -o * sth, ey = o * cth;  // d centre / d theta
      g[0] = sigma * p.grad[0];
      g[1] = sigma * p.grad[1];
      g[2] = sigma * (p.grad[0] * ex + p.grad[1] * ey);
      if (level >= 2) {
        const double hxx = p.hess[0], hxy = p.hess[1], hyy = p.hess[2];
        const double hx_e = hxx * ex + hxy * ey, hy_e = hxy * ex + hyy * ey;
        const double dex = -o * cth, dey = -o * sth;  // d2 centre / d theta2
        H[0] = sigma * hxx;
        H[1] = H[3] = sigma * hxy;
        H[4] = sigma * hyy;
        H[2] = H[6] = sigma * hx_e;
        H[5] = H[7] = sigma * hy_e;
        H[8] = sigma * (ex * hx_e + ey * hy_e + p.grad[0] * dex + p.grad[1] * dey);
      }
    }
    return sigma * p.dist;
  }
};

class CentriAccConstraint final : public StateConstraint {
 public:
  const char* name() const override { return "centri_acc"; }

 protected:
  int rows_per_state(const NlpData&) const override { return 1; }
  int local_vars(int* v) const override {
    v[0] = kKappa;
    v[1] = kV;
    return 2;
  }
  void row_bounds(const NlpData& d, int, int, double* lo, double* hi) const override {
    *lo = -d.limits.centri_acc_max;
    *hi = d.limits.centri_acc_max;
  }
  double local(const Evaluation& e, int i, int, int level, double* g, double* H) const override {
    double gc[2], Hc[4];
    const double c = centri_acc(e.state(i), gc, Hc);
    if (level >= 1) std::copy(gc, gc + 2, g);
    if (level >= 2) std::copy(Hc, Hc + 4, H);
    return c;
  }
};

class CentriJerkConstraint final : public StateConstraint {
 public:
  const char* name() const override { return "centri_jerk"; }

 protected:
  int rows_per_state(const NlpData&) const override { return 1; }
  int local_vars(int* v) const override {
    v[0] = kKappa;
    v[1] = kV;
    v[2] = kA;
    v[3] = kDkappa;
    return 4;
  }
  void row_bounds(const NlpData& d, int, int, double* lo, double* hi) const override {
    *lo = -d.limits.centri_jerk_max;
    *hi = d.limits.centri_jerk_max;
  }
  double local(const Evaluation& e, int i, int, int level, double* g, double* H) const override {
    double gc[4], Hc[16];
    const double c = centri_jerk(e.state(i), e.control(i).dkappa, gc, Hc);
    if (level >= 1) std::copy(gc, gc + 4, g);
    if (level >= 2) std::copy(Hc, Hc + 16, H);
    return c;
  }
};

// theta - heading of the reference at the projection.
class HeadingConstraint final : public StateConstraint {
 public:
  const char* name() const override { return "heading"; }

 protected:
  int rows_per_state(const NlpData&) const override { return 1; }
  int local_vars(int* v) const override {
    v[0] = kX;
    v[1] = kY;
    v[2] = kTheta;
    return 3;
  }
  void row_bounds(const NlpData& d, int, int, double* lo, double* hi) const override {
    *lo = -d.limits.theta_diff_max;
    *hi = d.limits.theta_diff_max;
  }
  double local(const Evaluation& e, int i, int, int level, double* g, double* H) const override {
    const Projection& p = e.ref[i - 1];
    if (level >= 1) {
      g[0] = -p.heading_grad[0];
      g[1] = -p.heading_grad[1];
      g[2] = 1.0;
      if (level >= 2) {
        H[0] = -p.heading_hess[0];
        H[1] = H[3] = -p.heading_hess[1];
        H[4] = -p.heading_hess[2];
      }
    }
    return e.x[var_index(i, kTheta)] - p.heading;
  }
};

// Front bumper's arc length along the reference, approximated from the rear axle's projection:
// s(p) + Lf cos(theta - heading(p)) <= limit; the last state adds its stopping distance at a
// moderate deceleration, c v^2 (a horizon that ends at the limit at speed would leave the next
// cycles a limit closer than the car can stop in).
class TravelConstraint final : public StateConstraint {
 public:
  const char* name() const override { return "travel"; }

 protected:
  int rows_per_state(const NlpData&) const override { return 1; }
  int local_vars(int* v) const override {
    v[0] = kX;
    v[1] = kY;
    v[2] = kTheta;
    v[3] = kV;
    return 4;
  }
  void row_bounds(const NlpData& d, int, int, double* lo, double* hi) const override {
    *lo = -kInf;
    *hi = d.travel_limited ? d.travel_limit_s : kInf;
  }
  double local(const Evaluation& e, int i, int, int level, double* g, double* H) const override {
    const Projection& p = e.ref[i - 1];
    const double lf = e.data->vehicle.wheelbase + e.data->vehicle.front_overhang();
    const double phi = e.x[var_index(i, kTheta)] - p.heading;
    const double c = std::cos(phi), s = std::sin(phi);
    const double cv = i == e.data->n - 1 ? e.data->travel_stop_coef : 0.0;
    const double v = e.x[var_index(i, kV)];
    if (level >= 1) {
      g[0] = p.s_grad[0] + lf * s * p.heading_grad[0];
      g[1] = p.s_grad[1] + lf * s * p.heading_grad[1];
      g[2] = -lf * s;
      g[3] = 2.0 * cv * v;
      if (level >= 2) {
        // Row-major 4 x 4 over (x, y, theta, v).
        const double hx = p.heading_grad[0], hy = p.heading_grad[1];
        H[0] = p.s_hess[0] - lf * c * hx * hx + lf * s * p.heading_hess[0];
        H[1] = H[4] = p.s_hess[1] - lf * c * hx * hy + lf * s * p.heading_hess[1];
        H[5] = p.s_hess[2] - lf * c * hy * hy + lf * s * p.heading_hess[2];
        H[2] = H[8] = lf * c * hx;
        H[6] = H[9] = lf * c * hy;
        H[10] = -lf * c;
        H[15] = 2.0 * cv;
      }
    }
    return p.s + lf * c + cv * v * v;
  }
};

// ---------------------------------------------------------------------------------------------
// X_i - X_{i-1} - Delta X(state_{i-1}, controls_i) = 0 for X in (x, y, theta, kappa, v, a).
class DynamicsConstraints final : public ConstraintSet {
 public:
  const char* name() const override { return "dynamics"; }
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

std::vector<std::unique_ptr<ConstraintSet>> make_constraint_sets() {
  std::vector<std::unique_ptr<ConstraintSet>> c;
  c.push_back(std::make_unique<DynamicsConstraints>());
  c.push_back(std::make_unique<CorridorConstraints>());
  c.push_back(std::make_unique<CentriAccConstraint>());
  c.push_back(std::make_unique<CentriJerkConstraint>());
  c.push_back(std::make_unique<HeadingConstraint>());
  c.push_back(std::make_unique<TravelConstraint>());
  c.push_back(make_moving_obstacle_constraints());
  return c;
}

// ---------------------------------------------------------------------------------------------
Evaluation::Evaluation(const NlpData& d) : data(&d) {
  ref.resize(std::max(0, d.n - 1));
  cos_theta.resize(ref.size());
  sin_theta.resize(ref.size());
  left.resize(std::max(0, d.n - 1) * d.num_circles());
  right.resize(left.size());
}

void Evaluation::update(const double* x_new) {
  x = x_new;
  const auto t0 = std::chrono::steady_clock::now();
  const NlpData& d = *data;
  const int nc = d.num_circles();
  // Each projection starts its search at the previous point's segment (Ipopt's iterates move
  // little): the result is the same, the search shorter.
  for (int i = 1; i < d.n; ++i) {
    const double* b = x + var_index(i, 0);
    Projection& pr = ref[i - 1];
    pr = d.reference->project({b[kX], b[kY]}, d.projection, pr.segment);
    const double c = std::cos(b[kTheta]), s = std::sin(b[kTheta]);
    cos_theta[i - 1] = c;
    sin_theta[i - 1] = s;
    for (int k = 0; k < nc; ++k) {
      const double o = d.circles.offsets[k];
      const Point2 centre{b[kX] + o * c, b[kY] + o * s};
      Projection& pl = left[(i - 1) * nc + k];
      Projection& pq = right[(i - 1) * nc + k];
      pl = d.left->project(centre, d.projection, pl.segment);
      pq = d.right->project(centre, d.projection, pq.segment);
    }
  }
  projection_ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

State Evaluation::state(int i) const {
  if (i == 0) return data->start;
  const double* b = x + var_index(i, 0);
  return {b[kX], b[kY], b[kTheta], b[kKappa], b[kV], b[kA]};
}

Control Evaluation::control(int i) const {
  const double* b = x + var_index(i, 0);
  return {b[kJ], b[kDkappa]};
}

// ---------------------------------------------------------------------------------------------
TrajectoryNlp::TrajectoryNlp(NlpData data)
    : data_(std::move(data)),
      costs_(make_cost_terms()),
      cons_(make_constraint_sets()),
      eval_(data_) {
  if (data_.n < 2) throw std::invalid_argument("n: needs at least two states");
  if (data_.reference == nullptr || data_.left == nullptr || data_.right == nullptr) {
    throw std::invalid_argument("corridor: polylines missing");
  }
  // Constraint rows and Jacobian.
  std::vector<JacEntry> jac;
  for (const auto& c : cons_) {
    con_offset_.push_back(m_);
    con_jac_offset_.push_back(static_cast<int>(jac_rows_.size()));
    jac.clear();
    c->jacobian_pattern(data_, jac);
    for (const auto& e : jac) {
      jac_rows_.push_back(m_ + e.row);
      jac_cols_.push_back(e.col);
    }
    m_ += c->rows(data_);
  }
  if (static_cast<int>(data_.corridor_lower.size()) != (data_.n - 1) * 2 * data_.num_circles()) {
    throw std::invalid_argument("corridor_lower: wrong size");
  }
  // Hessian: union of all declared entries; each block keeps a map to the global slots.
  std::vector<std::vector<HessEntry>> pats;
  for (const auto& c : costs_) {
    pats.emplace_back();
    c->hessian_pattern(data_, pats.back());
  }
  for (const auto& c : cons_) {
    pats.emplace_back();
    c->hessian_pattern(data_, pats.back());
  }
  // Slots in (row, col) order; a sorted vector rather than a map (a new NLP per cold start).
  std::vector<std::pair<int, int>> slot;
  for (const auto& p : pats) {
    for (const auto& e : p) slot.emplace_back(e.row, e.col);
  }
  std::sort(slot.begin(), slot.end());
  slot.erase(std::unique(slot.begin(), slot.end()), slot.end());
  for (const auto& [row, col] : slot) {
    hess_rows_.push_back(row);
    hess_cols_.push_back(col);
  }
  size_t max_block = 0;
  for (size_t b = 0; b < pats.size(); ++b) {
    std::vector<int> map;
    map.reserve(pats[b].size());
    for (const auto& e : pats[b]) {
      const auto it = std::lower_bound(slot.begin(), slot.end(), std::make_pair(e.row, e.col));
      map.push_back(static_cast<int>(it - slot.begin()));
    }
    max_block = std::max(max_block, map.size());
    if (b < costs_.size())
      cost_hess_map_.push_back(std::move(map));
    else
      con_hess_map_.push_back(std::move(map));
  }
  scratch_.resize(max_block);
  g_tmp_.resize(m_);
  glo_.resize(m_);
  ghi_.resize(m_);
  constraint_bounds(glo_.data(), ghi_.data());
  xlo_.resize(num_vars());
  xhi_.resize(num_vars());
  variable_bounds(xlo_.data(), xhi_.data());
}

void TrajectoryNlp::reset_data(NlpData data) {
  if (data.n != data_.n || data.num_circles() != data_.num_circles() ||
      data.corridor_lower.size() != data_.corridor_lower.size() ||
      data.num_obstacles() != data_.num_obstacles()) {
    throw std::invalid_argument("reset_data: structure differs");
  }
  data_ = std::move(data);
  eval_.data = &data_;
  constraint_bounds(glo_.data(), ghi_.data());
  variable_bounds(xlo_.data(), xhi_.data());
}

void TrajectoryNlp::variable_bounds(double* lo, double* hi) const {
  const Limits& l = data_.limits;
  const double kmax = l.kappa_max(data_.vehicle), dkmax = l.dkappa_max(data_.vehicle);
  for (int i = 1; i < data_.n; ++i) {
    double* bl = lo + var_index(i, 0);
    double* bh = hi + var_index(i, 0);
    bl[kX] = bl[kY] = bl[kTheta] = -kInf;
    bh[kX] = bh[kY] = bh[kTheta] = kInf;
    bl[kKappa] = -kmax;
    bh[kKappa] = kmax;
    bl[kV] = 0.0;
    bh[kV] = kInf;
    bl[kA] = l.a_min;
    bh[kA] = l.a_max;
    bl[kJ] = l.j_min;
    bh[kJ] = l.j_max;
    bl[kDkappa] = -dkmax;
    bh[kDkappa] = dkmax;
  }
}

void TrajectoryNlp::constraint_bounds(double* lo, double* hi) const {
  for (size_t c = 0; c < cons_.size(); ++c) {
    cons_[c]->bounds(data_, lo + con_offset_[c], hi + con_offset_[c]);
  }
}

int TrajectoryNlp::constraint_offset(const std::string& name) const {
  for (size_t c = 0; c < cons_.size(); ++c) {
    if (name == cons_[c]->name()) return con_offset_[c];
  }
  return -1;
}

void TrajectoryNlp::set_x(const double* x) {
  eval_.update(x);
  g_valid_ = false;
}

double TrajectoryNlp::objective() {
  double f = 0.0;
  for (const auto& c : costs_) f += c->value(eval_);
  return f;
}

void TrajectoryNlp::objective_gradient(double* grad) {
  std::fill(grad, grad + num_vars(), 0.0);
  for (const auto& c : costs_) c->add_gradient(eval_, grad);
}

const std::vector<double>& TrajectoryNlp::constraint_values() {
  if (!g_valid_) {
    for (size_t c = 0; c < cons_.size(); ++c)
      cons_[c]->values(eval_, g_tmp_.data() + con_offset_[c]);
    g_valid_ = true;
  }
  return g_tmp_;
}

void TrajectoryNlp::constraints(double* g) {
  const auto& v = constraint_values();
  std::copy(v.begin(), v.end(), g);
}

void TrajectoryNlp::jacobian(double* values) {
  for (size_t c = 0; c < cons_.size(); ++c) {
    cons_[c]->fill_jacobian(eval_, values + con_jac_offset_[c]);
  }
}

void TrajectoryNlp::hessian(double obj_factor, const double* lambda, double* values) {
  std::fill(values, values + hessian_nnz(), 0.0);
  for (size_t c = 0; c < costs_.size(); ++c) {
    costs_[c]->fill_hessian(eval_, obj_factor, scratch_.data());
    const auto& map = cost_hess_map_[c];
    for (size_t k = 0; k < map.size(); ++k) values[map[k]] += scratch_[k];
  }
  for (size_t c = 0; c < cons_.size(); ++c) {
    cons_[c]->fill_hessian(eval_, lambda + con_offset_[c], scratch_.data());
    const auto& map = con_hess_map_[c];
    for (size_t k = 0; k < map.size(); ++k) values[map[k]] += scratch_[k];
  }
}

double TrajectoryNlp::max_violation() {
  constraint_values();
  double v = 0.0;
  for (int r = 0; r < m_; ++r) {
    v = std::max(v, glo_[r] - g_tmp_[r]);
    v = std::max(v, g_tmp_[r] - ghi_[r]);
    if (!std::isfinite(g_tmp_[r])) return INFINITY;
  }
  for (int k = 0; k < num_vars(); ++k) {
    v = std::max(v, xlo_[k] - eval_.x[k]);
    v = std::max(v, eval_.x[k] - xhi_[k]);
  }
  return v;
}

std::vector<TrajectoryNlp::Violation> TrajectoryNlp::worst_violations(int top) {
  constraint_values();
  std::vector<std::pair<double, int>> rows;  // (amount, row); rows >= m_ are variable bounds
  for (int r = 0; r < m_; ++r) {
    const double v = std::max(glo_[r] - g_tmp_[r], g_tmp_[r] - ghi_[r]);
    if (v > 0.0 || !std::isfinite(g_tmp_[r])) rows.push_back({std::isfinite(v) ? v : INFINITY, r});
  }
  for (int k = 0; k < num_vars(); ++k) {
    const double v = std::max(xlo_[k] - eval_.x[k], eval_.x[k] - xhi_[k]);
    if (v > 0.0) rows.push_back({v, m_ + k});
  }
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  static const char* kVarNames[] = {"x", "y", "theta", "kappa", "v", "a", "j", "dkappa"};
  std::vector<Violation> out;
  const int nc = data_.num_circles();
  for (const auto& [amount, row] : rows) {
    if (static_cast<int>(out.size()) >= top) break;
    std::ostringstream os;
    if (row >= m_) {
      const int k = row - m_;
      os << "bound on " << kVarNames[k % kBlockSize] << " of state " << k / kBlockSize + 1;
    } else {
      size_t c = 0;
      while (c + 1 < cons_.size() && con_offset_[c + 1] <= row) ++c;
      const int local = row - con_offset_[c];
      const std::string name = cons_[c]->name();
      os << name << ": ";
      if (name == "corridor") {
        os << "state " << local / (2 * nc) + 1 << " circle " << (local % (2 * nc)) / 2 << " "
           << (local % 2 == 0 ? "left" : "right") << " boundary";
      } else if (name == kMovingObstacleSet && data_.num_obstacles() > 0) {
        const int per_state = data_.num_obstacles() * nc;
        const int q = local % per_state;
        os << "state " << local / per_state + 1 << " circle " << q % nc << " against "
           << data_.obstacles[q / nc].id;
      } else {
        os << "row " << local;
      }
    }
    out.push_back({os.str(), amount});
  }
  return out;
}

}  // namespace planner
