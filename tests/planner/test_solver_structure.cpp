// Ipopt's vector spaces and NLP scaling kept between solves (SolverOptions::reuse_structure):
// the same plans, bit for bit, as rebuilding them for every solve; rebuilt when the bounds'
// pattern changes; the restoration phase still works; options changed between solves still
// take effect.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "../../planner/src/ipopt_structure.hpp"
#include "../../planner/src/plan_solve.hpp"
#include "planner/builtin_problems.hpp"
#include "planner/planner.hpp"
#include "test_support.hpp"

namespace planner {
namespace {

SolverOptions unhurried(bool reuse_structure) {
  SolverOptions o;
  o.time_budget_ms = 2000.0;  // no cutoff within reach: iterations are deterministic
  o.reuse_structure = reuse_structure;
  return o;
}

// A cold solve, `cycles` warm self-replay cycles (the obstacles moving on), a cold re-solve on
// the same planner and `cycles` more warm ones; `edit(p, cycle)` may change the problem first.
std::vector<PlanResult> replay(const PlanningProblem& p0, SolverOptions o, int cycles,
                               void (*edit)(PlanningProblem&, int) = nullptr) {
  Planner planner(o);
  std::vector<PlanResult> out{planner.plan(p0)};
  PlanningProblem p = p0;
  for (int cycle = 0; cycle < 2 * cycles && has_trajectory(out.back().status); ++cycle) {
    p.start = out.back().states[1];
    advance_obstacles(p, 1);
    if (edit) edit(p, cycle);
    const bool cold = cycle == cycles;
    out.push_back(cold ? planner.plan(p) : planner.plan(p, &out.back().warm_start, 0.1));
  }
  return out;
}

void expect_same_plans(const std::vector<PlanResult>& a, const std::vector<PlanResult>& b,
                       const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a[c].status, b[c].status) << what << " cycle " << c;
    EXPECT_EQ(a[c].iterations, b[c].iterations) << what << " cycle " << c;
    EXPECT_EQ(a[c].objective, b[c].objective) << what << " cycle " << c;
    ASSERT_EQ(a[c].states.size(), b[c].states.size()) << what << " cycle " << c;
    for (size_t k = 0; k < a[c].states.size(); ++k) {
      EXPECT_EQ(a[c].states[k].x, b[c].states[k].x) << what << " cycle " << c << " state " << k;
      EXPECT_EQ(a[c].states[k].y, b[c].states[k].y) << what << " cycle " << c << " state " << k;
      EXPECT_EQ(a[c].states[k].v, b[c].states[k].v) << what << " cycle " << c << " state " << k;
    }
  }
}

int kept(const std::vector<PlanResult>& rs) {
  int n = 0;
  for (const PlanResult& r : rs) n += r.solver_structure_kept ? 1 : 0;
  return n;
}

TEST(SolverStructure, KeptAcrossCyclesWithTheSamePlansOnTheSuite) {
  int kept_cycles = 0, cycles = 0;
  for (const auto& b : builtin_problems()) {
    if (!b.feasible) continue;
    const std::vector<PlanResult> rebuilt = replay(b.problem, unhurried(false), 8);
    const std::vector<PlanResult> reused = replay(b.problem, unhurried(true), 8);
    expect_same_plans(rebuilt, reused, b.name);
    EXPECT_EQ(kept(rebuilt), 0) << b.name;
    EXPECT_FALSE(reused.front().solver_structure_kept) << b.name << ": the first solve builds";
    kept_cycles += kept(reused);
    cycles += static_cast<int>(reused.size()) - 1;
  }
  // Deterministic; measured: 106 of the 176 re-solves. At the others' starts a Jacobian entry
  // is above Ipopt's nlp_scaling_max_gradient (100; mostly the centripetal rows' v^2 from
  // 10 m/s), so Ipopt scales those rows and rebuilds.
  EXPECT_GE(kept_cycles, 95) << kept_cycles << " of " << cycles;
}

// A travel limit that appears in cycle 3 gives the travel rows a finite upper bound (a new
// inequality pattern); from cycle 5 on it is gone again.
void travel_limit_from_cycle_3_to_4(PlanningProblem& p, int cycle) {
  p.max_travel = (cycle == 3 || cycle == 4) ? 60.0 : -1.0;
}

TEST(SolverStructure, RebuiltWhenTheBoundPatternChanges) {
  // narrow_passage: Ipopt's scaling is the identity at every warm start (measured), so only
  // the pattern decides.
  const PlanningProblem p = builtin_problem("narrow_passage").problem;
  const std::vector<PlanResult> rebuilt =
      replay(p, unhurried(false), 8, &travel_limit_from_cycle_3_to_4);
  const std::vector<PlanResult> reused =
      replay(p, unhurried(true), 8, &travel_limit_from_cycle_3_to_4);
  expect_same_plans(rebuilt, reused, "narrow_passage");
  ASSERT_EQ(reused.size(), 17u);
  // results[c + 1] is cycle c's: the limit's first and last cycles have a new pattern.
  EXPECT_TRUE(reused[3].solver_structure_kept);
  EXPECT_FALSE(reused[4].solver_structure_kept);
  EXPECT_TRUE(reused[5].solver_structure_kept);
  EXPECT_FALSE(reused[6].solver_structure_kept);
  EXPECT_TRUE(reused[7].solver_structure_kept);
}

TEST(SolverStructure, RestorationPhaseStartsOnAKeptStructure) {
  // Every solve starts in Ipopt's restoration phase, which builds its own NLP each time.
  SolverOptions with = unhurried(true), without = unhurried(false);
  with.ipopt_options = without.ipopt_options = {{"start_with_resto", "yes"}};
  const PlanningProblem p = builtin_problem("u_turn").problem;
  const std::vector<PlanResult> rebuilt = replay(p, without, 5);
  const std::vector<PlanResult> reused = replay(p, with, 5);
  expect_same_plans(rebuilt, reused, "u_turn, start_with_resto");
  for (const PlanResult& r : reused) EXPECT_TRUE(has_trajectory(r.status)) << r.message;
  EXPECT_GE(kept(reused), 5);
}

TEST(SolverStructure, WithoutNlpScalingEveryReSolveKeepsIt) {
  // cruise_6s at 15 m/s: the centripetal rows' v^2 makes Ipopt's gradient-based scaling scale
  // them at every start, so that the structure is rebuilt for every solve; without the scaling
  // (SolverOptions::nlp_scaling "none") every re-solve keeps it.
  const PlanningProblem p = builtin_problem("cruise_6s").problem;
  SolverOptions none = unhurried(true), gradient = unhurried(true);
  none.nlp_scaling = "none";
  gradient.nlp_scaling = "gradient-based";
  const std::vector<PlanResult> scaled = replay(p, gradient, 5);
  const std::vector<PlanResult> unscaled = replay(p, none, 5);
  ASSERT_EQ(unscaled.size(), 11u);
  EXPECT_EQ(kept(scaled), 0);
  EXPECT_EQ(kept(unscaled), 10);
  for (size_t c = 0; c < unscaled.size(); ++c) {
    EXPECT_TRUE(has_trajectory(unscaled[c].status)) << c;
    EXPECT_EQ(unscaled[c].iterations, scaled[c].iterations) << c;  // measured: 4 cold, 0 warm
  }
}

// A far travel limit from cycle 3 on: a new bound pattern while the warm start is already
// optimal, so that Ipopt rebuilds and takes no step (its augmented system and its linear
// solver's structure are built at the first step, and a kept structure would lack them).
void far_travel_limit_from_cycle_3(PlanningProblem& p, int cycle) {
  p.max_travel = cycle >= 3 ? 500.0 : -1.0;
}

TEST(SolverStructure, ARebuildWithoutAStepLeavesNothingToKeep) {
  const PlanningProblem p = builtin_problem("cruise_6s").problem;
  SolverOptions with = unhurried(true), without = unhurried(false);
  with.nlp_scaling = without.nlp_scaling = "none";
  const std::vector<PlanResult> rebuilt = replay(p, without, 6, &far_travel_limit_from_cycle_3);
  const std::vector<PlanResult> reused = replay(p, with, 6, &far_travel_limit_from_cycle_3);
  expect_same_plans(rebuilt, reused, "cruise_6s, far travel limit");
  ASSERT_EQ(reused.size(), 13u);
  for (const PlanResult& r : reused) EXPECT_TRUE(has_trajectory(r.status)) << r.message;
  EXPECT_EQ(reused[4].iterations, 0);  // cycle 3: rebuilt (new pattern), no step
  EXPECT_FALSE(reused[4].solver_structure_kept);
  EXPECT_FALSE(reused[5].solver_structure_kept);
}

double largest_position_difference(const PlanResult& a, const PlanResult& b) {
  double d = a.states.size() == b.states.size() ? 0.0 : INFINITY;
  for (size_t k = 0; k < a.states.size() && k < b.states.size(); ++k)
    d = std::max(d, std::hypot(a.states[k].x - b.states[k].x, a.states[k].y - b.states[k].y));
  return d;
}

TEST(SolverStructure, WithoutNlpScalingTheSuitesPlansStayWithinAMillimetre) {
  // Measured: cold iterations the same or fewer (coarse_bend 11 -> 10, high_speed_curve
  // 10 -> 8), plans within 0.14 mm, objectives within 6e-7 relative; 10 warm cycles each from
  // the same warm starts: the same iterations, plans within 0.07 mm.
  for (const auto& b : builtin_problems()) {
    if (!b.feasible) continue;
    SolverOptions none = unhurried(true), gradient = unhurried(true);
    none.nlp_scaling = "none";
    gradient.nlp_scaling = "gradient-based";
    Planner scaled(gradient), unscaled(none);
    PlanResult rs = scaled.plan(b.problem);
    const PlanResult ru = unscaled.plan(b.problem);
    ASSERT_TRUE(has_trajectory(rs.status) && has_trajectory(ru.status)) << b.name;
    EXPECT_LE(ru.iterations, rs.iterations) << b.name;
    EXPECT_LT(largest_position_difference(rs, ru), 1e-3) << b.name;
    EXPECT_LT(std::abs(ru.objective - rs.objective), 1e-5 * std::abs(rs.objective)) << b.name;
    PlanningProblem p = b.problem;
    int its = 0, itu = 0;
    for (int cycle = 0; cycle < 10; ++cycle) {
      p.start = rs.states[1];
      advance_obstacles(p, 1);
      const PlanResult ws = scaled.plan(p, &rs.warm_start, 0.1);
      const PlanResult wu = unscaled.plan(p, &rs.warm_start, 0.1);
      ASSERT_TRUE(has_trajectory(ws.status) && has_trajectory(wu.status)) << b.name << cycle;
      EXPECT_LT(largest_position_difference(ws, wu), 1e-3) << b.name << " cycle " << cycle;
      its += ws.iterations;
      itu += wu.iterations;
      rs = ws;
    }
    EXPECT_LE(itu, its + 1) << b.name;
  }
}

TEST(SolverStructure, AnUnknownNlpScalingIsAnInvalidOption) {
  SolverOptions o = unhurried(true);
  o.nlp_scaling = "equilibration";
  const PlanResult r = Planner(o).plan(builtin_problem("cruise_6s").problem);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("nlp_scaling"), std::string::npos) << r.message;
}

TEST(SolverStructure, BoundPatternReadsBoundsAsIpoptDoes) {
  const testing::NlpFixture f = testing::make_fixture(builtin_problem("cruise_6s").problem);
  const TrajectoryNlp& nlp = *f.nlp;
  std::vector<unsigned char> pattern;
  bound_pattern(nlp, -1e19, 1e19, &pattern);
  ASSERT_EQ(pattern.size(), static_cast<size_t>(nlp.num_vars() + nlp.num_constraints()));
  // x, y, theta free; kappa, a, j, dkappa boxed; v only from below (variables of state 1).
  EXPECT_EQ(pattern[kX], 0);
  EXPECT_EQ(pattern[kTheta], 0);
  EXPECT_EQ(pattern[kKappa], 3);
  EXPECT_EQ(pattern[kV], 1);
  EXPECT_EQ(pattern[kDkappa], 3);
  int equalities = 0;
  for (int r = 0; r < nlp.num_constraints(); ++r) equalities += pattern[nlp.num_vars() + r] == 7;
  EXPECT_EQ(equalities, nlp.num_equality_rows());
  // With a bound at infinity read as finite everything gets a finite bound.
  bound_pattern(nlp, -1e300, 1e300, &pattern);
  for (int i = 0; i < nlp.num_vars(); ++i) EXPECT_EQ(pattern[i] & 3, 3) << i;
}

TEST(SolverStructure, IdentityScalingIsDecidedByTheLargestEntry) {
  EXPECT_TRUE(gradient_scaling_is_identity({1.0, -100.0}, {0.5, 100.0}, 100.0));
  EXPECT_FALSE(gradient_scaling_is_identity({1.0, -100.5}, {0.5}, 100.0));
  EXPECT_FALSE(gradient_scaling_is_identity({1.0}, {0.5, -100.5}, 100.0));
  EXPECT_FALSE(gradient_scaling_is_identity({NAN}, {0.5}, 100.0));
}

// The session itself: max_iterations changed between two solves of the same NLP on a kept
// structure takes effect, and so does changing it back.
TEST(SolverStructure, OptionsChangedBetweenSolvesTakeEffect) {
  const PlanningProblem p = builtin_problem("s_curve").problem;
  const testing::NlpFixture f = testing::make_fixture(p);
  const Trajectory guess = [&] {
    Trajectory t;
    t.states.assign(f.nlp->data().n, p.start);
    t.controls.assign(f.nlp->data().n - 1, Control{});
    for (int i = 1; i < f.nlp->data().n; ++i) {
      const double* b = f.guess.data() + var_index(i, 0);
      t.states[i] = State{b[kX], b[kY], b[kTheta], b[kKappa], b[kV], b[kA]};
      t.controls[i - 1] = Control{b[kJ], b[kDkappa]};
    }
    return t;
  }();
  const auto never = SolverSession::Clock::time_point::max();
  SolverOptions o = unhurried(true);
  // Without Ipopt's scaling the structure is kept whatever the gradients at the start.
  o.ipopt_options = {{"nlp_scaling_method", "none"}};
  SolverSession s;
  s.bind(f.nlp->data(), guess);
  const SolveRun full = s.solve(o, false, never);
  ASSERT_EQ(full.status, Ipopt::Solve_Succeeded);
  const int iterations = s.adapter().iterations;
  ASSERT_GT(iterations, 3);
  o.max_iterations = 2;
  s.bind(f.nlp->data(), guess);
  const SolveRun cut = s.solve(o, false, never);
  EXPECT_TRUE(s.kept_structure());
  EXPECT_EQ(cut.status, Ipopt::Maximum_Iterations_Exceeded);
  EXPECT_EQ(s.adapter().iterations, 2);
  o.max_iterations = 300;
  s.bind(f.nlp->data(), guess);
  const SolveRun again = s.solve(o, false, never);
  EXPECT_TRUE(s.kept_structure());
  EXPECT_EQ(again.status, Ipopt::Solve_Succeeded);
  EXPECT_EQ(s.adapter().iterations, iterations);
}

}  // namespace
}  // namespace planner
