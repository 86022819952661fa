// The stall rule of the closed loop (issue 8, class 1): allowance, planned distance, decision.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/loop/stall.hpp"

namespace sim {
namespace {

TEST(Stall, AllowanceIsACarefulStartCappedByTheTravelLimit) {
  const StallCheck c;  // 2 s at 1 m/s^2
  // From rest towards 8 m/s: 0.5 * 1 * 2^2.
  EXPECT_NEAR(stall_allowance(0.0, 8.0, -1.0, c), 2.0, 1e-12);
  // From 1 m/s towards 2 m/s: 1 s accelerating (1.5 m), 1 s at 2 m/s.
  EXPECT_NEAR(stall_allowance(1.0, 2.0, -1.0, c), 3.5, 1e-12);
  // Faster than the target: the target speed for the window.
  EXPECT_NEAR(stall_allowance(9.0, 6.0, -1.0, c), 12.0, 1e-12);
  // A travel limit 1.2 m ahead of the bumper allows half of it; at the limit, nothing.
  EXPECT_NEAR(stall_allowance(0.0, 8.0, 1.2, c), 0.6, 1e-12);
  EXPECT_EQ(stall_allowance(0.0, 8.0, 0.0, c), 0.0);
}

TEST(Stall, PlannedDistanceCountsTheFirstWindowOnly) {
  const StallCheck c;
  std::vector<planner::State> s(61);
  // 0.1 m per step along a 45-degree line: 20 steps in the first 2 s.
  for (int k = 0; k < 61; ++k)
    s[k] = {0.1 * k / std::sqrt(2.0), 0.1 * k / std::sqrt(2.0), 0, 0, 1, 0};
  EXPECT_NEAR(planned_distance(s, 0.1, c), 2.0, 1e-9);
  s.resize(5);  // a shorter plan: all of it
  EXPECT_NEAR(planned_distance(s, 0.1, c), 0.4, 1e-9);
}

TEST(Stall, DecidedByPlanAgainstAllowanceAndEgoProgress) {
  const StallCheck c;
  // The case: a creeping plan (0.007 m/s after 1 s) from rest with a free road.
  EXPECT_TRUE(is_stall(0.01, 2.0, 0.0, c));
  // Driving off at the careful rate is no stall, nor is standing at a limit (no allowance).
  EXPECT_FALSE(is_stall(1.0, 2.0, 0.0, c));
  EXPECT_FALSE(is_stall(0.0, 0.1, 0.0, c));
  // The ego still got somewhere over the last window: not (yet) a stall.
  EXPECT_FALSE(is_stall(0.01, 2.0, 3.0, c));
}

}  // namespace
}  // namespace sim
