// The closed-loop score on hand-computed cases, and its metrics on synthetic trajectories whose
// values follow from closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/campaign/score.hpp"

namespace sc = sim::campaign;

namespace {

sc::RunMetrics clean_run() {
  sc::RunMetrics m;
  m.progress = 1.0;
  m.min_ttc_s = 1e9;
  return m;
}

}  // namespace

TEST(Score, PerfectRunScoresOne) { EXPECT_DOUBLE_EQ(sc::score(clean_run()).total, 1.0); }

TEST(Score, WeightedMeanOfSubScores) {
  auto m = clean_run();
  m.progress = 0.5;  // (5 * 0.5 + 5 + 4 + 2) / 16
  EXPECT_DOUBLE_EQ(sc::score(m).total, 13.5 / 16.0);
  m = clean_run();
  m.min_ttc_s = 0.5;  // below 0.95 s: (5 + 0 + 4 + 2) / 16
  EXPECT_DOUBLE_EQ(sc::score(m).total, 11.0 / 16.0);
  m = clean_run();
  m.overspeed_mean = 2.23 / 2;  // speed compliance 0.5: (5 + 5 + 2 + 2) / 16
  EXPECT_DOUBLE_EQ(sc::score(m).total, 14.0 / 16.0);
  m = clean_run();
  m.comfort.jerk = 5.0;  // over 4.13: (5 + 5 + 4) / 16
  EXPECT_DOUBLE_EQ(sc::score(m).total, 14.0 / 16.0);
  m = clean_run();
  m.overspeed_mean = 10.0;  // speed compliance floors at 0
  EXPECT_DOUBLE_EQ(sc::score(m).speed_limit, 0.0);
}

TEST(Score, MultipliersZeroTheScore) {
  auto m = clean_run();
  m.collision = true;
  EXPECT_EQ(sc::score(m).total, 0.0);
  m = clean_run();
  m.off_road = true;
  EXPECT_EQ(sc::score(m).total, 0.0);
  m = clean_run();
  m.progress = 0.19;
  EXPECT_EQ(sc::score(m).total, 0.0);
  m.progress = 0.2;
  EXPECT_DOUBLE_EQ(sc::score(m).total, (5 * 0.2 + 11) / 16.0);
}

TEST(Score, ComfortLimitsAreNuPlans) {
  sc::ComfortMaxima c;
  const sc::ComfortLimits l;
  EXPECT_TRUE(sc::comfortable(c, l));
  c.lon_acc_max = 2.41;
  EXPECT_FALSE(sc::comfortable(c, l));
  c = {};
  c.lon_acc_min = -4.06;
  EXPECT_FALSE(sc::comfortable(c, l));
  c = {};
  c.lat_acc = 4.9;
  EXPECT_FALSE(sc::comfortable(c, l));
  c = {};
  c.yaw_rate = 0.96;
  EXPECT_FALSE(sc::comfortable(c, l));
  c = {};
  c.yaw_acc = 1.94;
  EXPECT_FALSE(sc::comfortable(c, l));
}

// a = j t on a circle of curvature k: jerk j, lateral v^2 k, yaw rate v k, yaw acceleration a k.
TEST(Score, ComfortMaximaOfAKnownTrajectory) {
  std::vector<sim::TimedState> tr;
  const double j = 1.5, k = 0.05, v0 = 4.0;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    sim::TimedState s;
    s.t = t;
    s.s.a = j * t;
    s.s.v = v0 + 0.5 * j * t * t;
    s.s.kappa = k;
    tr.push_back(s);
  }
  const auto c = sc::comfort_maxima(tr);
  const double v_end = v0 + 0.5 * j * 4.0;
  EXPECT_NEAR(c.jerk, j, 1e-9);
  EXPECT_NEAR(c.lon_acc_max, 2 * j, 1e-12);
  EXPECT_NEAR(c.lat_acc, v_end * v_end * k, 1e-9);
  EXPECT_NEAR(c.yaw_rate, v_end * k, 1e-9);
  // d(v k)/dt = a k, largest at the end; the difference quotient of the quadratic v is exact at
  // its window's midpoint, and the last (truncated) window is [1.95, 2.0] s.
  EXPECT_NEAR(c.yaw_acc, j * 1.975 * k, 1e-9);
}

// The ego drives at 10 m/s towards a box standing 4.95 m ahead of its front bumper: the boxes
// first overlap after 0.5 s.
TEST(Score, TimeToCollisionOfAStandingBox) {
  sim::RunData run;
  run.vehicle = planner::VehicleParams{};
  const double front = run.vehicle.length - run.vehicle.rear_overhang;  // rear axle to bumper
  for (int i = 0; i <= 10; ++i) {
    sim::TimedState s;
    s.t = 0.01 * i;
    s.s.v = 10.0;
    run.trajectory.push_back(s);
  }
  run.actor_times = {0.0};
  sim::ActorSample box;
  box.id = "parked_0";
  box.kind = "parked";
  box.box = {front + 4.95 + 2.0, 0.0, 0.0, 4.0, 1.8};
  run.actors = {{box}};
  const sc::ScoreSettings s;
  EXPECT_NEAR(sc::min_time_to_collision(run, s), 0.5, 1e-9);
  // Behind the ego it does not count; neither does anything while the ego stands.
  run.actors[0][0].box.x = -10.0;
  EXPECT_GE(sc::min_time_to_collision(run, s), 1e9);
  run.actors[0][0].box.x = front + 4.95 + 2.0;
  for (auto& t : run.trajectory) t.s.v = 0.0;
  EXPECT_GE(sc::min_time_to_collision(run, s), 1e9);
}
