// The monitor rules one by one, on rectangles and roads whose answers follow from their
// dimensions (straight and curved roads made in memory).

#include <gtest/gtest.h>

#include <cmath>

#include "fake/fake_roads.hpp"
#include "sim/loop/monitor.hpp"

namespace sim {
namespace {

Actor actor(const std::string& id, ActorKind kind, double x, double y, double heading = 0.0,
            double speed = 0.0) {
  Actor a;
  a.id = id;
  a.kind = kind;
  a.box = {x, y, heading, 4.0, 2.0};
  a.speed = speed;
  return a;
}

const OrientedBox kEgo{0.0, 0.0, 0.0, 4.0, 2.0};

TEST(CollisionRule, FindsTheActorTheEgoTouchesAndMeasuresTheOthers) {
  Clearance c;
  // Parked 10 m ahead (centre to centre): a 6 m gap between the 4 m long boxes. Traffic 3.9 m
  // ahead: 0.1 m of overlap.
  const auto hit = check_collision(
      kEgo, {actor("p", ActorKind::kParked, 10.0, 0.0), actor("t", ActorKind::kTraffic, 3.9, 0.0)},
      0.0, 7.5, &c);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->other, "t");
  EXPECT_EQ(hit->kind, ActorKind::kTraffic);
  EXPECT_DOUBLE_EQ(hit->time, 7.5);
  EXPECT_NEAR(c.parked, 6.0, 1e-9);
  EXPECT_EQ(c.traffic, 0.0);
  const Verdict v = collision_verdict(*hit);
  EXPECT_EQ(v.outcome, Outcome::kCollision);
  EXPECT_NE(v.reason.find("ego collided with t at t = 7.5"), std::string::npos) << v.reason;
}

TEST(CollisionRule, KeepsTheSmallestClearanceOfEachKind) {
  Clearance c;
  for (double x : {10.0, 7.0, 9.0}) {
    EXPECT_FALSE(check_collision(kEgo, {actor("p", ActorKind::kParked, x, 0.0)}, 0.0, 0.0, &c));
  }
  EXPECT_NEAR(c.parked, 3.0, 1e-9);
  EXPECT_TRUE(std::isinf(c.traffic));
  // Beside the ego: 3 m between the centre lines, 1 m between the sides.
  EXPECT_FALSE(check_collision(kEgo, {actor("t", ActorKind::kTraffic, 0.0, 3.0)}, 0.0, 0.0, &c));
  EXPECT_NEAR(c.traffic, 1.0, 1e-9);
}

TEST(CollisionRule, PredictsActorsAlongTheirHeading) {
  // Oncoming at 10 m/s from 20 m: after 1 s its centre is 10 m away (a 6 m gap), after 1.7 s
  // 3 m away (overlapping by 1 m).
  const Actor oncoming = actor("o", ActorKind::kTraffic, 20.0, 0.0, M_PI, 10.0);
  const OrientedBox b = predicted_box(oncoming, 1.0);
  EXPECT_NEAR(b.x, 10.0, 1e-9);
  EXPECT_NEAR(b.y, 0.0, 1e-9);
  Clearance c;
  EXPECT_FALSE(check_collision(kEgo, {oncoming}, 1.0, 1.0, &c));
  EXPECT_NEAR(c.traffic, 6.0, 1e-9);
  EXPECT_TRUE(check_collision(kEgo, {oncoming}, 1.7, 1.7, &c));
}

TEST(RoadDepartureRule, OnAStraightLane) {
  // One 3.2 m lane on y = 0: the surface reaches 1.6 m either side, the rule allows 0.1 m more.
  const RoadNetwork net = fake::straight_road(100.0);
  const RoadSurface road(net);
  const auto at = [&](double y) {
    return check_road_departure({50.0, y, 0.0, 4.9, 1.9}, road, 2.0);
  };
  EXPECT_FALSE(at(0.0));
  EXPECT_FALSE(at(1.7 - 0.95 - 0.01));  // a corner 1.69 m from the centre line
  const auto off = at(1.7 - 0.95 + 0.01);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(off->outcome, Outcome::kOffRoad);
  EXPECT_NE(off->reason.find("left the road at ("), std::string::npos) << off->reason;
  EXPECT_NE(off->reason.find("t = 2 s"), std::string::npos) << off->reason;
  EXPECT_TRUE(at(-1.0));  // over the right edge
}

TEST(RoadDepartureRule, OnABend) {
  // A 30 m radius bend: a box along the arc at radius r (centre line r = 30).
  const double R = 30.0;
  const RoadNetwork net = fake::curved_road(R, M_PI / 2);
  const RoadSurface road(net);
  const auto at = [&](double r, double phi) {
    return check_road_departure({r * std::sin(phi), R - r * std::cos(phi), phi, 4.0, 1.9}, road,
                                0.0);
  };
  for (double phi : {0.3, 0.8, 1.2}) {
    EXPECT_FALSE(at(R, phi)) << phi;
    EXPECT_FALSE(at(R + 0.6, phi)) << phi;  // outer corners 1.61 m out, within 1.7
    EXPECT_TRUE(at(R + 1.0, phi)) << phi;   // outer corners 2.01 m out
    EXPECT_TRUE(at(R - 1.0, phi)) << phi;   // inner corners 1.88 m in
  }
}

TEST(GoalRule, WithinTheToleranceBeforeTheGoal) {
  EXPECT_FALSE(check_goal(98.9, 100.0, 1.0, 5.0));
  const auto v = check_goal(99.0, 100.0, 1.0, 5.0);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::kSuccess);
  EXPECT_EQ(v->reason, "reached the goal at t = 5.000000 s");
  EXPECT_TRUE(check_goal(150.0, 100.0, 1.0, 5.0));
  EXPECT_FALSE(check_goal(150.0, -1.0, 1.0, 5.0));  // no goal on the path
}

TEST(TimeLimitRule, AtTheScenariosDuration) {
  EXPECT_FALSE(check_time_limit(39.9, 40.0));
  const auto v = check_time_limit(40.0, 40.0);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::kTimeout);
  EXPECT_EQ(v->reason, "the goal was not reached within 40.000000 s");
}

TEST(PlannerFailureRule, AfterMaxFailuresInARow) {
  EXPECT_FALSE(check_planner_failures(9, 10, "infeasible", "x"));
  const auto v = check_planner_failures(10, 10, "infeasible", "too narrow");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::kPlannerFailure);
  EXPECT_EQ(v->reason, "10 planner failures in a row, last: infeasible (too narrow)");
  EXPECT_EQ(check_planner_failures(3, 3, "timeout", "")->reason,
            "3 planner failures in a row, last: timeout");
}

TEST(WaitingRule, LightsAndLeadsAlwaysOncomingTrafficOnlyAtTheLimit) {
  const double front = 4.0;
  for (StopReason r : {StopReason::kRedLight, StopReason::kYellowLight, StopReason::kBehindLead})
    EXPECT_TRUE(is_waiting(r, 30.0, front, 5.0)) << to_string(r);
  for (StopReason r : {StopReason::kNone, StopReason::kBlocked, StopReason::kEndOfRoute,
                       StopReason::kTightTurn, StopReason::kCorridorFolds})
    EXPECT_FALSE(is_waiting(r, front + 0.5, front, 0.0)) << to_string(r);
  // Standing within 1 m of the limit for oncoming traffic: waiting; farther or rolling: not.
  EXPECT_TRUE(is_waiting(StopReason::kBlockedByOncoming, front + 0.9, front, 0.05));
  EXPECT_FALSE(is_waiting(StopReason::kBlockedByOncoming, front + 1.1, front, 0.05));
  EXPECT_FALSE(is_waiting(StopReason::kBlockedByOncoming, front + 0.9, front, 0.2));
  EXPECT_FALSE(is_waiting(StopReason::kBlockedByOncoming, -1.0, front, 0.0));
  // Farther short of it with an oncoming vehicle in the way (a queue beside the parked car the
  // ego waits behind: hersfeld_passable-114 stood 5.6 m short): waiting; not while rolling, not for
  // another reason, not without a limit.
  EXPECT_TRUE(is_waiting(StopReason::kBlockedByOncoming, front + 5.6, front, 0.05, true));
  EXPECT_FALSE(is_waiting(StopReason::kBlockedByOncoming, front + 5.6, front, 0.05, false));
  EXPECT_FALSE(is_waiting(StopReason::kBlockedByOncoming, front + 5.6, front, 0.2, true));
  EXPECT_FALSE(is_waiting(StopReason::kBlocked, front + 5.6, front, 0.05, true));
  EXPECT_FALSE(is_waiting(StopReason::kBlockedByOncoming, -1.0, front, 0.0, true));
}

TEST(StuckCause, TheStopIsTheCauseOnlyWhereTheCarStandsAtIt) {
  StuckScene at;
  at.stop_sentence = "corridor blocked 4.6 m ahead";
  at.front_m = 4.0;
  at.max_travel_m = 4.3;  // the front bumper 0.3 m before the limit (blocked_lane)
  EXPECT_EQ(stuck_cause(at, {}), "corridor blocked 4.6 m ahead");
  // The route's end 33 m ahead of a car standing in a bend (berlin_passable-94) is not why it is
  // stuck; neither is a stop without a limit.
  StuckScene far = at;
  far.stop_sentence = "end of the route";
  far.max_travel_m = 33.157;
  EXPECT_EQ(stuck_cause(far, {}), "");
  StuckScene none = at;
  none.max_travel_m = -1.0;
  EXPECT_EQ(stuck_cause(none, {}), "");
}

TEST(StuckCause, AtFullLockInATurnNamesTheTurn) {
  // berlin_passable-94's end: the rear axle at s 183.0 in the right turn at s 179.9 - 187.5
  // (radius 5.20 m), curvature -0.186 of the car's 0.2044 1/m (91 %).
  PathTurn turn;
  turn.s0 = 179.9;
  turn.s1 = 187.5;
  turn.angle = -1.46;
  turn.radius = 5.198;
  StuckScene sc;
  sc.stop_sentence = "end of the route";
  sc.max_travel_m = 33.157;
  sc.front_m = 4.0;
  sc.rear_m = 0.9;
  sc.s_ego = 183.0;
  sc.kappa = -0.186;
  sc.kappa_max = 0.2044;
  EXPECT_EQ(stuck_cause(sc, {turn}),
            "at full lock (91 % of the car's tightest curvature) in the turn at s 179.9-187.5 m, "
            "radius 5.20 m");
  // Mirrored (a left turn at +0.186): the same.
  StuckScene left = sc;
  left.kappa = 0.186;
  EXPECT_NE(stuck_cause(left, {turn}).find("at full lock (91 %"), std::string::npos);
  // Steering at 70 %: not at full lock.
  StuckScene soft = sc;
  soft.kappa = -0.7 * sc.kappa_max;
  EXPECT_EQ(stuck_cause(soft, {turn}), "");
  // At full lock with its front 5.1 m before the turn, or its rear 5.1 m past it: no turn.
  StuckScene before = sc;
  before.s_ego = turn.s0 - 5.1 - sc.front_m;
  EXPECT_EQ(stuck_cause(before, {turn}), "");
  StuckScene after = sc;
  after.s_ego = turn.s1 + 5.1 + sc.rear_m;
  EXPECT_EQ(stuck_cause(after, {turn}), "");
  StuckScene just = sc;
  just.s_ego = turn.s0 - 4.9 - sc.front_m;
  EXPECT_NE(stuck_cause(just, {turn}), "");
  // A stop it stands at comes first.
  StuckScene stop = sc;
  stop.max_travel_m = 4.5;
  EXPECT_EQ(stuck_cause(stop, {turn}), "end of the route");
}

TEST(ProgressRule, StuckAfterStuckTimeWithoutHalfAMetre) {
  ProgressMonitor m(10.0, 3.0);
  m.start(0.0);
  // Creeping 0.4 m in 3 s is no progress.
  EXPECT_FALSE(m.update(1.0, 10.2, false, 50.0, ""));
  EXPECT_FALSE(m.update(2.9, 10.3, false, 50.0, ""));
  const auto v = m.update(3.0, 10.4, false, 50.0, "corridor blocked 5 m ahead");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::kStuck);
  EXPECT_EQ(v->reason, "no progress for 3 s, 39.6 m before the goal (corridor blocked 5 m ahead)");
}

TEST(ProgressRule, ProgressAndWaitingRestartTheClock) {
  ProgressMonitor m(0.0, 3.0);
  m.start(0.0);
  EXPECT_FALSE(m.update(2.5, 0.6, false, 50.0, ""));  // 0.6 m: progress at 2.5 s
  EXPECT_FALSE(m.update(5.4, 0.6, false, 50.0, ""));
  EXPECT_TRUE(m.update(5.5, 0.6, false, 50.0, ""));
  ProgressMonitor w(0.0, 3.0);
  w.start(0.0);
  for (double t = 0.1; t < 10.0; t += 0.1) EXPECT_FALSE(w.update(t, 0.0, true, 50.0, "red light"));
  EXPECT_FALSE(w.update(12.0, 0.0, false, 50.0, ""));  // 2.1 s after the light turned
  EXPECT_TRUE(w.update(13.0, 0.0, false, 50.0, ""));
}

}  // namespace
}  // namespace sim
