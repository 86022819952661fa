// Every cost term's gradient and Hessian and every constraint family's Jacobian and Lagrangian
// Hessian against central finite differences, at seeded random points and multipliers.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>

#include "test_support.hpp"

namespace planner {
namespace {

using testing::make_fixture;

// Perturbs a trajectory guess so that no term sits at a special point (e.g. zero curvature).
std::vector<double> random_point(const std::vector<double>& base, std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sigma[kBlockSize] = {0.3, 0.3, 0.05, 0.01, 0.5, 0.3, 0.3, 0.01};
  std::vector<double> x = base;
  for (size_t k = 0; k < x.size(); ++k) x[k] += sigma[k % kBlockSize] * n01(rng);
  for (size_t k = kV; k < x.size(); k += kBlockSize) x[k] = std::abs(x[k]) + 0.5;
  return x;
}

double step_for(double v) { return 1e-6 * std::max(1.0, std::abs(v)); }

// Dense lower-triangle comparison helper: H(row, col) from the declared pattern and values.
std::vector<double> densify(const std::vector<HessEntry>& pat, const std::vector<double>& val,
                            int n) {
  std::vector<double> H(static_cast<size_t>(n) * n, 0.0);
  for (size_t k = 0; k < pat.size(); ++k) {
    H[pat[k].row * n + pat[k].col] += val[k];
    if (pat[k].row != pat[k].col) H[pat[k].col * n + pat[k].row] += val[k];
  }
  return H;
}

struct Case {
  std::string problem;
  bool travel;
  int circles = 2;  ///< SolverOptions::num_circles
};

class Derivatives : public ::testing::TestWithParam<Case> {};

TEST_P(Derivatives, CostTermsMatchFiniteDifferences) {
  auto f = make_fixture(builtin_problem(GetParam().problem).problem, GetParam().travel,
                        GetParam().circles);
  const NlpData& d = f.nlp->data();
  const int n = d.num_vars();
  std::mt19937 rng(42);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> x = random_point(f.guess, rng);
    Evaluation e(d), ep(d), em(d);
    e.update(x.data());
    for (const auto& term : f.nlp->cost_terms()) {
      SCOPED_TRACE(term->name());
      std::vector<double> g(n, 0.0);
      term->add_gradient(e, g.data());
      std::vector<HessEntry> pat;
      term->hessian_pattern(d, pat);
      std::vector<double> hv(pat.size());
      term->fill_hessian(e, 1.0, hv.data());
      const std::vector<double> H = densify(pat, hv, n);
      double gscale = 1.0;
      for (double v : g) gscale = std::max(gscale, std::abs(v));
      for (int k = 0; k < n; ++k) {
        const double h = step_for(x[k]);
        std::vector<double> xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        ep.update(xp.data());
        em.update(xm.data());
        const double fd = (term->value(ep) - term->value(em)) / (2 * h);
        ASSERT_NEAR(g[k], fd, 1e-6 * gscale) << "gradient, variable " << k;
        std::vector<double> gp(n, 0.0), gm(n, 0.0);
        term->add_gradient(ep, gp.data());
        term->add_gradient(em, gm.data());
        for (int r = 0; r < n; ++r) {
          const double fdh = (gp[r] - gm[r]) / (2 * h);
          ASSERT_NEAR(H[r * n + k], fdh, 1e-5 * std::max(1.0, std::abs(fdh)))
              << "Hessian (" << r << ", " << k << ")";
        }
      }
    }
  }
}

TEST_P(Derivatives, ConstraintsMatchFiniteDifferences) {
  auto f = make_fixture(builtin_problem(GetParam().problem).problem, GetParam().travel,
                        GetParam().circles);
  const NlpData& d = f.nlp->data();
  const int n = d.num_vars();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u11(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> x = random_point(f.guess, rng);
    Evaluation e(d), ep(d), em(d);
    e.update(x.data());
    for (const auto& set : f.nlp->constraint_sets()) {
      SCOPED_TRACE(set->name());
      const int m = set->rows(d);
      std::vector<JacEntry> jp;
      set->jacobian_pattern(d, jp);
      std::vector<double> jv(jp.size());
      set->fill_jacobian(e, jv.data());
      std::vector<double> J(static_cast<size_t>(m) * n, 0.0);
      for (size_t q = 0; q < jp.size(); ++q) J[jp[q].row * n + jp[q].col] += jv[q];
      std::vector<double> lambda(m);
      for (double& l : lambda) l = u11(rng);
      std::vector<HessEntry> hp;
      set->hessian_pattern(d, hp);
      std::vector<double> hv(hp.size());
      set->fill_hessian(e, lambda.data(), hv.data());
      const std::vector<double> H = densify(hp, hv, n);
      for (int k = 0; k < n; ++k) {
        const double h = step_for(x[k]);
        std::vector<double> xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        ep.update(xp.data());
        em.update(xm.data());
        std::vector<double> gp(m), gm(m);
        set->values(ep, gp.data());
        set->values(em, gm.data());
        for (int r = 0; r < m; ++r) {
          const double fd = (gp[r] - gm[r]) / (2 * h);
          ASSERT_NEAR(J[r * n + k], fd, 1e-6 * std::max(1.0, std::abs(fd)))
              << "Jacobian (" << r << ", " << k << ")";
        }
        // d/dx_k of lambda^T J(x), compared with column k of the Lagrangian Hessian.
        std::vector<double> jvp(jp.size()), jvm(jp.size());
        set->fill_jacobian(ep, jvp.data());
        set->fill_jacobian(em, jvm.data());
        std::vector<double> lp(n, 0.0), lm(n, 0.0);
        for (size_t q = 0; q < jp.size(); ++q) {
          lp[jp[q].col] += lambda[jp[q].row] * jvp[q];
          lm[jp[q].col] += lambda[jp[q].row] * jvm[q];
        }
        for (int r = 0; r < n; ++r) {
          const double fdh = (lp[r] - lm[r]) / (2 * h);
          ASSERT_NEAR(H[r * n + k], fdh, 1e-5 * std::max(1.0, std::abs(fdh)))
              << "Hessian (" << r << ", " << k << ")";
        }
      }
    }
  }
}

// The assembled NLP (global sparsity, scatter of every block) against finite differences of
// the assembled objective and constraints.
TEST_P(Derivatives, AssembledProblemMatchesFiniteDifferences) {
  auto f = make_fixture(builtin_problem(GetParam().problem).problem, GetParam().travel,
                        GetParam().circles);
  TrajectoryNlp& nlp = *f.nlp;
  const int n = nlp.num_vars(), m = nlp.num_constraints();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u11(-1.0, 1.0);
  std::vector<double> x = random_point(f.guess, rng);
  std::vector<double> lambda(m);
  for (double& l : lambda) l = u11(rng);
  const double sigma = 0.7;
  nlp.set_x(x.data());
  std::vector<double> hv(nlp.hessian_nnz());
  nlp.hessian(sigma, lambda.data(), hv.data());
  std::vector<double> H(static_cast<size_t>(n) * n, 0.0);
  for (int q = 0; q < nlp.hessian_nnz(); ++q) {
    const int r = nlp.hessian_rows()[q], c = nlp.hessian_cols()[q];
    ASSERT_GE(r, c);
    H[r * n + c] += hv[q];
    if (r != c) H[c * n + r] += hv[q];
  }
  auto lagrangian_gradient = [&](const std::vector<double>& xx) {
    nlp.set_x(xx.data());
    std::vector<double> g(n), jv(nlp.jacobian_nnz());
    nlp.objective_gradient(g.data());
    for (double& v : g) v *= sigma;
    nlp.jacobian(jv.data());
    for (int q = 0; q < nlp.jacobian_nnz(); ++q) {
      g[nlp.jacobian_cols()[q]] += lambda[nlp.jacobian_rows()[q]] * jv[q];
    }
    return g;
  };
  for (int k = 0; k < n; ++k) {
    const double h = step_for(x[k]);
    std::vector<double> xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const auto gp = lagrangian_gradient(xp), gm = lagrangian_gradient(xm);
    for (int r = 0; r < n; ++r) {
      const double fdh = (gp[r] - gm[r]) / (2 * h);
      ASSERT_NEAR(H[r * n + k], fdh, 1e-5 * std::max(1.0, std::abs(fdh)))
          << "Hessian (" << r << ", " << k << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Problems, Derivatives,
    ::testing::Values(Case{"fig5_obstacle", false}, Case{"s_curve", true}, Case{"u_turn", true},
                      Case{"narrow_passage", false}, Case{"yield_oncoming", false},
                      // More circles: more corridor and obstacle rows.
                      Case{"narrow_passage", false, 3}, Case{"yield_oncoming", false, 3},
                      Case{"s_curve", true, 4}, Case{"narrow_passage", false, 4},
                      Case{"yield_oncoming", false, 4}),
    [](const auto& info) {
      return info.param.problem + "_" + std::to_string(info.param.circles) + "_circles";
    });

}  // namespace
}  // namespace planner

namespace planner {
namespace {

// The values themselves, against the paper's formulas written out here: on the Fig. 5 road (the
// reference is the x axis, the left boundary the line y = 5.25, the right one y = -1.75 away from
// the obstacle), the signed distance to the reference is y, its heading 0 and its arc length x.
TEST(Values, ObjectiveAndConstraintsFollowThePapersFormulas) {
  auto f = make_fixture(builtin_problem("fig5_obstacle").problem, false);
  const NlpData& d = f.nlp->data();
  const Weights& w = d.weights;
  const int n = d.n;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<double> x = random_point(f.guess, rng);
    auto st = [&](int i) {
      if (i == 0) return d.start;
      const double* b = x.data() + var_index(i, 0);
      return State{b[kX], b[kY], b[kTheta], b[kKappa], b[kV], b[kA]};
    };
    auto ctl = [&](int i) { return Control{x[var_index(i, kJ)], x[var_index(i, kDkappa)]}; };
    auto pseudo_huber = [](double r, double delta) {
      return delta * delta * (std::sqrt(1.0 + (r / delta) * (r / delta)) - 1.0);
    };
    std::map<std::string, double> want;
    for (int i = 1; i < n; ++i) {
      const State s = st(i);
      const Control u = ctl(i);
      want["centri_acc"] += w.centri_acc * std::pow(s.v * s.v * s.kappa, 2);
      want["centri_jerk"] +=
          w.centri_jerk * std::pow(2 * s.v * s.a * s.kappa + s.v * s.v * u.dkappa, 2);
      want["dkappa"] += w.dkappa * u.dkappa * u.dkappa;
      want["jerk"] += w.jerk * u.j * u.j;
      want["lat_distance"] += w.lat * pseudo_huber(s.y, w.huber_lat);
      want["speed"] += w.speed * pseudo_huber(s.v - d.target_speed, w.huber_speed);
    }
    Evaluation e(d);
    e.update(x.data());
    int checked = 0;
    for (const auto& term : f.nlp->cost_terms()) {
      if (!want.count(term->name())) continue;
      EXPECT_NEAR(term->value(e), want[term->name()], 1e-9 * std::max(1.0, want[term->name()]))
          << term->name();
      ++checked;
    }
    EXPECT_EQ(checked, 6);

    f.nlp->set_x(x.data());
    std::vector<double> g(f.nlp->num_constraints());
    f.nlp->constraints(g.data());
    const ConstraintBlock *dyn_b = f.nlp->constraint_block("dynamics"),
                          *cor_b = f.nlp->constraint_block("corridor"),
                          *ca_b = f.nlp->constraint_block("centri_acc"),
                          *cj_b = f.nlp->constraint_block("centri_jerk"),
                          *hd_b = f.nlp->constraint_block("heading"),
                          *tr_b = f.nlp->constraint_block("travel");
    ASSERT_TRUE(dyn_b && cor_b && ca_b && cj_b && hd_b && tr_b);
    const int dyn = dyn_b->offset, cor = cor_b->offset, ca = ca_b->offset, cj = cj_b->offset,
              hd = hd_b->offset, tr = tr_b->offset;
    const double dt = d.dt, lf = d.vehicle.wheelbase + d.vehicle.front_overhang();
    const int nc = d.num_circles();
    for (int i = 1; i < n; ++i) {
      const State s0 = st(i - 1), s1 = st(i);
      const Control u = ctl(i);
      // The paper's closed forms for a, v, kappa, theta; x and y by RK4 on theta(t), v(t).
      const double k0 = s0.kappa, v0 = s0.v, a0 = s0.a, j = u.j, dk = u.dkappa;
      const double da = j * dt, dv = a0 * dt + 0.5 * j * dt * dt, dkap = dk * dt;
      const double dth = k0 * v0 * dt + 0.5 * (k0 * a0 + v0 * dk) * dt * dt +
                         (0.5 * k0 * j + a0 * dk) * dt * dt * dt / 3.0 +
                         dk * j * std::pow(dt, 4) / 8.0;
      auto theta_at = [&](double t) {
        return s0.theta + k0 * v0 * t + 0.5 * (k0 * a0 + v0 * dk) * t * t +
               (0.5 * k0 * j + a0 * dk) * t * t * t / 3.0 + dk * j * std::pow(t, 4) / 8.0;
      };
      auto speed_at = [&](double t) { return v0 + a0 * t + 0.5 * j * t * t; };
      double dx = 0, dy = 0;
      const int steps = 200;
      const double h = dt / steps;
      for (int q = 0; q < steps; ++q) {
        const double t = q * h;
        auto fx = [&](double tt) { return speed_at(tt) * std::cos(theta_at(tt)); };
        auto fy = [&](double tt) { return speed_at(tt) * std::sin(theta_at(tt)); };
        dx += h / 6 * (fx(t) + 4 * fx(t + h / 2) + fx(t + h));
        dy += h / 6 * (fy(t) + 4 * fy(t + h / 2) + fy(t + h));
      }
      const double* r = g.data() + dyn + 6 * (i - 1);
      SCOPED_TRACE("state " + std::to_string(i));
      // 1e-8 (was 1e-9 with 10 nodes): the default 2-node quadrature's own error per step,
      // 1.5e-9 m at these points (tests/planner/test_kinematics.cpp bounds it over a horizon).
      EXPECT_NEAR(r[0], s1.x - s0.x - dx, 1e-8);
      EXPECT_NEAR(r[1], s1.y - s0.y - dy, 1e-8);
      EXPECT_NEAR(r[2], s1.theta - s0.theta - dth, 1e-12);
      EXPECT_NEAR(r[3], s1.kappa - s0.kappa - dkap, 1e-12);
      EXPECT_NEAR(r[4], s1.v - s0.v - dv, 1e-12);
      EXPECT_NEAR(r[5], s1.a - s0.a - da, 1e-12);
      EXPECT_NEAR(g[ca + i - 1], s1.v * s1.v * s1.kappa, 1e-12);
      EXPECT_NEAR(g[cj + i - 1], 2 * s1.v * s1.a * s1.kappa + s1.v * s1.v * dk, 1e-12);
      EXPECT_NEAR(g[hd + i - 1], s1.theta, 1e-9);
      const double stop = i == n - 1 ? d.travel_stop_coef * s1.v * s1.v : 0.0;
      EXPECT_NEAR(g[tr + i - 1], s1.x + lf * std::cos(s1.theta) + stop, 1e-9);
      for (int c = 0; c < nc; ++c) {
        const double o = d.circles.offsets[c];
        const double cx = s1.x + o * std::cos(s1.theta), cy = s1.y + o * std::sin(s1.theta);
        // Clearance: distance from the boundary towards the corridor.
        EXPECT_NEAR(g[cor + (i - 1) * 2 * nc + 2 * c], 5.25 - cy, 1e-9) << "left, circle " << c;
        const bool clear_of_obstacle = cx < 15.0 || cx > 30.0;
        if (clear_of_obstacle && cy > -1.75) {
          EXPECT_NEAR(g[cor + (i - 1) * 2 * nc + 2 * c + 1], cy + 1.75, 1e-9)
              << "right, circle " << c;
        }
      }
    }
  }
}

}  // namespace
}  // namespace planner

namespace planner {
namespace {

// The block table recorded when the NLP is built tiles the rows in the families' order, each
// block as long as its family says; the equality rows (equal bounds, as Ipopt counts them) are
// the dynamics' 6 per step, wherever their block stands.
TEST(ConstraintBlocks, TileTheRowsAndLocateEachFamily) {
  auto f = testing::make_fixture(builtin_problem("yield_oncoming").problem, true);
  const TrajectoryNlp& nlp = *f.nlp;
  const NlpData& d = nlp.data();
  ASSERT_EQ(nlp.constraint_blocks().size(), nlp.constraint_sets().size());
  int next = 0;
  for (size_t b = 0; b < nlp.constraint_blocks().size(); ++b) {
    const ConstraintBlock& block = nlp.constraint_blocks()[b];
    EXPECT_EQ(block.set, nlp.constraint_sets()[b].get());
    EXPECT_EQ(block.offset, next);
    EXPECT_EQ(block.rows, block.set->rows(d));
    EXPECT_EQ(nlp.constraint_block(block.set->name()), &block);
    next += block.rows;
  }
  EXPECT_EQ(next, nlp.num_constraints());
  EXPECT_EQ(nlp.constraint_block("no_such_family"), nullptr);
  ASSERT_NE(nlp.constraint_block(kDynamicsSet), nullptr);
  EXPECT_EQ(nlp.constraint_block(kDynamicsSet)->rows, 6 * (d.n - 1));
  EXPECT_EQ(nlp.num_equality_rows(), 6 * (d.n - 1));
  ASSERT_GT(d.num_obstacles(), 0);
  EXPECT_EQ(nlp.constraint_block(kMovingObstacleSet)->rows,
            (d.n - 1) * d.num_circles() * d.num_obstacles());
  EXPECT_EQ(nlp.constraint_block("corridor")->rows, (d.n - 1) * 2 * d.num_circles());
}

}  // namespace
}  // namespace planner
