// Time-indexed obstacle constraints (the paper's outlook): distance of each collision circle to
// a predicted box, with exact first and second derivatives through the circle's centre.

#include "moving_obstacles.hpp"

#include <algorithm>
#include <cmath>

#include "nlp_blocks.hpp"
#include "planner/box_distance.hpp"
#include "planner/kinematics.hpp"

namespace planner {
namespace {

class MovingObstacleConstraints final : public nlp_detail::StateConstraint {
 public:
  const char* name() const override { return kMovingObstacleSet; }
  // Without obstacles, no Hessian entries either (the KKT matrix stays as without this family).
  void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const override {
    if (per_state(d) > 0) StateConstraint::hessian_pattern(d, out);
  }
  void fill_hessian(const Evaluation& e, const double* lambda, double* values) const override {
    if (per_state(*e.data) > 0) StateConstraint::fill_hessian(e, lambda, values);
  }

 protected:
  int rows_per_state(const NlpData& d) const override { return per_state(d); }
  int local_vars(int* v) const override {
    v[0] = kX;
    v[1] = kY;
    v[2] = kTheta;
    return 3;
  }
  void row_bounds(const NlpData& d, int i, int r, double* lo, double* hi) const override {
    *lo = d.obstacle_lower[(i - 1) * per_state(d) + r];
    *hi = nlp_detail::kInf;
  }
  double local(const Evaluation& e, int i, int r, int level, double* g, double* H) const override {
    return clearance_row(e, i, r, level, g, H);
  }

 private:
  static int per_state(const NlpData& d) { return d.num_obstacles() * d.num_circles(); }

  // Row r of state i: circle r % nc against obstacle r / nc, its distance from Evaluation::update.
  // level 1 fills g (d/d(x, y, theta)), level 2 also H (row-major 3 x 3).
  static double clearance_row(const Evaluation& e, int i, int r, int level, double* g, double* H) {
    const NlpData& d = *e.data;
    const BoxDistance& bd = e.obstacle[(i - 1) * per_state(d) + r];
    nlp_detail::circle_chain(1.0, bd.grad, bd.hess, d.circles.offsets[r % d.num_circles()],
                             e.cos_theta[i - 1], e.sin_theta[i - 1], level, g, H);
    return bd.dist;
  }
};

// Clearance of each circle of state st from each obstacle's box at state index i.
double clearance(const NlpData& d, const State& st, int circle, const PredictedBox& box) {
  const double o = d.circles.offsets[circle];
  return box_distance({st.x + o * std::cos(st.theta), st.y + o * std::sin(st.theta)}, box).dist;
}

}  // namespace

std::unique_ptr<ConstraintSet> make_moving_obstacle_constraints() {
  return std::make_unique<MovingObstacleConstraints>();
}

void set_obstacle_bounds(const PlanningProblem& p, int quadrature_order, double recovery_rate,
                         NlpData* d) {
  d->obstacles = p.moving_obstacles;
  const int n = d->n, nc = d->num_circles(), nk = d->num_obstacles();
  const double R = d->circles.radius;
  d->obstacle_lower.assign(static_cast<size_t>((n - 1) * nc * nk), R);
  if (nk == 0 || n < 2) return;
  // Where the circles will be after the first step whatever the controls.
  const State s1 = integrate_step(d->start, Control{0.0, 0.0}, d->dt, quadrature_order);
  constexpr double kStartBand = 0.02;  // [m], as the corridor's
  for (int k = 0; k < nk; ++k) {
    const MovingObstacle& ob = d->obstacles[k];
    for (int c = 0; c < nc; ++c) {
      const double now = clearance(*d, d->start, c, ob.boxes[0]);
      const double next = clearance(*d, s1, c, ob.boxes[1]);
      const double def = R - std::min(now, next) + kStartBand;
      if (def <= 0.0) continue;
      // The allowed deficit fades out along a smootherstep, as the corridor's start band.
      const double t_rec = std::clamp(def / recovery_rate + 1.5, 2.0, 0.8 * p.horizon);
      for (int i = 1; i < n; ++i) {
        const double u = std::min(1.0, i * d->dt / t_rec);
        const double fade = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
        d->obstacle_lower[(i - 1) * nc * nk + k * nc + c] = R - def * (1.0 - fade);
      }
    }
  }
}

int first_obstacle_conflict(const NlpData& d, const std::vector<State>& states, double tolerance) {
  const int nc = d.num_circles(), nk = d.num_obstacles();
  const int n = std::min(d.n, static_cast<int>(states.size()));
  for (int i = 1; i < n; ++i) {
    for (int k = 0; k < nk; ++k) {
      for (int c = 0; c < nc; ++c) {
        const double lower = d.obstacle_lower[(i - 1) * nc * nk + k * nc + c];
        if (clearance(d, states[i], c, d.obstacles[k].boxes[i]) < lower - tolerance) return i;
      }
    }
  }
  return -1;
}

namespace {

// Is there no room for circle c of st beside obstacle box b: every lateral shift (along the
// reference's normal) that the corridor allows brings the circle closer than its bound?
bool blocked_beside(const NlpData& d, const State& st, int c, int row, const PredictedBox& b,
                    double lower) {
  const int nc = d.num_circles();
  const double o = d.circles.offsets[c];
  const Point2 p{st.x + o * std::cos(st.theta), st.y + o * std::sin(st.theta)};
  const Projection ref = d.reference->project(p, d.projection);
  const double tx = std::cos(ref.heading), ty = std::sin(ref.heading);
  // The corridor's room for the circle's shift u (left positive), from both sides' clearances.
  const double u_hi =
      -d.left->project(p, d.projection).dist - d.corridor_lower[row * 2 * nc + 2 * c];
  const double u_lo =
      d.corridor_lower[row * 2 * nc + 2 * c + 1] - d.right->project(p, d.projection).dist;
  if (u_lo > u_hi) return false;  // a narrowing of the corridor itself, not the obstacle's
  // The box's extent in the frame of the reference at p.
  const double cb = std::cos(b.heading), sb = std::sin(b.heading);
  double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
  for (const double fl : {-0.5, 0.5}) {
    for (const double fw : {-0.5, 0.5}) {
      const double x = b.x + fl * b.length * cb - fw * b.width * sb - p.x;
      const double y = b.y + fl * b.length * sb + fw * b.width * cb - p.y;
      const double along = x * tx + y * ty, across = -x * ty + y * tx;
      a_min = std::min(a_min, along);
      a_max = std::max(a_max, along);
      b_min = std::min(b_min, across);
      b_max = std::max(b_max, across);
    }
  }
  if (a_min > lower || a_max < -lower) return false;  // not beside the circle
  return u_lo >= b_min - lower && u_hi <= b_max + lower;
}

}  // namespace

int first_room_conflict(const NlpData& d, const std::vector<State>& states) {
  const int nc = d.num_circles(), nk = d.num_obstacles();
  const int n = std::min(d.n, static_cast<int>(states.size()));
  for (int i = 1; i < n; ++i) {
    for (int k = 0; k < nk; ++k) {
      for (int c = 0; c < nc; ++c) {
        const double lower = d.obstacle_lower[(i - 1) * nc * nk + k * nc + c];
        if (clearance(d, states[i], c, d.obstacles[k].boxes[i]) < lower - 0.05 ||
            blocked_beside(d, states[i], c, i - 1, d.obstacles[k].boxes[i], lower))
          return i;
      }
    }
  }
  return -1;
}

Trajectory yielding_guess(const NlpData& d, double travel_s,
                          const std::function<Trajectory(double)>& rollout) {
  constexpr int kAttempts = 6;
  Trajectory guess = rollout(travel_s);
  const double lf = d.vehicle.wheelbase + d.vehicle.front_overhang();
  // Short of the first conflict by 1 m, then 2, 4, ... (a car stopped at the limit may still
  // stand where the obstacle passes it with no room).
  double gap = 1.0;
  for (int attempt = 0; attempt < kAttempts && d.num_obstacles() > 0; ++attempt, gap *= 2.0) {
    const int i = first_room_conflict(d, guess.states);
    if (i < 0 || static_cast<int>(guess.states.size()) != d.n) break;
    const State& at = guess.states[i];
    const double s_front = d.reference->project({at.x, at.y}, d.projection).s + lf;
    const double limit = s_front - gap;
    if (!(limit < travel_s)) break;
    travel_s = limit;
    guess = rollout(travel_s);
  }
  return guess;
}

}  // namespace planner
