// What a plan() call records about itself: the corridor as the optimizer used it and the
// options it was prepared with.

#include <gtest/gtest.h>

#include "planner/builtin_problems.hpp"
#include "planner/corridor.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

TEST(PlanRecord, CarriesTheCorridorAndTheOptionsItWasPreparedWith) {
  const PlanningProblem p = builtin_problem("fig5_obstacle").problem;
  SolverOptions o;
  o.time_budget_ms = 1e6;
  o.smoothing_max_cut = 0.2;
  o.resample_step = 0.05;
  Planner planner(o);
  const PlanResult r = planner.plan(p);
  ASSERT_TRUE(has_trajectory(r.status)) << r.message;
  const CorridorOptions& c = r.corridor_options;
  EXPECT_EQ(c.step, 0.05);
  EXPECT_EQ(c.smoothing.step, 0.05);
  EXPECT_EQ(c.smoothing.max_cut, 0.2);
  // smoothing_min_radius < 0 asks for the circles' radius plus 0.5 m.
  EXPECT_DOUBLE_EQ(c.smoothing.min_radius, default_circles(p.vehicle).radius + 0.5);
  EXPECT_TRUE(c.build_index);
  // The corridor the result carries is the one these options make of the problem's.
  const auto prepared = prepare_corridor(p.reference, p.left, p.right, c);
  ASSERT_EQ(r.used_left.size(), prepared->left.points().size());
  EXPECT_EQ(r.used_left.back().x, prepared->left.points().back().x);
  EXPECT_EQ(r.used_right_margin, prepared->right_margin);
  // An invalid problem prepares no corridor.
  PlanningProblem bad = p;
  bad.dt = -1.0;
  const PlanResult rb = planner.plan(bad);
  EXPECT_EQ(rb.status, PlanStatus::kInvalidInput);
  EXPECT_TRUE(rb.used_left.empty());
}

}  // namespace
}  // namespace planner
