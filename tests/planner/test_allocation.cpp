// Ipopt's callbacks allocate nothing: every evaluation of the NLP at a new x (projections,
// objective, gradient, constraints, Jacobian, Hessian, the violation check of the intermediate
// callback) runs in the workspace built with the NLP. Counted by replacing the global operator
// new of this test binary.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "test_support.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace planner {
namespace {

TEST(Callbacks, EvaluatingAtANewPointAllocatesNothing) {
  for (const char* name : {"fig5_obstacle", "s_curve", "u_turn"}) {
    auto f = testing::make_fixture(builtin_problem(name).problem, true);
    TrajectoryNlp& nlp = *f.nlp;
    std::vector<double> grad(nlp.num_vars()), g(nlp.num_constraints()), jac(nlp.jacobian_nnz()),
        hess(nlp.hessian_nnz()), lambda(nlp.num_constraints(), 0.5);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.05);
    auto evaluate_all = [&](const std::vector<double>& x) {
      nlp.set_x(x.data());
      double sum = nlp.objective();
      nlp.objective_gradient(grad.data());
      nlp.constraints(g.data());
      nlp.jacobian(jac.data());
      nlp.hessian(1.0, lambda.data(), hess.data());
      sum += nlp.max_violation();
      return sum;
    };
    evaluate_all(f.guess);  // the first call may build what depends on the data
    long counted = 0;
    double sink = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> x = f.guess;
      for (double& v : x) v += noise(rng);
      g_allocations = 0;
      g_counting = true;
      sink += evaluate_all(x);
      g_counting = false;
      counted += g_allocations;
    }
    EXPECT_EQ(counted, 0) << name;
    EXPECT_TRUE(std::isfinite(sink)) << name;
  }
}

}  // namespace
}  // namespace planner
