// The ego: the harness's own kinematic integration of a plan.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/loop/ego.hpp"

namespace sim {
namespace {

using planner::kPi;

TEST(Ego, StraightLineWithConstantJerk) {
  EgoVehicle ego({0, 0, 0, 0, 5.0, 1.0});
  const double j = 0.5;
  for (int k = 0; k < 200; ++k) ego.step({j, 0.0}, 0.01);
  const double t = 2.0;
  EXPECT_NEAR(ego.state().x, 5.0 * t + 0.5 * 1.0 * t * t + j * t * t * t / 6.0, 1e-9);
  EXPECT_NEAR(ego.state().v, 5.0 + 1.0 * t + 0.5 * j * t * t, 1e-9);
  EXPECT_NEAR(ego.state().a, 1.0 + j * t, 1e-12);
  EXPECT_NEAR(ego.state().y, 0.0, 1e-12);
}

TEST(Ego, CircleAtConstantCurvatureAndSpeed) {
  const double kappa = 0.1, v = 4.0;
  EgoVehicle ego({0, 0, 0, kappa, v, 0.0});
  for (int k = 0; k < 300; ++k) ego.step({0.0, 0.0}, 0.01);
  const double ang = kappa * v * 3.0;
  EXPECT_NEAR(ego.state().x, std::sin(ang) / kappa, 1e-7);
  EXPECT_NEAR(ego.state().y, (1.0 - std::cos(ang)) / kappa, 1e-7);
  EXPECT_NEAR(ego.state().theta, ang, 1e-9);
}

TEST(Ego, StopsWithoutRollingBack) {
  EgoVehicle ego({0, 0, 0, 0, 1.0, -2.0});
  double last_x = 0.0;
  for (int k = 0; k < 300; ++k) {
    ego.step({0.0, 0.0}, 0.01);
    EXPECT_GE(ego.state().x, last_x - 1e-12);
    last_x = ego.state().x;
  }
  EXPECT_EQ(ego.state().v, 0.0);
  EXPECT_NEAR(ego.state().x, 0.25, 0.02);  // v^2 / (2 |a|)
}

TEST(Ego, FollowsThePlansControlsStepByStep) {
  const std::vector<planner::Control> u = {{1, 0}, {2, 0}, {3, 0}};
  bool ex = false;
  EXPECT_EQ(plan_control(u, 0.1, 0.0, &ex).j, 1);
  EXPECT_EQ(plan_control(u, 0.1, 0.15, &ex).j, 2);
  EXPECT_FALSE(ex);
  plan_control(u, 0.1, 0.31, &ex);
  EXPECT_TRUE(ex);
}

}  // namespace
}  // namespace sim
