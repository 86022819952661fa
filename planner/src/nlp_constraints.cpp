// The inequality families: corridor clearance, centripetal acceleration and jerk, heading
// difference to the reference, travel limit.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "nlp_blocks.hpp"
#include "planner/nlp.hpp"

namespace planner {
namespace nlp_detail {
namespace {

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
    circle_chain(sigma, p.grad, p.hess, d.circles.offsets[c], e.cos_theta[i - 1],
                 e.sin_theta[i - 1], level, g, H);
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

}  // namespace

std::unique_ptr<ConstraintSet> make_corridor_constraints() {
  return std::make_unique<CorridorConstraints>();
}
std::unique_ptr<ConstraintSet> make_centri_acc_constraint() {
  return std::make_unique<CentriAccConstraint>();
}
std::unique_ptr<ConstraintSet> make_centri_jerk_constraint() {
  return std::make_unique<CentriJerkConstraint>();
}
std::unique_ptr<ConstraintSet> make_heading_constraint() {
  return std::make_unique<HeadingConstraint>();
}
std::unique_ptr<ConstraintSet> make_travel_constraint() {
  return std::make_unique<TravelConstraint>();
}

}  // namespace nlp_detail
}  // namespace planner
