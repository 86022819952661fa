// Passing a row of parked cars in the oncoming lane (corridor_builder.hpp, pass_gap.cpp): the
// car waits behind the row while oncoming traffic would meet it there and cannot wait, holds
// the traffic that can wait, and passes when the pass is done before the traffic comes; a held
// vehicle is cut out of the corridor where it will stand. Also the terminal reach of the
// oncoming prediction (PredictionMargins::terminal). On urban_grid's two-way street J00toJ10
// (3.5 m lanes; the ego's lane centre y = -1.75 from x = 3.5, heading +x; the oncoming lane
// y = +1.75; the junction J10 from x = 87.5).

#include <gtest/gtest.h>

#include <cmath>

#include "planner/polyline.hpp"
#include "planner/types.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/prediction.hpp"

#ifndef TESTBED_MAPS
#error "TESTBED_MAPS must point to maps/"
#endif

namespace sim {
namespace {

using planner::kPi;

struct Street {
  RoadNetwork net = RoadNetwork::load(std::string(TESTBED_MAPS) + "/urban_grid.net.xml");
  RoutePath path = RoutePath::build(net, {"J00toJ10", "J10toJ20"}, 0, "test");
  CorridorRequest req;
};

Actor parked_at(const RoadNetwork& net, double pos, const std::string& edge = "J00toJ10") {
  ParkedCar car;
  car.edge = edge;
  car.lane = 0;
  car.pos = pos;
  car.length = 4.6;
  car.width = 1.8;
  Actor a;
  a.id = "p" + std::to_string(static_cast<int>(pos));
  a.kind = Actor::Kind::kParked;
  a.box = parked_box(net, car);
  return a;
}

Actor oncoming_at(double x, double speed) {
  Actor a;
  a.id = "oncoming";
  a.kind = Actor::Kind::kTraffic;
  a.box = {x, 1.75, kPi, 5.0, 1.8};
  a.speed = speed;
  return a;
}

// The ego's rear axle at path s (x = 3.5 + s) at speed v; two parked cars in its lane, centred at
// s = 30 and 38 (4.6 m long: with the 0.3 m margin the row is s 27.4 - 40.6), leaving 2.3 m of
// its lane beside them (less than the car's 1.9 m and two margins: the pass takes the oncoming
// lane).
Street make_street(double s, double v, const std::vector<Actor>& traffic) {
  Street st;
  CorridorRequest& r = st.req;
  r.net = &st.net;
  r.path = &st.path;
  r.ego = {3.5 + s, -1.75, 0.0, 0.0, v, 0.0};
  r.s_hint = s;
  r.mode = CorridorMode::kWholeRoad;
  r.target_speed = 10.0;
  r.obstacle_margin = 0.3;
  r.min_width = 2 * planner::default_circles(r.vehicle).radius + 0.2;
  r.actors = {parked_at(st.net, 30.0), parked_at(st.net, 38.0)};
  for (const Actor& a : traffic) r.actors.push_back(a);
  return st;
}

// Where the ego's front bumper is when it is back in its lane: its rear bumper 1 m past the
// row's end (40.6), the rear axle 0.9 m ahead of that, the front 4.0 m ahead of the axle. From
// standstill at s = 15 the pass (27.5 m of the rear axle) takes sqrt(2 27.5 / 1.5) = 6.06 s.
constexpr double kBackFront = 40.6 + 1.0 + 0.9 + 4.0;
// Where a held vehicle's front waits: the car's length and 10 m past the row's end.
constexpr double kWaitS = 40.6 + 4.9 + 10.0;

// A standing oncoming car beside the row, cut out of the corridor (not predicted), closes it:
// the car waits kHoldBack short of the narrowing, not 0.3 m behind the parked car's wall, where
// it could not steer out once the oncoming car had gone (hersfeld_passable-114).
TEST(PassGap, WaitsForACutOutOncomingCarWithRoomToSteerOut) {
  Street st = make_street(10.0, 0.0, {oncoming_at(3.5 + 34.0, 0.0)});
  st.req.predict_oncoming = false;
  const CorridorBuild c = build_corridor(st.req);
  ASSERT_EQ(c.stop.reason, StopReason::kBlockedByOncoming);
  // The row's first cut-out begins at s = 27.4: the front waits at 27.4 - 0.3 - 4.0.
  EXPECT_NEAR(c.max_travel, 27.4 - 0.3 - 4.0 - 10.0, 1e-6);
}

TEST(PassGap, WaitsBehindTheRowForOncomingTrafficThatCannotWait) {
  // Standing at s = 15 (front 19), 8.4 m behind the row. The oncoming car's front is at
  // s = 56.5 - 2.5 = 54, 7.5 m beyond where the ego's front is once back in its lane: it comes
  // there in 0.8 s, against 6.06 s + 1 s for the pass, and it is past where it would wait.
  Street st = make_street(15.0, 0.0, {oncoming_at(60.0, 9.0)});
  const CorridorBuild c = build_corridor(st.req);
  // The front bumper waits 4 m behind the row's first cut-out (27.4): 23.4 - 15 of travel.
  EXPECT_NEAR(c.max_travel, 27.4 - 4.0 - 15.0, 1e-6);
  EXPECT_EQ(c.stop.reason, StopReason::kBlockedByOncoming);
  EXPECT_TRUE(c.holds.empty());
  // After the loop's patience the planner judges the pass against the predicted car.
  st.req.pass_patience_over = true;
  const CorridorBuild patient = build_corridor(st.req);
  EXPECT_LT(patient.max_travel, 0.0);
  EXPECT_EQ(patient.moving.size(), 1u);
  // The same at 8 m/s, 4.4 m behind the place to wait: committed (the planner avoids the car).
  Street fast = make_street(15.0, 8.0, {oncoming_at(60.0, 9.0)});
  const CorridorBuild f = build_corridor(fast.req);
  EXPECT_LT(f.max_travel, 0.0);
  EXPECT_TRUE(f.holds.empty());
  EXPECT_EQ(f.moving.size(), 1u);
}

TEST(PassGap, HoldsOncomingTrafficThatCanWaitWhereTheEgoWillBeBackInItsLane) {
  // At 5 m/s, its front (s 74) comes to the ego's front once back in 5.5 s, sooner than 7.06 s;
  // it is 18.5 m before where it would wait and needs 6.25 m + 1 m to stop there: held there,
  // in its lane.
  Street st = make_street(15.0, 0.0, {oncoming_at(80.0, 5.0)});
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_LT(c.max_travel, 0.0);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_EQ(c.holds[0].id, "oncoming");
  EXPECT_NEAR(c.holds[0].x, 3.5 + kWaitS, 1e-6);
  EXPECT_GT(74.0 - kBackFront, 0.0);
  EXPECT_NEAR(c.holds[0].y, 1.75, 1e-6);
  // Slow enough to arrive after the pass ((74 - kBackFront) / 2 = 13.75 s): neither.
  Street late = make_street(15.0, 0.0, {oncoming_at(80.0, 2.0)});
  const CorridorBuild l = build_corridor(late.req);
  EXPECT_LT(l.max_travel, 0.0);
  EXPECT_TRUE(l.holds.empty());
  // A row that leaves the car room in its own lane (the cars 2 m onto the kerb: 2.55 m of the
  // lane left beside them) takes no gap.
  Street kerb = make_street(15.0, 0.0, {oncoming_at(60.0, 9.0)});
  for (Actor& a : kerb.req.actors) {
    if (a.kind == Actor::Kind::kParked) a.box.y -= 2.0;
  }
  EXPECT_LT(build_corridor(kerb.req).max_travel, 0.0);
}

TEST(PassGap, AHeldVehicleIsCutOutWhereItWillStandAndStaysHeld) {
  Street st = make_street(15.0, 0.0, {oncoming_at(80.0, 5.0)});
  const std::vector<TrafficHold> holds = build_corridor(st.req).holds;
  ASSERT_EQ(holds.size(), 1u);
  st.req.holds = &holds;
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_TRUE(c.moving.empty());  // not predicted
  EXPECT_EQ(c.cut, (std::vector<std::string>{"p30", "p38", "oncoming"}));
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_NEAR(c.holds[0].x, holds[0].x, 1e-9);
  // Its box, front at the hold's point (x 59), 5 m long, with the margin: x 58.7 - 64.3, its
  // side towards the ego at y = 1.75 - 0.9 - 0.3. There the corridor's left side is that side;
  // before the box and after it, the oncoming lane's edge (3.5).
  for (const Point2& p : c.left) {
    if (p.x > 60.0 && p.x < 63.0) {
      EXPECT_NEAR(p.y, 0.55, 1e-6) << p.x;
    } else if ((p.x > 46.0 && p.x < 57.0) || (p.x > 66.0 && p.x < 75.0)) {
      EXPECT_NEAR(p.y, 3.5, 1e-6) << p.x;
    }
  }
}

// make_street's street with the parked cars centred at `pos` instead.
Street street_with_parked(double s, double v, const std::vector<double>& pos, const Actor& o) {
  Street st = make_street(s, v, {o});
  st.req.actors = {o};
  for (double p : pos) st.req.actors.push_back(parked_at(st.net, p));
  return st;
}

TEST(PassGap, ARowThatEndsBeforeAJunctionHoldsOncomingTrafficPastTheJunction) {
  // The row moved to s 59.4 - 72.6 (cars at 62 and 70): the car's length and 10 m past its end
  // (87.5) is in the junction J10. Where the junction's lanes end on the path (from the map):
  const Street map = make_street(47.0, 0.0, {});
  double junction_end = -1.0;
  for (const PathPiece& p : map.path.pieces()) {
    if (p.lane->internal && p.s0 > 80.0 && junction_end < 0.0) junction_end = p.s0 + p.length;
  }
  ASSERT_GT(junction_end, 87.5 - 5.0);
  const double place = junction_end + 1.0;
  // Standing at s = 47 (front 51), 4.4 m behind the place to wait (55.4). An oncoming car at
  // 9 m/s, its front 25 m past the place, comes to where the ego's front is once back
  // (74.5 + 4.0) sooner than the pass from here (27.5 m of the rear axle from standstill:
  // 6.06 s) and its 1 s margin, and needs 20.25 m + 1 m to stop: held at the place, in its lane;
  // the ego passes.
  const double nose = place + 25.0;
  ASSERT_LT((nose - 78.5) / 9.0, 6.06 + 1.0);
  Street st = street_with_parked(47.0, 0.0, {62.0, 70.0}, oncoming_at(3.5 + nose + 2.5, 9.0));
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_LT(c.max_travel, 0.0);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_NEAR(c.holds[0].x, 3.5 + place, 0.05);
  EXPECT_NEAR(c.holds[0].y, 1.75, 0.05);
  // 15 m past the place it cannot stop there: the ego waits before the row.
  Street close =
      street_with_parked(47.0, 0.0, {62.0, 70.0}, oncoming_at(3.5 + place + 15.0 + 2.5, 9.0));
  const CorridorBuild f = build_corridor(close.req);
  EXPECT_NEAR(f.max_travel, 59.4 - 4.0 - 47.0, 1e-6);
  EXPECT_EQ(f.stop.reason, StopReason::kBlockedByOncoming);
  EXPECT_TRUE(f.holds.empty());
}

TEST(PassGap, TheNextRowIsDecidedWhileTheEgoStillPassesTheFirst) {
  // Rows at s 7.4 - 20.6 (cars at 10, 18) and 39.4 - 52.6 (cars at 42, 50), 18.8 m apart. The
  // ego at s = 20 at 4 m/s (rear bumper 19.1: still beside the first row, committed to it);
  // its front 11.4 m behind the second row's place to wait (35.4), more than it needs to stop
  // (4 + 2 m). An oncoming car at 9 m/s, its front at s 70, would meet it beside the second row:
  // it comes to where the ego's front is once back (52.6 + 1.9 + 4.0) in 1.3 s, sooner than the
  // pass (34.5 m from 4 m/s: 4.6 s) and its margin, and cannot stop before its place (67.5).
  Street st = street_with_parked(20.0, 4.0, {10.0, 18.0, 42.0, 50.0}, oncoming_at(76.0, 9.0));
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_NEAR(c.max_travel, 39.4 - 4.0 - 20.0, 1e-6);
  EXPECT_EQ(c.stop.reason, StopReason::kBlockedByOncoming);
  EXPECT_TRUE(c.holds.empty());
  // Far enough to be held (front at s 100: 32.5 m to its place): held there, the ego passes.
  Street far = street_with_parked(20.0, 4.0, {10.0, 18.0, 42.0, 50.0}, oncoming_at(106.0, 9.0));
  const CorridorBuild h = build_corridor(far.req);
  EXPECT_LT(h.max_travel, 0.0);
  ASSERT_EQ(h.holds.size(), 1u);
  EXPECT_NEAR(h.holds[0].x, 3.5 + 52.6 + 4.9 + 10.0, 1e-6);
}

TEST(PassGap, AnOncomingCarPastTheRowsStartNeitherMakesTheEgoWaitNorReleasesAHeldOne) {
  // The ego standing at s = 15 (front 19) behind the row (27.4 - 40.6). A car at 9 m/s centred at
  // s = 24 (its rear at 26.5, before the row) passes the ego in its own lane before the ego
  // steers out: it takes no gap. The car coming at 5 m/s from s 77.5 is held, as in
  // HoldsOncomingTrafficThatCanWaitWhereTheEgoWillBeBackInItsLane, and stays held (hersfeld_
  // passable-18: the near car made the ego wait beyond a V-bend and let the held one go).
  Actor near = oncoming_at(3.5 + 24.0, 9.0);
  near.id = "near";
  Actor far = oncoming_at(80.0, 5.0);
  far.id = "far";
  Street st = make_street(15.0, 0.0, {near, far});
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_NE(c.stop.reason, StopReason::kBlockedByOncoming);
  EXPECT_LT(c.max_travel, 0.0);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_EQ(c.holds[0].id, "far");
  EXPECT_NEAR(c.holds[0].x, 3.5 + kWaitS, 1e-6);
  // The same car 4 m farther on, its rear at 30.5 beside the row: it meets the pass, cannot stop
  // before its place, and the ego waits; the far one, which can, is held while it does
  // (WhileTheEgoWaitsForACarThatCannotStopTheOnesThatCanAreHeld).
  Actor beside = oncoming_at(3.5 + 28.0, 9.0);
  beside.id = "near";
  Street st2 = make_street(15.0, 0.0, {beside, far});
  const CorridorBuild w = build_corridor(st2.req);
  EXPECT_NEAR(w.max_travel, 27.4 - 4.0 - 15.0, 1e-6);
  EXPECT_EQ(w.stop.reason, StopReason::kBlockedByOncoming);
  ASSERT_EQ(w.holds.size(), 1u);
  EXPECT_EQ(w.holds[0].id, "far");
}

TEST(PassGap, WhileTheEgoWaitsForACarThatCannotStopTheOnesThatCanAreHeld) {
  // Standing at s = 15 behind the row (27.4 - 40.6). "near" (9 m/s, centred at s 56.5) cannot
  // stop before its place (kWaitS): the ego waits for it, as in
  // WaitsBehindTheRowForOncomingTrafficThatCannotWait, until its rear (59) has passed the row's
  // start: (59 - 27.4) / 9 = 3.51 s; then the pass from standstill takes 6.06 s, done at 9.57 s.
  // "next" (9 m/s, its front at s 121.5) comes to where the ego's front is once back (46.5) in
  // 8.33 s: after the pass from now (6.06 s and the 1 s margin), before the pass after the wait
  // (9.57 s and the margin); it can stop before its place (66 m, needs 21.25 m): held there now,
  // while the ego waits (berlin_passable-98: each car of a flow was past its place when the one
  // before had passed the ego, and the ego waited for good).
  Actor near = oncoming_at(60.0, 9.0);
  near.id = "near";
  Actor next = oncoming_at(3.5 + 124.0, 9.0);
  next.id = "next";
  ASSERT_GT((121.5 - kBackFront) / 9.0, 6.06 + 1.0);
  ASSERT_LT((121.5 - kBackFront) / 9.0, 3.51 + 6.06 + 1.0);
  Street st = make_street(15.0, 0.0, {near, next});
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_NEAR(c.max_travel, 27.4 - 4.0 - 15.0, 1e-6);
  EXPECT_EQ(c.stop.reason, StopReason::kBlockedByOncoming);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_EQ(c.holds[0].id, "next");
  EXPECT_NEAR(c.holds[0].x, 3.5 + kWaitS, 1e-6);
  // Without the car it waits for, "next" comes after the pass from here: neither wait nor hold.
  Street alone = make_street(15.0, 0.0, {next});
  const CorridorBuild a = build_corridor(alone.req);
  EXPECT_LT(a.max_travel, 0.0);
  EXPECT_TRUE(a.holds.empty());
  // Held, it stays held while the ego still waits for "near".
  Street again = make_street(15.0, 0.0, {near, next});
  again.req.holds = &c.holds;
  const CorridorBuild h = build_corridor(again.req);
  EXPECT_EQ(h.stop.reason, StopReason::kBlockedByOncoming);
  ASSERT_EQ(h.holds.size(), 1u);
  EXPECT_EQ(h.holds[0].id, "next");
}

TEST(PassGap, ARowWhoseHeldCarWouldStandBesideTheNextRowHoldsItBeyondThatRow) {
  // Rows at s 27.4 - 40.6 (cars at 30, 38) and 55.9 - 61.1 (a car at 58.5), 15.3 m apart (more
  // than a bay): the first row's place (kWaitS, 55.5) leaves the held car (6 m) beside the
  // second. An oncoming car at 7 m/s, its front at s 94, comes to where the ego's front is once
  // back from the first row in 6.79 s, sooner than the pass (6.06 s and the margin): held beyond
  // the second row (61.1 + 4.9 + 10 = 76), where it can stop (18 m, needs 13.25 m); the ego
  // passes both (berlin_passable-98: two rows 20 m apart round a corner, nothing ever held).
  const double beyond = 61.1 + 4.9 + 10.0;
  Street st = street_with_parked(15.0, 0.0, {30.0, 38.0, 58.5}, oncoming_at(3.5 + 96.5, 7.0));
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_LT(c.max_travel, 0.0);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_NEAR(c.holds[0].x, 3.5 + beyond, 1e-6);
  EXPECT_NEAR(c.holds[0].y, 1.75, 1e-6);
  // 20 m apart the first row's place is clear of the second: held there, as before.
  Street apart = street_with_parked(15.0, 0.0, {30.0, 38.0, 66.0}, oncoming_at(3.5 + 96.5, 7.0));
  const CorridorBuild b = build_corridor(apart.req);
  ASSERT_EQ(b.holds.size(), 1u);
  EXPECT_NEAR(b.holds[0].x, 3.5 + kWaitS, 1e-6);
}

TEST(PassGap, AParkedCarFarOffTheRoadIsNotTheNextCarAfterTheRow) {
  // HoldsOncomingTrafficThatCanWaitWhereTheEgoWillBeBackInItsLane's hold, with one more parked
  // car 120 m to the right of the street beside s = 58, where the held car would stand (its
  // place 55.5 - 61.5): as the next car after the row it left the held car no room, and the ego
  // waited instead (hersfeld_passable-83, a car 140 m off). It is not beside this road.
  Street st = make_street(15.0, 0.0, {oncoming_at(80.0, 5.0)});
  Actor far;
  far.id = "far_off";
  far.kind = Actor::Kind::kParked;
  far.box = {3.5 + 58.0, -121.75, 0.0, 4.6, 1.8};
  st.req.actors.push_back(far);
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_LT(c.max_travel, 0.0);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_NEAR(c.holds[0].x, 3.5 + kWaitS, 1e-6);
  // The same car beside the road (on the kerb, 2 m right of the lane) does leave no room.
  st.req.actors.back().box.y = -1.75 - 3.5;
  const CorridorBuild k = build_corridor(st.req);
  EXPECT_TRUE(k.holds.empty());
  EXPECT_EQ(k.stop.reason, StopReason::kBlockedByOncoming);
}

TEST(PassGap, AShortRowIsThePlannersUntilTheEgoIsCommittedThenOncomingTrafficIsHeld) {
  // One parked car at s = 30 (with the margin, the row 27.4 - 32.6; the place to wait 23.4):
  // from standstill there (front) the pass takes sqrt(2 (32.6 + 1.9 - 19.4) / 1.5) = 4.5 s + 1 s,
  // within the 6 s horizon: the planner's. Standing at s = 15 nothing is decided.
  const Actor car = parked_at(Street{}.net, 30.0);
  Street st = make_street(15.0, 0.0, {});
  st.req.actors = {car, oncoming_at(80.0, 9.0)};
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_LT(c.max_travel, 0.0);
  EXPECT_TRUE(c.holds.empty());
  // At s = 21 (front 25, past the place to wait): committed. The car at 9 m/s, its front at
  // 77.5, comes to where the ego's front is once back (32.6 + 1.9 + 4.0) in 4.3 s, sooner than
  // the pass from here (13.5 m: 4.2 s) and its margin, and needs 20.25 m + 1 m to stop before
  // its place (32.6 + 4.9 + 10 = 47.5): 30 m there, held (hersfeld_passable-83: beside a single
  // car in the oncoming lane the ego's plans stopped there, and the car coming reached it).
  Street in = make_street(21.0, 0.0, {});
  in.req.actors = {car, oncoming_at(80.0, 9.0)};
  const CorridorBuild h = build_corridor(in.req);
  EXPECT_LT(h.max_travel, 0.0);
  ASSERT_EQ(h.holds.size(), 1u);
  EXPECT_NEAR(h.holds[0].x, 3.5 + 47.5, 1e-6);
}

// Parked cars centred at `pos` along J10toJ20, the edge after the junction J10, and where that
// edge begins on the path.
Street street_after_junction(double s, const std::vector<double>& pos,
                             const std::vector<Actor>& traffic, double* edge_s) {
  Street st = make_street(s, 0.0, traffic);
  *edge_s = -1.0;
  for (const PathPiece& p : st.path.pieces()) {
    if (p.lane->id.rfind("J10toJ20", 0) == 0) *edge_s = p.s0;
  }
  st.req.actors = traffic;
  for (double x : pos) st.req.actors.push_back(parked_at(st.net, x, "J10toJ20"));
  return st;
}

TEST(PassGap, ARowBeginningAtAJunctionHoldsOncomingTrafficButTheEgoNeverWaits) {
  // Cars at 4 and 12 m along J10toJ20 (from e on the path: the row e + 1.4 - e + 14.6, its
  // place to wait at e - 2.6, within 5 m of J10). The ego stands at e - 10.6 (front 8 m behind
  // the place to wait). From standstill the pass (27.1 m of the rear axle) takes 6.01 s; a
  // held car's front waits at e + 14.6 + 4.9 + 10 = e + 29.5.
  double e = -1.0;
  street_after_junction(0.0, {}, {}, &e);
  ASSERT_GT(e, 87.5);
  const double wait = e + 29.5;
  // At 5 m/s, its front 20 m beyond the place: it comes to where the ego's front is once back
  // (e + 20.5) in 5.8 s, sooner than the pass and its margin, and needs 7.25 m to stop: held
  // there, the ego passes (hersfeld_passable-56, a 39 m row just past the junction the ego turned
  // in at, met a car coming at 9.5 m/s that was never held).
  Street st =
      street_after_junction(e - 10.6, {4.0, 12.0}, {oncoming_at(3.5 + wait + 20.0 + 2.5, 5.0)}, &e);
  const CorridorBuild c = build_corridor(st.req);
  EXPECT_LT(c.max_travel, 0.0);
  ASSERT_EQ(c.holds.size(), 1u);
  EXPECT_NEAR(c.holds[0].x, 3.5 + wait, 0.05);
  // At 9 m/s, its front 10 m beyond the place, it cannot stop there (20.25 m + 1 m): not held,
  // and the ego does not wait before a row at a junction either; the planner judges the pass.
  Street fast =
      street_after_junction(e - 10.6, {4.0, 12.0}, {oncoming_at(3.5 + wait + 10.0 + 2.5, 9.0)}, &e);
  const CorridorBuild f = build_corridor(fast.req);
  EXPECT_LT(f.max_travel, 0.0);
  EXPECT_TRUE(f.holds.empty());
  EXPECT_EQ(f.moving.size(), 1u);
}

TEST(Prediction, TheLastBoxReachesOnAlongTheOncomingPath) {
  Street st = make_street(15.0, 0.0, {});
  const Actor a = oncoming_at(73.5, 9.0);  // path s 70
  PredictionMargins m;
  const planner::MovingObstacle plain = predict_oncoming(st.path, a, 70.0, 3.5, 61, 0.1, m);
  m.terminal = 3.0;
  const planner::MovingObstacle reach = predict_oncoming(st.path, a, 70.0, 3.5, 61, 0.1, m);
  ASSERT_EQ(reach.boxes.size(), 61u);
  for (int i = 0; i < 60; ++i) {
    EXPECT_EQ(reach.boxes[i].x, plain.boxes[i].x);
    EXPECT_EQ(reach.boxes[i].length, plain.boxes[i].length);
  }
  // At 6 s its centre is at s 16 (x 19.5), its box 5 + 2 (0.3 + 3) = 11.6 m long; 3 s more at
  // 9 m/s reach 27 m further towards -x (straight on before the path's start).
  EXPECT_NEAR(plain.boxes[60].x, 19.5, 1e-6);
  EXPECT_NEAR(reach.boxes[60].length, 11.6 + 27.0, 1e-6);
  EXPECT_NEAR(reach.boxes[60].x, 19.5 - 13.5, 1e-6);
  EXPECT_NEAR(reach.boxes[60].y, 1.75, 1e-6);
  // Never more than 60 m: at 25 m/s, 75 m would be.
  const planner::MovingObstacle fast =
      predict_oncoming(st.path, oncoming_at(73.5, 25.0), 70.0, 3.5, 61, 0.1, m);
  EXPECT_NEAR(fast.boxes[60].length - plain.boxes[60].length, 60.0, 1e-6);
}

TEST(Prediction, TheTerminalReachStopsWhereItsPathTurnsAway) {
  // A car at x = 30 on J00toJ10 at 8 m/s that turns left at J10 (x 87.5) onto J10toJ11: at 6 s
  // its centre is at x 78, its box's front at 83.8. Its last box reaches on only as far as the
  // lane's centre stays within 0.25 m of the box's centre line: on the turn's radius of about
  // 14 m, about 2.7 m past the turn's start (x 90.2), where the 3 s would reach 24 m.
  const RoadNetwork net = RoadNetwork::load(std::string(TESTBED_MAPS) + "/urban_grid.net.xml");
  const RoutePath own = RoutePath::build(net, {"J00toJ10", "J10toJ11"}, 0, "test");
  Actor a = oncoming_at(30.0, 8.0);
  a.box = {30.0, -1.75, 0.0, 5.0, 1.8};
  PredictionMargins m;
  m.terminal = 3.0;
  const planner::MovingObstacle o = predict_on_own_path(own, a, 61, 0.1, m);
  const planner::PredictedBox& b = o.boxes.back();
  const double front_x = b.x + 0.5 * b.length * std::cos(b.heading);
  EXPECT_GT(front_x, 89.0);
  EXPECT_LT(front_x, 91.0);
  EXPECT_GT(b.length, 11.6 + 5.0);
  EXPECT_LT(b.length, 11.6 + 8.0);
}

}  // namespace
}  // namespace sim
