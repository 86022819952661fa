// The corridor builder on the project's maps (read from their .net.xml, no SUMO): straight
// lanes, a curve, a junction's internal lane, one parked car, cars on both sides leaving a gap,
// a blocked lane, the car-following cap and red lights; oncoming and crossing traffic predicted
// over the horizon.

#include <gtest/gtest.h>

#include <cmath>

#include "planner/corridor.hpp"
#include "planner/polyline.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/prediction.hpp"

#ifndef TESTBED_MAPS
#error "TESTBED_MAPS must point to maps/"
#endif

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;

struct Fixture {
  RoadNetwork net;
  RoutePath path;
  CorridorRequest req;
};

Fixture make(const std::string& map, const std::vector<std::string>& route, int lane, double pos,
             CorridorMode mode) {
  Fixture f{RoadNetwork::load(kMaps + "/" + map), {}, {}};
  f.path = RoutePath::build(f.net, route, lane, "test");
  const Lane* l = f.net.lane(route[0], lane);
  double h = 0.0;
  const Point2 p = lane_point(*l, pos, 0.0, &h);
  f.req.net = &f.net;
  f.req.path = &f.path;
  f.req.ego = {p.x, p.y, h, 0.0, 8.0, 0.0};
  f.req.s_hint = f.path.s_of(route[0], pos);
  f.req.mode = mode;
  f.req.target_speed = 10.0;
  f.req.min_width = 2 * planner::default_circles(f.req.vehicle).radius + 0.2;
  return f;
}

// Signed lateral offset of p from the reference (independent projection on the raw points).
double offset_of(const Polyline2& reference, Point2 p) {
  const planner::Polyline ref(reference, false);
  return ref.project(p, planner::ProjectionMethod::kLinear).dist;
}

// Width of the corridor at arc length s of the reference (left minus right offset there).
double width_at(const CorridorBuild& c, double s) {
  const planner::Polyline ref(c.reference, false);
  const planner::Polyline left(c.left, false), right(c.right, false);
  const Point2 p = ref.point_at(s);
  const double h = ref.heading_at(s);
  const Point2 a{p.x + 20 * std::sin(h), p.y - 20 * std::cos(h)},
      b{p.x - 20 * std::sin(h), p.y + 20 * std::cos(h)};
  const auto lu = left.crossings(a, b), ru = right.crossings(a, b);
  if (lu.empty() || ru.empty()) return NAN;
  return (lu.front() - ru.front()) * 40.0;
}

// Whether a right-side vertex p lies on the taper before the cut-out of the parked car below,
// whose inflated rear is at x = rear: the side steps in from -7 to -4.65 by a sixth every metre,
// step k covering (rear - 6 + k, rear - 5 + k]; a vertex on the wall between steps k and k + 1
// has either level.
bool on_taper_step(Point2 p, double rear) {
  const double j = p.x - (rear - 5.0);
  const bool wall = std::abs(j - std::round(j)) < 1e-6;
  const int k = wall ? static_cast<int>(std::round(j)) : static_cast<int>(std::ceil(j));
  auto level = [](int k) { return -7.0 + 2.35 * k / 6.0; };
  return std::abs(p.y - level(k)) < 1e-6 || (wall && std::abs(p.y - level(k + 1)) < 1e-6);
}

TEST(CorridorBuilder, StraightLaneOwnAndSameDirection) {
  Fixture f = make("straight_2lane.net.xml", {"E0", "E1"}, 0, 20.0, CorridorMode::kOwnLane);
  const CorridorBuild own = build_corridor(f.req);
  EXPECT_NEAR(own.ego_s, 20.0, 1e-6);
  EXPECT_LT(own.max_travel, 0.0);
  // Lane 0 of E0 is 3.5 m wide around y = -5.25.
  for (const Point2& p : own.left) EXPECT_NEAR(p.y, -3.5, 1e-6);
  for (const Point2& p : own.right) EXPECT_NEAR(p.y, -7.0, 1e-6);
  f.req.mode = CorridorMode::kSameDirection;
  const CorridorBuild both = build_corridor(f.req);
  for (const Point2& p : both.left) EXPECT_NEAR(p.y, 0.0, 1e-6);
  // Long enough for the horizon at the target speed.
  EXPECT_GT(planner::polyline_length(both.reference), 10.0 * 6.0);
}

TEST(CorridorBuilder, FollowsACurveAtHalfTheLaneWidth) {
  Fixture f =
      make("curvy.net.xml", {"approach", "curves", "exit"}, 0, 50.0, CorridorMode::kOwnLane);
  f.req.s_hint = f.path.s_of("curves", 60.0);
  const Lane* l = f.net.lane("curves", 0);
  double h;
  const Point2 p = lane_point(*l, 60.0, 0.0, &h);
  f.req.ego = {p.x, p.y, h, 0.0, 8.0, 0.0};
  const CorridorBuild c = build_corridor(f.req);
  EXPECT_NEAR(c.ego_s, f.path.s_of("curves", 60.0), 0.05);
  // Every boundary point is half a lane width from the centre line (the curve's radii are >= 25 m).
  for (const Point2& q : c.left) EXPECT_NEAR(offset_of(c.reference, q), 0.5 * l->width, 0.02);
  for (const Point2& q : c.right) EXPECT_NEAR(offset_of(c.reference, q), -0.5 * l->width, 0.02);
}

TEST(CorridorBuilder, RunsThroughTheJunctionsInternalLanes) {
  Fixture f = make("urban_grid.net.xml", {"J20toJ10", "J10toJ11", "J11toJ12"}, 0, 70.0,
                   CorridorMode::kOwnLane);
  bool internal = false;
  for (const PathPiece& p : f.path.pieces()) internal |= p.lane->internal;
  EXPECT_TRUE(internal);
  const CorridorBuild c = build_corridor(f.req);
  // The reference turns right by 90 degrees and has no gaps: its length is the window's.
  EXPECT_NEAR(planner::polyline_length(c.reference), c.window_s1 - c.window_s0, 1e-6);
  const double h0 =
      std::atan2(c.reference[1].y - c.reference[0].y, c.reference[1].x - c.reference[0].x);
  const size_t n = c.reference.size();
  const double h1 = std::atan2(c.reference[n - 1].y - c.reference[n - 2].y,
                               c.reference[n - 1].x - c.reference[n - 2].x);
  EXPECT_NEAR(std::remainder(h1 - h0, 2 * 3.14159265358979), -0.5 * 3.14159265358979, 0.05);
  // Left and right do not cross.
  EXPECT_FALSE(planner::polylines_intersect(c.left, c.right));
}

Actor parked(const RoadNetwork& net, const std::string& edge, int lane, double pos, double lat,
             double length = 4.6, double width = 1.8) {
  ParkedCar car;
  car.edge = edge;
  car.lane = lane;
  car.pos = pos;
  car.lat = lat;
  car.length = length;
  car.width = width;
  Actor a;
  a.id = "p" + std::to_string(static_cast<int>(pos));
  a.kind = Actor::Kind::kParked;
  a.box = parked_box(net, car);
  return a;
}

TEST(CorridorBuilder, CutsOneParkedCarOutOfTheRightBoundary) {
  Fixture f = make("straight_2lane.net.xml", {"E0", "E1"}, 0, 20.0, CorridorMode::kSameDirection);
  f.req.actors = {parked(f.net, "E0", 0, 60.0, -0.6)};
  f.req.obstacle_margin = 0.3;
  const CorridorBuild c = build_corridor(f.req);
  ASSERT_EQ(c.cut.size(), 1u);
  // Beside the car the right boundary sits at its inner side plus the margin:
  // lane centre -5.25, car centre -5.85, inner side -4.95, + 0.3 -> -4.65.
  double notch = -INFINITY;
  for (const Point2& p : c.right) {
    if (p.x > 58.0 && p.x < 62.0) notch = std::max(notch, p.y);
  }
  EXPECT_NEAR(notch, -4.65, 1e-6);
  // After the car, and more than 5 m before its inflated rear (60 - 2.3 - 0.3 = 57.4), the
  // right boundary is the road edge; on the 5 m before, it steps in by a sixth of the depth
  // (-7 -> -4.65) every metre.
  const double rear = 60.0 - 2.3 - 0.3;
  for (const Point2& p : c.right) {
    if (p.x < rear - 5.0 - 1e-6 || p.x > 65.0) {
      EXPECT_NEAR(p.y, -7.0, 1e-6);
    } else if (p.x > rear - 5.0 + 1e-6 && p.x < rear - 1e-6) {
      EXPECT_TRUE(on_taper_step(p, rear)) << p.x << " " << p.y;
    }
  }
  EXPECT_LT(c.max_travel, 0.0);  // still passable
}

// A taper first seen within the ego's stopping distance keeps only its steps beyond it: the car
// could neither stop before the others nor steer out by their depth (hersfeld_passable-90). One
// seen before is kept whole.
TEST(CorridorBuilder, TheTaperBeginsBeyondTheStoppingDistance) {
  Fixture f = make("straight_2lane.net.xml", {"E0", "E1"}, 0, 45.0, CorridorMode::kSameDirection);
  f.req.actors = {parked(f.net, "E0", 0, 60.0, -0.6)};
  f.req.obstacle_margin = 0.3;
  f.req.stop_distance = 5.0;
  const std::vector<std::string> none;
  f.req.cut_before = &none;
  const CorridorBuild c = build_corridor(f.req);
  ASSERT_EQ(c.cut.size(), 1u);
  // Steps begin at rear - 5 + k - 1 (rear 57.4) and are kept from 45 + 4 (front bumper) + 5 +
  // 0.5 = 54.5 on: steps 1-3 (52.4, 53.4, 54.4) are dropped, 4 and 5 kept.
  const double rear = 60.0 - 2.3 - 0.3, keep_from = 45.0 + 4.0 + 5.0 + 0.5;
  int kept = 0;
  for (const Point2& p : c.right) {
    if (p.x < rear - 5.0 - 1e-6 || p.x > rear - 1e-6) continue;
    if (p.x < rear - 2.0 - 1e-6) {
      EXPECT_NEAR(p.y, -7.0, 1e-6) << p.x;
    } else if (p.x > rear - 2.0 + 1e-6) {
      EXPECT_TRUE(on_taper_step(p, rear)) << p.x << " " << p.y;
      ++kept;
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(rear - 2.0, keep_from);  // step 4 begins beyond the stopping distance
  EXPECT_LT(rear - 3.0, keep_from);  // step 3 does not
  // Cut out before: every step is there again, the first at a sixth of the depth.
  const std::vector<std::string> before = c.cut;
  f.req.cut_before = &before;
  const CorridorBuild again = build_corridor(f.req);
  auto y_at = [](const Polyline2& side, double x) -> double {  // on the segment across x
    for (size_t k = 0; k + 1 < side.size(); ++k) {
      const Point2 a = side[k], b = side[k + 1];
      if (a.x <= x && b.x > x) return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
    }
    return NAN;
  };
  EXPECT_NEAR(y_at(c.right, rear - 4.5), -7.0, 1e-6);
  EXPECT_NEAR(y_at(again.right, rear - 4.5), -7.0 + 2.35 / 6.0, 1e-6);
}

TEST(CorridorBuilder, CarsOnBothSidesLeaveTheGap) {
  Fixture f = make("narrow_street.net.xml", {"S0", "S1"}, 0, 10.0, CorridorMode::kOwnLane);
  f.req.obstacle_margin = 0.2;
  f.req.actors = {parked(f.net, "S0", 0, 50.0, -2.6), parked(f.net, "S0", 0, 51.0, 2.6)};
  const CorridorBuild c = build_corridor(f.req);
  ASSERT_EQ(c.cut.size(), 2u);
  // 7.2 m lane, cars 1.8 m wide at +-2.6 leave [-1.7, 1.7]; with 0.2 m margins 3.0 m.
  EXPECT_NEAR(width_at(c, 50.5 - c.window_s0), 3.0, 1e-6);
  EXPECT_NEAR(width_at(c, 30.0 - c.window_s0), 7.2, 1e-6);
  EXPECT_LT(c.max_travel, 0.0);
}

TEST(CorridorBuilder, EndsBeforeABlockedLane) {
  Fixture f = make("narrow_street.net.xml", {"S0", "S1"}, 0, 10.0, CorridorMode::kOwnLane);
  f.req.actors = {parked(f.net, "S0", 0, 70.0, -1.3, 6.5, 2.4), parked(f.net, "S0", 0, 71.0, 2.6)};
  const CorridorBuild c = build_corridor(f.req);
  // Beside the van (inflated rear at 70 - 3.25 - 0.3 = 66.45) 3.4 m are left; the parked car
  // opposite (inflated rear at 71 - 2.3 - 0.3 = 68.4) closes the gap: stop 0.3 m before that,
  // or before its taper (at most 5 m) where the taper already narrows the corridor too much.
  ASSERT_GE(c.max_travel, 0.0);
  EXPECT_LE(c.ego_s + c.max_travel, 68.4 - 0.3 + 1e-6);
  EXPECT_GE(c.ego_s + c.max_travel, 68.4 - 0.3 - 5.0 - 1e-6);
  EXPECT_EQ(c.stop.reason, StopReason::kBlocked) << sentence(c.stop);
  EXPECT_FALSE(planner::polylines_intersect(c.left, c.right));
}

TEST(CorridorBuilder, CapsTheTargetSpeedBehindALeadAndStopsAtRed) {
  Fixture f = make("straight_2lane.net.xml", {"E0", "E1"}, 0, 20.0, CorridorMode::kOwnLane);
  Actor lead;
  lead.id = "lead";
  lead.kind = Actor::Kind::kTraffic;
  lead.box = {40.0, -5.25, 0.0, 5.0, 1.8};
  lead.speed = 3.0;
  f.req.actors = {lead};
  const CorridorBuild c = build_corridor(f.req);
  EXPECT_EQ(c.lead_id, "lead");
  EXPECT_NEAR(c.lead_gap, 40.0 - 2.5 - (20.0 + 4.0), 1e-6);
  EXPECT_LT(c.target_speed, 8.0);  // IDM brakes at 8 m/s this close
  EXPECT_GE(c.max_travel, 0.0);
  // A vehicle in the other lane is not a lead.
  f.req.actors[0].box.y = -1.75;
  EXPECT_TRUE(build_corridor(f.req).lead_id.empty());
  // Red light 30 m ahead: stop a metre before the line.
  f.req.actors.clear();
  f.req.signal_distance = 30.0;
  f.req.signal_state = 'r';
  const CorridorBuild red = build_corridor(f.req);
  EXPECT_NEAR(red.max_travel, 4.0 + 30.0 - 1.0, 1e-9);
  f.req.signal_state = 'G';
  EXPECT_LT(build_corridor(f.req).max_travel, 0.0);
}

TEST(Idm, FreeRoadAndStandstill) {
  const IdmParams p;
  EXPECT_NEAR(idm_acceleration(0.0, 10.0, 1e6, 0.0, p), p.accel, 1e-9);
  EXPECT_LT(idm_acceleration(10.0, 10.0, 5.0, 0.0, p), -p.decel);
  EXPECT_NEAR(idm_acceleration(10.0, 10.0, 1e6, 10.0, p), 0.0, 1e-6);
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

using planner::kPi;

Actor traffic(const std::string& id, OrientedBox box, double speed) {
  Actor a;
  a.id = id;
  a.kind = Actor::Kind::kTraffic;
  a.box = box;
  a.speed = speed;
  return a;
}

// The ego at 5 m on J00toJ10 (x = 8.5, y = -1.75, heading +x; the lane starts at x = 3.5); the
// opposite lane at y = +1.75 (heading -x).
TEST(CorridorBuilder, PredictsOncomingTrafficAlongTheRouteInsteadOfCuttingItOut) {
  Fixture f =
      make("urban_grid.net.xml", {"J00toJ10", "J10toJ20"}, 0, 5.0, CorridorMode::kWholeRoad);
  f.req.obstacle_margin = 0.3;
  f.req.horizon = 6.0;
  f.req.dt = 0.1;
  f.req.actors = {traffic("oncoming", {60.0, 1.75, kPi, 5.0, 1.8}, 9.0)};
  const CorridorBuild c = build_corridor(f.req);
  EXPECT_TRUE(c.cut.empty());
  ASSERT_EQ(c.moving.size(), 1u);
  const planner::MovingObstacle& o = c.moving[0];
  EXPECT_EQ(o.id, "oncoming");
  ASSERT_EQ(o.boxes.size(), 61u);
  for (int i = 0; i < 61; i += 10) {
    const double t = 0.1 * i;
    SCOPED_TRACE("t = " + std::to_string(t));
    EXPECT_NEAR(o.boxes[i].x, 60.0 - 9.0 * t, 1e-6);  // straight road: 9 m/s towards the ego
    EXPECT_NEAR(o.boxes[i].y, 1.75, 1e-6);
    EXPECT_NEAR(std::remainder(o.boxes[i].heading - kPi, 2 * kPi), 0.0, 1e-9);
    EXPECT_NEAR(o.boxes[i].length, 5.0 + 2 * (0.3 + 0.5 * t), 1e-9);
    EXPECT_NEAR(o.boxes[i].width, 1.8 + 2 * 0.3, 1e-9);
  }
  // The swept model cuts it out of the corridor instead and predicts nothing.
  f.req.predict_oncoming = false;
  const CorridorBuild swept = build_corridor(f.req);
  EXPECT_EQ(swept.cut, std::vector<std::string>{"oncoming"});
  EXPECT_TRUE(swept.moving.empty());
  // Once it has passed the ego's rear, it is no longer predicted.
  f.req.predict_oncoming = true;
  f.req.actors[0].box.x = 4.0;  // path s 0.5: its front 3.0 m, behind the rear bumper - 1 m (3.1)
  EXPECT_TRUE(build_corridor(f.req).moving.empty());
}

TEST(CorridorBuilder, PredictsSameDirectionTrafficBesideTheEgo) {
  // Ego in lane 0 of E0 (centre y = -5.25) at x = 20; lane 1 (centre y = -1.75) beside it.
  Fixture f = make("straight_2lane.net.xml", {"E0", "E1"}, 0, 20.0, CorridorMode::kSameDirection);
  f.req.obstacle_margin = 0.3;
  f.req.actors = {traffic("beside", {30.0, -1.75, 0.0, 5.0, 1.8}, 7.0),
                  traffic("lead", {50.0, -5.25, 0.0, 5.0, 1.8}, 6.0),
                  traffic("far_behind", {0.0, -1.75, 0.0, 5.0, 1.8}, 7.0)};
  const CorridorBuild c = build_corridor(f.req);
  // The car in the ego's lane is the lead of the car-following rule, not an obstacle in time;
  // the one beside is predicted along the lane at its speed; one more than 15 m behind is not.
  EXPECT_EQ(c.lead_id, "lead");
  ASSERT_EQ(c.moving.size(), 1u);
  const planner::MovingObstacle& o = c.moving[0];
  EXPECT_EQ(o.id, "beside");
  for (int i = 0; i < static_cast<int>(o.boxes.size()); i += 10) {
    const double t = 0.1 * i;
    SCOPED_TRACE("t = " + std::to_string(t));
    EXPECT_NEAR(o.boxes[i].x, 30.0 + 7.0 * t, 1e-6);
    EXPECT_NEAR(o.boxes[i].y, -1.75, 1e-6);
    EXPECT_NEAR(std::remainder(o.boxes[i].heading, 2 * kPi), 0.0, 1e-9);
    EXPECT_NEAR(o.boxes[i].length, 5.0 + 2 * (0.3 + 0.5 * t), 1e-9);
  }
}

TEST(Prediction, FollowsTheActorsOwnLanesThroughItsTurn) {
  // A car on J00toJ10 (lane centre y = -1.75, eastwards) at x = 70, 8 m/s, that turns left at
  // J10 onto J10toJ11 (lane centre x = 101.75, northwards).
  const RoadNetwork net = RoadNetwork::load(kMaps + "/urban_grid.net.xml");
  const RoutePath own = RoutePath::build(net, {"J00toJ10", "J10toJ11"}, 0, "test");
  Actor a = traffic("turning", {70.0, -1.75, 0.0, 5.0, 1.8}, 8.0);
  PredictionMargins m;
  const planner::MovingObstacle o = predict_on_own_path(own, a, 61, 0.1, m);
  ASSERT_EQ(o.boxes.size(), 61u);
  // At t = 1 s still on its street, 8 m on.
  EXPECT_NEAR(o.boxes[10].x, 78.0, 1e-6);
  EXPECT_NEAR(o.boxes[10].y, -1.75, 1e-6);
  // Its path's arc length at t: 8 t past where it was; after the turn (t = 6 s: 48 m on) it is
  // on the northbound lane, heading north, where straight on would put it at x = 118.
  const Point2 c = own.point_at(own.project_near({70.0, -1.75}, 0.0, 0.0, 100.0).s + 48.0);
  EXPECT_NEAR(o.boxes[60].x, c.x, 1e-6);
  EXPECT_NEAR(o.boxes[60].y, c.y, 1e-6);
  EXPECT_NEAR(o.boxes[60].x, 101.75, 1e-6);
  EXPECT_GT(o.boxes[60].y, 12.5);
  EXPECT_NEAR(std::remainder(o.boxes[60].heading - 0.5 * kPi, 2 * kPi), 0.0, 1e-6);
}

// The car of the test above (J00toJ10 at x = 70, 8 m/s, turning left at J10): its box grows by
// 0.5 m per second before and behind, but in the turn (on the junction's internal lane) only as
// far as its lane's centre line stays within 0.25 m of the box's own centre line. A straight
// box up to 11 m long in a turn reached across its inside into the lane beside
// (berlin_passable-15: an oncoming car turning in at a corner ahead of an ego passing a parked
// car). Fails with the growth uncapped.
TEST(Prediction, AGrowingBoxKeepsToItsLaneInATurn) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/urban_grid.net.xml");
  const RoutePath own = RoutePath::build(net, {"J00toJ10", "J10toJ11"}, 0, "test");
  const Actor a = traffic("turning", {70.0, -1.75, 0.0, 5.0, 1.8}, 8.0);
  const planner::MovingObstacle o = predict_on_own_path(own, a, 61, 0.1, {});
  const double car = 5.0 + 2 * 0.3;
  int in_turn = 0;
  double shortened = 0.0;
  for (size_t i = 0; i < o.boxes.size(); ++i) {
    const planner::PredictedBox& b = o.boxes[i];
    const double grown = car + 2 * 0.5 * 0.1 * i;
    EXPECT_GE(b.length, car - 1e-9) << i;  // never shorter than the car and margin
    EXPECT_LE(b.length, grown + 1e-9) << i;
    const double s = own.project_near({b.x, b.y}, 0.0, 0.0, own.length()).s;
    if (!own.pieces()[own.piece_at(s)].lane->internal) {
      EXPECT_NEAR(b.length, grown, 1e-9) << i;  // on its lanes before and after the turn
      continue;
    }
    ++in_turn;
    shortened = std::max(shortened, grown - b.length);
    if (b.length <= car + 1e-9) continue;  // no room to grow at all
    // The path at the box's two ends is within 0.25 m of its centre line.
    const double nx = -std::sin(b.heading), ny = std::cos(b.heading);
    for (const double end : {-0.5 * b.length, 0.5 * b.length}) {
      const Point2 p = own.point_at(s + end);
      EXPECT_LT(std::abs((p.x - b.x) * nx + (p.y - b.y) * ny), 0.25 + 0.05) << i;
    }
  }
  EXPECT_GT(in_turn, 5);
  EXPECT_GT(shortened, 1.0);  // in the turn it is metres shorter than it would have grown
}

TEST(Prediction, AnOffsetFromTheLaneCentreFadesBackToItInTwoSeconds) {
  // The car of the test above, 0.8 m left of its lane's centre (y = -1.75).
  const RoadNetwork net = RoadNetwork::load(kMaps + "/urban_grid.net.xml");
  const RoutePath own = RoutePath::build(net, {"J00toJ10", "J10toJ11"}, 0, "test");
  const Actor a = traffic("wide", {40.0, -0.95, 0.0, 5.0, 1.8}, 8.0);
  const planner::MovingObstacle o = predict_on_own_path(own, a, 61, 0.1, {});
  EXPECT_NEAR(o.boxes[0].y, -0.95, 1e-6);  // where it is
  EXPECT_NEAR(o.boxes[10].y, -1.75 + 0.4, 1e-6);
  EXPECT_NEAR(o.boxes[10].x, 48.0, 1e-6);
  EXPECT_NEAR(o.boxes[20].y, -1.75, 1e-6);
  EXPECT_NEAR(o.boxes[25].y, -1.75, 1e-6);
  // More than a metre off counts as a metre.
  const Actor far = traffic("far", {40.0, 0.25, 0.0, 5.0, 1.8}, 8.0);
  EXPECT_NEAR(predict_on_own_path(own, far, 61, 0.1, {}).boxes[0].y, -0.75, 1e-6);
}

// The car above, at 12 m/s, turns from J00toJ10 into J10toJ11 (northbound, lane centre
// x = 101.75), where the ego stands 20 m along the lane: predicted on, it would drive through it.
TEST(Prediction, AVehicleTurningInBehindTheEgoIsHeldBehindIt) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/urban_grid.net.xml");
  const RoutePath own = RoutePath::build(net, {"J00toJ10", "J10toJ11"}, 0, "test");
  const RoutePath route = RoutePath::build(net, {"J10toJ11", "J11toJ12"}, 0, "test");
  const double ego_s = 20.0, rear = ego_s - 0.9, lane_half = 1.75;
  const Actor a = traffic("turning", {70.0, -1.75, 0.0, 5.0, 1.8}, 12.0);
  const planner::MovingObstacle free = predict_on_own_path(own, a, 61, 0.1, {});
  planner::MovingObstacle held = free;
  hold_behind(route, ego_s, rear, lane_half, &held);
  // Free, its last box is past the ego (the test can fail); held, no box is in the lane
  // beyond the ego's rear, and the boxes before it turned in are as predicted.
  const auto along = [&](const planner::PredictedBox& b) {
    return route.project_near({b.x, b.y}, ego_s, 60.0, 60.0);
  };
  EXPECT_GT(along(free.boxes[60]).s, rear);
  int first_held = -1;
  for (int i = 0; i < 61; ++i) {
    const planner::PredictedBox &b = held.boxes[i], &f = free.boxes[i];
    const planner::Projection p = along(b);
    if (std::abs(p.dist) < lane_half) {
      EXPECT_LT(p.s + 0.5 * b.length, rear + 1e-9) << i;
    }
    if (first_held < 0 && (b.x != f.x || b.y != f.y)) first_held = i;
  }
  ASSERT_GT(first_held, 10);  // it first drives on towards the junction
  for (int i = first_held; i < 61; ++i) EXPECT_EQ(held.boxes[i].y, held.boxes[first_held].y);
  // A car that goes straight on through the junction never joins the ego's lane: left alone.
  const RoutePath on = RoutePath::build(net, {"J00toJ10", "J10toJ20"}, 0, "test");
  const planner::MovingObstacle straight = predict_on_own_path(on, a, 61, 0.1, {});
  planner::MovingObstacle kept = straight;
  hold_behind(route, ego_s, rear, lane_half, &kept);
  for (int i = 0; i < 61; ++i) EXPECT_EQ(kept.boxes[i].x, straight.boxes[i].x);
}

TEST(Prediction, AFootprintIsInItsLaneOnlyWithEveryCorner) {
  // Lane 0 of E0: 3.5 m wide around y = -5.25, along +x.
  const RoadNetwork net = RoadNetwork::load(kMaps + "/straight_2lane.net.xml");
  const RoutePath path = RoutePath::build(net, {"E0", "E1"}, 0, "test");
  const planner::VehicleParams car;  // 1.9 m wide
  const auto at = [&](double y, double heading) {
    return footprint({20.0, y, heading, 0.0, 0.0, 0.0}, car);
  };
  EXPECT_TRUE(footprint_in_lane(path, 20.0, at(-5.25, 0.0)));
  EXPECT_TRUE(footprint_in_lane(path, 20.0, at(-5.25 + 0.75, 0.0)));  // 0.05 m to spare
  EXPECT_FALSE(footprint_in_lane(path, 20.0, at(-5.25 + 0.85, 0.0)));
  EXPECT_FALSE(footprint_in_lane(path, 20.0, at(-5.25 - 0.85, 0.0)));
  // Turned 0.5 rad on the lane's centre, its front left corner is 2.7 m left of it.
  EXPECT_FALSE(footprint_in_lane(path, 20.0, at(-5.25, 0.5)));
}

TEST(Prediction, FindsAnActorFarAlongItsOwnPath) {
  // The adapter's path of a car starts at its current edge's start; on a long edge it can be
  // far along it, past a bend. A car that has turned left onto J20toJ21 (lane centre
  // x = 201.75, northwards), over 200 m along its path, is predicted from where it is: a
  // projection onto only the path's first 100 m (straight east) put it where that line's
  // extension passes, and hersfeld_passable-42's oncoming car 3.9 m behind and 1 m beside where
  // it was: the ego, planning around the prediction, drove into it.
  const RoadNetwork net = RoadNetwork::load(kMaps + "/urban_grid.net.xml");
  const RoutePath own = RoutePath::build(net, {"J00toJ10", "J10toJ20", "J20toJ21"}, 0, "test");
  const Actor a = traffic("far", {201.75, 30.0, 0.5 * kPi, 5.0, 1.8}, 8.0);
  const planner::MovingObstacle o = predict_on_own_path(own, a, 61, 0.1, PredictionMargins{});
  ASSERT_EQ(o.boxes.size(), 61u);
  EXPECT_NEAR(o.boxes[0].x, 201.75, 1e-6);
  EXPECT_NEAR(o.boxes[0].y, 30.0, 1e-6);
  EXPECT_NEAR(o.boxes[10].x, 201.75, 1e-6);
  EXPECT_NEAR(o.boxes[10].y, 38.0, 1e-6);
}

TEST(CorridorBuilder, PredictsCrossingTrafficStraightOn) {
  Fixture f =
      make("urban_grid.net.xml", {"J00toJ10", "J10toJ20"}, 0, 5.0, CorridorMode::kWholeRoad);
  f.req.obstacle_margin = 0.3;
  // Across the road 30 m ahead, heading north at 5 m/s.
  f.req.actors = {traffic("crossing", {35.0, -5.0, 0.5 * kPi, 4.0, 1.8}, 5.0)};
  const CorridorBuild c = build_corridor(f.req);
  ASSERT_EQ(c.moving.size(), 1u);
  const planner::MovingObstacle& o = c.moving[0];
  EXPECT_NEAR(o.boxes[20].x, 35.0, 1e-9);
  EXPECT_NEAR(o.boxes[20].y, -5.0 + 5.0 * 2.0, 1e-9);
  EXPECT_NEAR(o.boxes[20].heading, 0.5 * kPi, 1e-12);
}

TEST(Prediction, GoesOnStraightBeforeTheRoutesStart) {
  Fixture f =
      make("urban_grid.net.xml", {"J00toJ10", "J10toJ20"}, 0, 5.0, CorridorMode::kWholeRoad);
  // 5 m along the route, 1 m left of it, at 10 m/s: after 1 s, 5 m before the route's start.
  const Actor a = traffic("a", {8.5, -0.75, kPi, 4.0, 1.8}, 10.0);
  const planner::MovingObstacle o = predict_oncoming(f.path, a, 5.0, 1.0, 11, 0.1, {});
  const Point2 start = f.path.point_at(0.0);
  const double h = f.path.heading_at(0.0);
  EXPECT_NEAR(o.boxes[10].x, start.x - 5.0 * std::cos(h) - std::sin(h), 1e-9);
  EXPECT_NEAR(o.boxes[10].y, start.y - 5.0 * std::sin(h) + std::cos(h), 1e-9);
  EXPECT_NEAR(o.boxes[0].x, f.path.point_at(5.0).x - std::sin(h), 1e-9);
}

}  // namespace
}  // namespace sim
