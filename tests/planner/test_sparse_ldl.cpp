// The LDL^T solver against dense Eigen on random symmetric matrices, and its inertia.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "planner/sparse_ldl.hpp"

namespace planner {
namespace {

struct Dense {
  Eigen::MatrixXd K;
  SymmetricTriplets t;
};

// A sparse KKT-like matrix [H J^T; J -D] with H positive definite, D >= 0.
Dense random_kkt(std::mt19937& rng, int nx, int m, double dual_diag) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = nx + m;
  Dense d;
  d.K = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < nx; ++i) d.K(i, i) = 2.0 + std::abs(u(rng));
  for (int i = 0; i + 1 < nx; ++i) d.K(i, i + 1) = d.K(i + 1, i) = 0.3 * u(rng);
  for (int r = 0; r < m; ++r) {
    for (int c : {r % nx, (3 * r + 1) % nx}) {
      d.K(nx + r, c) = d.K(c, nx + r) = 1.0 + u(rng);
    }
    d.K(nx + r, nx + r) = -dual_diag;
  }
  d.t.n = n;
  for (int c = 0; c < n; ++c) {
    for (int r = c; r < n; ++r) {
      if (d.K(r, c) != 0.0 || r == c) {
        d.t.rows.push_back(r);
        d.t.cols.push_back(c);
        d.t.values.push_back(d.K(r, c));
      }
    }
  }
  return d;
}

TEST(SparseLdl, SolvesKktSystemsAndCountsNegativeEigenvalues) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const int nx = 30, m = 12;
    const Dense d = random_kkt(rng, nx, m, trial % 2 == 0 ? 0.0 : 1e-3);
    std::vector<int> sign(nx + m, 1);
    for (int k = nx; k < nx + m; ++k) sign[k] = -1;
    SparseLdl ldl;
    ldl.analyse(d.t, sign);
    ASSERT_TRUE(ldl.factorize(d.t.values));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.K);
    int neg = 0;
    for (int k = 0; k < eig.eigenvalues().size(); ++k) neg += eig.eigenvalues()[k] < 0;
    EXPECT_EQ(ldl.negative_pivots(), neg);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd b(nx + m);
    for (int k = 0; k < nx + m; ++k) b[k] = u(rng);
    std::vector<double> x(b.data(), b.data() + b.size());
    ldl.solve(x.data());
    const Eigen::VectorXd xe = Eigen::Map<Eigen::VectorXd>(x.data(), x.size());
    EXPECT_LT((d.K * xe - b).norm(), 1e-10 * b.norm());
  }
}

TEST(SparseLdl, ReportsWrongInertiaOfAnIndefiniteHessian) {
  std::mt19937 rng(6);
  Dense d = random_kkt(rng, 10, 3, 0.0);
  // Make the primal block indefinite: one negative curvature direction.
  for (size_t q = 0; q < d.t.rows.size(); ++q) {
    if (d.t.rows[q] == 2 && d.t.cols[q] == 2) d.t.values[q] = -5.0;
  }
  d.K(2, 2) = -5.0;
  std::vector<int> sign(13, 1);
  for (int k = 10; k < 13; ++k) sign[k] = -1;
  SparseLdl ldl;
  ldl.analyse(d.t, sign);
  ASSERT_TRUE(ldl.factorize(d.t.values));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.K);
  int neg = 0;
  for (int k = 0; k < eig.eigenvalues().size(); ++k) neg += eig.eigenvalues()[k] < 0;
  EXPECT_EQ(ldl.negative_pivots(), neg);
  EXPECT_GT(neg, 3);
}

TEST(SparseLdl, SumsDuplicateEntries) {
  SymmetricTriplets t;
  t.n = 2;
  t.rows = {0, 0, 1, 1, 0};
  t.cols = {0, 0, 0, 1, 1};  // (0,0) twice, (1,0) and (0,1) are the same entry
  t.values = {1.0, 1.0, 0.5, 3.0, 0.5};
  SparseLdl ldl;
  ldl.analyse(t, {});
  ASSERT_TRUE(ldl.factorize(t.values));
  double x[2] = {1.0, 2.0};
  ldl.solve(x);
  // [[2, 1], [1, 3]] x = [1, 2]
  EXPECT_NEAR(2 * x[0] + 1 * x[1], 1.0, 1e-12);
  EXPECT_NEAR(1 * x[0] + 3 * x[1], 2.0, 1e-12);
}

}  // namespace
}  // namespace planner
