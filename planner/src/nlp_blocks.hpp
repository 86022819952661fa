#pragma once
// Building blocks shared by the NLP's cost terms and constraint families (nlp_costs.cpp,
// nlp_constraints.cpp, nlp_dynamics.cpp) and the factories that nlp.cpp assembles. Internal to
// the planner library.

#include <algorithm>
#include <memory>
#include <vector>

#include "planner/nlp.hpp"

namespace planner {
namespace nlp_detail {

inline constexpr double kInf = 2e19;  // beyond Ipopt's nlp_{lower,upper}_bound_inf
inline constexpr int kMaxLocal = 8;

// Derivatives of sigma * f(centre) in (x, y, theta) of a state, where the collision circle's centre
// is (x + o cos theta, y + o sin theta) and f has gradient `grad` and Hessian `hess` (xx, xy, yy)
// in the centre: level 1 fills g (3), level 2 also H (row-major 3 x 3). The corridor's and the
// moving obstacles' clearances.
inline void circle_chain(double sigma, const double* grad, const double* hess, double o, double cth,
                         double sth, int level, double* g, double* H) {
  if (level < 1) return;
  const double ex = -o * sth, ey = o * cth;  // d centre / d theta
  g[0] = sigma * grad[0];
  g[1] = sigma * grad[1];
  g[2] = sigma * (grad[0] * ex + grad[1] * ey);
  if (level < 2) return;
  const double hxx = hess[0], hxy = hess[1], hyy = hess[2];
  const double hx_e = hxx * ex + hxy * ey, hy_e = hxy * ex + hyy * ey;
  const double dex = -o * cth, dey = -o * sth;  // d2 centre / d theta2
  H[0] = sigma * hxx;
  H[1] = H[3] = sigma * hxy;
  H[4] = sigma * hyy;
  H[2] = H[6] = sigma * hx_e;
  H[5] = H[7] = sigma * hy_e;
  H[8] = sigma * (ex * hx_e + ey * hy_e + grad[0] * dex + grad[1] * dey);
}

// Lower triangle of a dense local block over global indices g (skipping fixed variables).
inline void dense_pattern(const int* g, int m, std::vector<HessEntry>& out) {
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b <= a; ++b) {
      if (g[a] < 0 || g[b] < 0) continue;
      out.push_back({std::max(g[a], g[b]), std::min(g[a], g[b])});
    }
  }
}

// Writes scale * H (row-major m x m, symmetric) in dense_pattern's order; returns the end.
inline double* dense_values(const int* g, int m, const double* H, double scale, double* out) {
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b <= a; ++b) {
      if (g[a] < 0 || g[b] < 0) continue;
      *out++ = scale * H[a * m + b];
    }
  }
  return out;
}

// c = v^2 kappa over (kappa, v).
inline double centri_acc(const State& s, double* gc, double* Hc) {
  gc[0] = s.v * s.v;
  gc[1] = 2.0 * s.v * s.kappa;
  Hc[0] = 0.0;
  Hc[1] = Hc[2] = 2.0 * s.v;
  Hc[3] = 2.0 * s.kappa;
  return s.v * s.v * s.kappa;
}

// c = 2 v a kappa + v^2 dkappa over (kappa, v, a, dkappa).
inline double centri_jerk(const State& s, double dk, double* gc, double* Hc) {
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

// The constraint families, in the order make_constraint_sets() lists them.
std::unique_ptr<ConstraintSet> make_dynamics_constraints();
std::unique_ptr<ConstraintSet> make_corridor_constraints();
std::unique_ptr<ConstraintSet> make_centri_acc_constraint();
std::unique_ptr<ConstraintSet> make_centri_jerk_constraint();
std::unique_ptr<ConstraintSet> make_heading_constraint();
std::unique_ptr<ConstraintSet> make_travel_constraint();

}  // namespace nlp_detail
}  // namespace planner
