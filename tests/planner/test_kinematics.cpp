// Gauss-Legendre quadrature and the step model against independent integrations.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "planner/initial_guess.hpp"
#include "planner/kinematics.hpp"
#include "planner/types.hpp"

namespace planner {
namespace {

TEST(GaussLegendre, IntegratesPolynomialsUpToDegree2NMinus1Exactly) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> c(-1.0, 1.0);
  for (int N = 1; N <= 12; ++N) {
    const GaussLegendre q = GaussLegendre::make(N);
    double wsum = 0.0;
    for (double w : q.weights) wsum += w;
    EXPECT_NEAR(wsum, 2.0, 1e-13);
    for (int deg = 0; deg <= 2 * N - 1; ++deg) {
      // integral of x^deg over [-1, 1]
      const double exact = deg % 2 == 1 ? 0.0 : 2.0 / (deg + 1);
      double sum = 0.0;
      for (int i = 0; i < N; ++i) sum += q.weights[i] * std::pow(q.nodes[i], deg);
      EXPECT_NEAR(sum, exact, 1e-13) << "N=" << N << " degree " << deg;
    }
    // Degree 2N is not integrated exactly (the rule is not trivially "exact for everything").
    const int deg = 2 * N;
    double sum = 0.0;
    for (int i = 0; i < N; ++i) sum += q.weights[i] * std::pow(q.nodes[i], deg);
    EXPECT_GT(std::abs(sum - 2.0 / (deg + 1)), 1e-11) << "N=" << N;
  }
}

TEST(GaussLegendre, RejectsBadOrders) {
  EXPECT_THROW(GaussLegendre::make(0), std::invalid_argument);
  EXPECT_THROW(GaussLegendre::make(65), std::invalid_argument);
}

// The continuous model x' = v cos th, y' = v sin th, th' = kappa v, kappa' = dk, v' = a, a' = j,
// integrated with classical RK4 at a fine step.
State rk4(State s, const Control& u, double h, int steps) {
  auto f = [&u](const State& x) {
    return State{
        x.v * std::cos(x.theta), x.v * std::sin(x.theta), x.kappa * x.v, u.dkappa, x.a, u.j};
  };
  auto add = [](const State& a, const State& b, double k) {
    return State{a.x + k * b.x,         a.y + k * b.y, a.theta + k * b.theta,
                 a.kappa + k * b.kappa, a.v + k * b.v, a.a + k * b.a};
  };
  const double dt = h / steps;
  for (int i = 0; i < steps; ++i) {
    const State k1 = f(s), k2 = f(add(s, k1, dt / 2)), k3 = f(add(s, k2, dt / 2)),
                k4 = f(add(s, k3, dt));
    s = {s.x + dt / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
         s.y + dt / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
         s.theta + dt / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta),
         s.kappa + dt / 6 * (k1.kappa + 2 * k2.kappa + 2 * k3.kappa + k4.kappa),
         s.v + dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
         s.a + dt / 6 * (k1.a + 2 * k2.a + 2 * k3.a + k4.a)};
  }
  return s;
}

TEST(StepModel, MatchesFineNumericalIntegrationUpTo30MetresPerSecond) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> v(0.0, 30.0), a(-4.0, 2.5), j(-4.0, 4.0), k(-0.2, 0.2),
      dk(-0.2, 0.2), th(-3.0, 3.0);
  const StepModel model(0.1, 10);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const State s0{1.0, -2.0, th(rng), k(rng), v(rng), a(rng)};
    const Control u{j(rng), dk(rng)};
    const State q = model.integrate(s0, u);
    const State r = rk4(s0, u, 0.1, 2000);
    worst = std::max(worst, std::hypot(q.x - r.x, q.y - r.y));
    EXPECT_NEAR(q.theta, r.theta, 1e-9);
    EXPECT_NEAR(q.kappa, r.kappa, 1e-12);
    EXPECT_NEAR(q.v, r.v, 1e-12);
    EXPECT_NEAR(q.a, r.a, 1e-12);
  }
  EXPECT_LT(worst, 1e-6);
}

// Control sequences over an 8 s horizon (the longest of the built-in problems) at the planner's
// default limits, as hard on the quadrature as they allow: bang-bang curvature rate and jerk,
// curvature up to min(kappa_max, centripetal limit / v^2), speeds 0-30 m/s, and the yaw-rate
// extreme (kappa_max at the speed where the centripetal limit binds).
std::vector<std::pair<State, std::vector<Control>>> hard_sequences() {
  const VehicleParams veh;
  const Limits lim;
  const double h = 0.1, kmax = lim.kappa_max(veh), dkmax = lim.dkappa_max(veh);
  const int steps = 80;
  std::vector<std::pair<State, std::vector<Control>>> out;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> v0(0.0, 30.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const bool yaw_extreme = trial < 6;
    State s{
        0.0, 0.0, 0.3 * trial, 0.0, yaw_extreme ? std::sqrt(lim.centri_acc_max / kmax) : v0(rng),
        0.0};
    const State start = s;
    std::vector<Control> u;
    const int period = 1 + trial % 12;  // steps between switches of the bang-bang controls
    double dk_sign = 1.0, j_sign = trial % 2 ? 1.0 : -1.0;
    for (int i = 0; i < steps; ++i) {
      if (i % period == 0) {
        dk_sign = unit(rng) < 0.5 ? -1.0 : 1.0;
        j_sign = unit(rng) < 0.5 ? -1.0 : 1.0;
      }
      const double kcap = std::min(kmax, lim.centri_acc_max / std::max(s.v * s.v, 1e-9));
      double dk = dk_sign * dkmax;
      if (std::abs(s.kappa + dk * h) > kcap) dk = (std::copysign(kcap, s.kappa) - s.kappa) / h;
      double j = yaw_extreme ? 0.0 : (j_sign > 0 ? lim.j_max : lim.j_min);
      const double a1 = std::clamp(s.a + j * h, lim.a_min, lim.a_max);
      j = (a1 - s.a) / h;
      if (s.v + s.a * h + 0.5 * j * h * h < 0.0 || s.v > 30.0) j = (s.v > 30.0 ? -1.0 : 1.0) * 4.0;
      u.push_back({j, dk});
      s = rk4(s, u.back(), h, 10);
    }
    out.push_back({start, u});
  }
  return out;
}

// RK4 at 1000 substeps per step along each sequence: the positions after every step.
std::vector<std::vector<Point2>> reference_positions(
    const std::vector<std::pair<State, std::vector<Control>>>& seqs) {
  std::vector<std::vector<Point2>> out;
  for (const auto& [start, controls] : seqs) {
    out.emplace_back();
    State r = start;
    for (const Control& u : controls) {
      r = rk4(r, u, 0.1, 1000);
      out.back().push_back({r.x, r.y});
    }
  }
  return out;
}

// Largest position error over the horizon of N-point Gauss-Legendre steps against the
// reference, over all the hard sequences [m].
double horizon_error(int order, const std::vector<std::pair<State, std::vector<Control>>>& seqs,
                     const std::vector<std::vector<Point2>>& ref) {
  const StepModel model(0.1, order);
  double worst = 0.0;
  for (size_t k = 0; k < seqs.size(); ++k) {
    State q = seqs[k].first;
    for (size_t i = 0; i < seqs[k].second.size(); ++i) {
      q = model.integrate(q, seqs[k].second[i]);
      worst = std::max(worst, std::hypot(q.x - ref[k][i].x, q.y - ref[k][i].y));
    }
  }
  return worst;
}

// The default quadrature order is the smallest whose error over the horizon stays below 1 mm.
// Prints the table of the README (scripts/quadrature_error.sh).
TEST(StepModel, DefaultQuadratureOrderIsTheSmallestWithinAMillimetre) {
  const auto seqs = hard_sequences();
  const auto ref = reference_positions(seqs);
  std::vector<double> err(11, 0.0);
  std::printf("quadrature_order,horizon_error_m\n");
  for (int order = 1; order <= 10; ++order) {
    err[order] = horizon_error(order, seqs, ref);
    std::printf("%d,%.3e\n", order, err[order]);
  }
  const int chosen = SolverOptions{}.quadrature_order;
  ASSERT_GE(chosen, 1);
  ASSERT_LE(chosen, 10);
  EXPECT_LT(err[chosen], 1e-3);
  if (chosen > 1) {
    EXPECT_GE(err[chosen - 1], 1e-3);
  }
  // The reference itself: the orders beyond are converged to it.
  EXPECT_LT(err[10], 1e-7);
}

TEST(StepModel, GradientAndHessianMatchFiniteDifferences) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  const StepModel model(0.1, 10);
  for (int trial = 0; trial < 20; ++trial) {
    double z[kStepVars] = {u01(rng) * 3, u01(rng) * 0.2, 5 + 5 * u01(rng),
                           u01(rng) * 2, u01(rng) * 3,   u01(rng) * 0.2};
    auto make = [](const double* zz, State* s, Control* c) {
      *s = {0.0, 0.0, zz[0], zz[1], zz[2], zz[3]};
      *c = {zz[4], zz[5]};
    };
    State s;
    Control c;
    make(z, &s, &c);
    const StepGradient g = model.gradient(s, c);
    const double wx = u01(rng), wy = u01(rng), wt = u01(rng);
    StepHessian H;
    model.weighted_hessian(s, c, wx, wy, wt, H);
    for (int k = 0; k < kStepVars; ++k) {
      const double h = 1e-6;
      double zp[kStepVars], zm[kStepVars];
      std::copy(z, z + kStepVars, zp);
      std::copy(z, z + kStepVars, zm);
      zp[k] += h;
      zm[k] -= h;
      State sp, sm;
      Control cp, cm;
      make(zp, &sp, &cp);
      make(zm, &sm, &cm);
      const StepIncrement ip = model.increment(sp, cp), im = model.increment(sm, cm);
      EXPECT_NEAR(g.gx[k], (ip.dx - im.dx) / (2 * h), 1e-6);
      EXPECT_NEAR(g.gy[k], (ip.dy - im.dy) / (2 * h), 1e-6);
      EXPECT_NEAR(g.gtheta[k], (ip.dtheta - im.dtheta) / (2 * h), 1e-6);
      const StepGradient gp = model.gradient(sp, cp), gm = model.gradient(sm, cm);
      for (int r = 0; r < kStepVars; ++r) {
        const double fd = (wx * (gp.gx[r] - gm.gx[r]) + wy * (gp.gy[r] - gm.gy[r]) +
                           wt * (gp.gtheta[r] - gm.gtheta[r])) /
                          (2 * h);
        EXPECT_NEAR(H[r][k], fd, 1e-5 * std::max(1.0, std::abs(fd)));
      }
    }
  }
}

TEST(StepModel, HeadingIsThePapersClosedForm) {
  const State s0{0, 0, 0.3, 0.05, 8.0, 1.0};
  const Control u{-2.0, 0.1};
  const double t = 0.1;
  const double expect = s0.kappa * s0.v * t + 0.5 * (s0.kappa * s0.a + s0.v * u.dkappa) * t * t +
                        (0.5 * s0.kappa * u.j + s0.a * u.dkappa) * t * t * t / 3.0 +
                        u.dkappa * u.j * std::pow(t, 4) / 8.0;
  EXPECT_NEAR(heading_increment(s0, u, t), expect, 1e-15);
  EXPECT_NEAR(StepModel(t, 10).increment(s0, u).dtheta, rk4(s0, u, t, 1000).theta - s0.theta,
              1e-12);
}

// A plan of constant controls, shifted beyond its end, continues with the same controls: its
// curvature, acceleration and speed are the closed forms of the whole span from the start
// (holding the end's curvature instead would carry a bend's plan off the road).
TEST(ShiftTrajectory, ContinuesTheLastControlsBeyondTheEnd) {
  const GaussLegendre q = GaussLegendre::make(10);
  const double dt = 0.1;
  const int n = 11;
  const State s0{0.0, 0.0, 0.1, 0.01, 5.0, 0.2};
  const Control u{0.5, 0.02};
  Trajectory prev{{s0}, {}};
  for (int k = 1; k < n; ++k) {
    prev.states.push_back(integrate_step(prev.states.back(), u, dt, q));
    prev.controls.push_back(u);
  }
  const double elapsed = 0.3;
  const State start = integrate_step(s0, u, elapsed, q);
  const Trajectory out = shift_trajectory(prev, dt, elapsed, start, n, q);
  for (int k = 0; k < n; ++k) {
    const double t = elapsed + k * dt;
    EXPECT_NEAR(out.states[k].kappa, s0.kappa + u.dkappa * t, 1e-12) << k;
    EXPECT_NEAR(out.states[k].a, s0.a + u.j * t, 1e-12) << k;
    EXPECT_NEAR(out.states[k].v, s0.v + s0.a * t + 0.5 * u.j * t * t, 1e-12) << k;
    EXPECT_NEAR(
        out.states[k].theta,
        s0.theta + s0.kappa * (s0.v * t + 0.5 * s0.a * t * t + u.j * t * t * t / 6.0) +
            u.dkappa * (0.5 * s0.v * t * t + s0.a * t * t * t / 3.0 + u.j * t * t * t * t / 8.0),
        1e-9)
        << k;
  }
  for (int k = 0; k + 1 < n; ++k) {
    EXPECT_EQ(out.controls[k].j, u.j) << k;
    EXPECT_EQ(out.controls[k].dkappa, u.dkappa) << k;
  }
}

// The continuation stops at the curvature and acceleration bounds instead of crossing them.
TEST(ShiftTrajectory, ContinuationKeepsTheBounds) {
  const GaussLegendre q = GaussLegendre::make(10);
  const double dt = 0.1;
  const int n = 11;
  const State s0{0.0, 0.0, 0.0, 0.0, 5.0, 0.0};
  const Control u{1.0, 0.05};
  Trajectory prev{{s0}, {}};
  for (int k = 1; k < n; ++k) {
    prev.states.push_back(integrate_step(prev.states.back(), u, dt, q));
    prev.controls.push_back(u);
  }
  const State& end = prev.states.back();  // kappa 0.05, a 1.0 at t = 1 s
  TailBounds b;
  b.kappa_max = end.kappa + 0.5 * u.dkappa * dt;  // reached half-way through the next step
  b.a_max = end.a + 0.5 * u.j * dt;
  const Trajectory out = shift_trajectory(prev, dt, 0.5, prev.states[5], n, q, b);
  for (int k = 0; k < n; ++k) {
    EXPECT_LE(out.states[k].kappa, b.kappa_max + 1e-12) << k;
    EXPECT_LE(out.states[k].a, b.a_max + 1e-12) << k;
  }
  EXPECT_NEAR(out.states[n - 1].kappa, b.kappa_max, 1e-12);
  EXPECT_NEAR(out.states[n - 1].a, b.a_max, 1e-12);
  EXPECT_NEAR(out.states[n - 6].kappa, end.kappa, 1e-12);  // the old end, unchanged
}

// A plan of varying controls, shifted one step with a kept tail of L steps: states 0..n-1-L are
// the old plan's one step later, the last L controls are the old plan's last L (the same time
// to go), the step before them repeats its successor's control, and every step satisfies the
// step model exactly.
TEST(ShiftTrajectory, KeptTailRepeatsTheLastControlsAtTheSameTimeToGo) {
  const GaussLegendre q = GaussLegendre::make(10);
  const double dt = 0.1;
  const int n = 16, L = 5;
  Trajectory prev{{State{1.0, 2.0, 0.3, 0.01, 6.0, 0.1}}, {}};
  for (int k = 1; k < n; ++k) {
    const Control u{0.4 * std::sin(0.7 * k), 0.03 * std::cos(0.5 * k)};
    prev.states.push_back(integrate_step(prev.states.back(), u, dt, q));
    prev.controls.push_back(u);
  }
  const Trajectory out = shift_trajectory(prev, dt, dt, prev.states[1], n, q, {}, L);
  const int j = kept_tail_start(n, L);
  ASSERT_EQ(j, n - 1 - L);
  for (int k = 0; k <= j; ++k) {
    EXPECT_NEAR(out.states[k].x, prev.states[k + 1].x, 1e-9) << k;
    EXPECT_NEAR(out.states[k].kappa, prev.states[k + 1].kappa, 1e-12) << k;
  }
  for (int k = 0; k + 1 < n; ++k) {
    const Control& want = k < j ? prev.controls[k + 1] : prev.controls[k];
    EXPECT_EQ(out.controls[k].j, want.j) << k;
    EXPECT_EQ(out.controls[k].dkappa, want.dkappa) << k;
    const State next = integrate_step(out.states[k], out.controls[k], dt, q);
    EXPECT_NEAR(out.states[k + 1].x, next.x, 1e-12) << k;
    EXPECT_NEAR(out.states[k + 1].y, next.y, 1e-12) << k;
    EXPECT_NEAR(out.states[k + 1].theta, next.theta, 1e-12) << k;
    EXPECT_NEAR(out.states[k + 1].v, next.v, 1e-12) << k;
  }
  // The tail's curvature and acceleration are the old tail's plus the repeated step's change.
  const double dk = prev.controls[j].dkappa * dt, da = prev.controls[j].j * dt;
  for (int k = j + 1; k < n; ++k) {
    EXPECT_NEAR(out.states[k].kappa, prev.states[k].kappa + dk, 1e-12) << k;
    EXPECT_NEAR(out.states[k].a, prev.states[k].a + da, 1e-12) << k;
  }
  // No kept tail (0, or as long as the horizon) is the plain shift.
  for (int none : {0, n - 1}) {
    const Trajectory plain = shift_trajectory(prev, dt, dt, prev.states[1], n, q, {}, none);
    const Trajectory ref = shift_trajectory(prev, dt, dt, prev.states[1], n, q);
    for (int k = 0; k < n; ++k) EXPECT_EQ(plain.states[k].y, ref.states[k].y) << none << k;
  }
}

// A kept tail of a plan that brakes to a stop never plans a negative speed: it stands still
// from where the speed reaches zero.
TEST(ShiftTrajectory, KeptTailStandsStillInsteadOfReversing) {
  const GaussLegendre q = GaussLegendre::make(10);
  const double dt = 0.1;
  const int n = 21, L = 14;  // the stop at 1.2 s lies in the kept tail
  Trajectory prev{{State{0.0, 0.0, 0.0, 0.0, 1.2, -1.0}}, {}};
  for (int k = 1; k < n; ++k) {
    const State& s = prev.states.back();
    const Control u{0.0, 0.0};
    State next = integrate_step(s, u, dt, q);
    if (next.v < 0.0) {  // stopped within the step: stand from there
      next = integrate_step(s, u, -s.v / s.a, q);
      next.v = next.a = 0.0;
    }
    prev.states.push_back(next);
    prev.controls.push_back(u);
  }
  const Trajectory out = shift_trajectory(prev, dt, dt, prev.states[1], n, q, {}, L);
  for (int k = 0; k < n; ++k) EXPECT_GE(out.states[k].v, 0.0) << k;
  EXPECT_EQ(out.states[n - 1].v, 0.0);
  EXPECT_NEAR(out.states[n - 1].x, prev.states[n - 1].x, 1e-9);  // stands where it stopped
}

}  // namespace
}  // namespace planner
