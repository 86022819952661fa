// The typed glue of the loop: each enum's string table both ways, the stop reasons (and their
// details) the corridor builder sets on a road made in memory, and the sentences made from them.

#include <gtest/gtest.h>

#include "fake/fake_roads.hpp"
#include "sim/loop/actor.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/stop_reason.hpp"
#include "sim/scenario/outcome.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {
namespace {

TEST(Tables, OutcomeNamesRoundTrip) {
  const std::vector<std::pair<Outcome, std::string>> all = {
      {Outcome::kSuccess, "success"},  {Outcome::kCollision, "collision"},
      {Outcome::kOffRoad, "off_road"}, {Outcome::kTimeout, "timeout"},
      {Outcome::kStuck, "stuck"},      {Outcome::kPlannerFailure, "planner_failure"},
      {Outcome::kError, "error"}};
  for (const auto& [o, name] : all) {
    EXPECT_EQ(to_string(o), name);
    EXPECT_EQ(outcome_from_string(name), o);
    EXPECT_TRUE(is_outcome(name));  // what scenario files may expect
  }
  EXPECT_FALSE(outcome_from_string("Success"));
  EXPECT_FALSE(is_outcome(""));
}

TEST(Tables, ActorKindNamesRoundTrip) {
  EXPECT_STREQ(to_string(ActorKind::kParked), "parked");
  EXPECT_STREQ(to_string(ActorKind::kTraffic), "traffic");
  EXPECT_EQ(actor_kind_from_string("parked"), ActorKind::kParked);
  EXPECT_EQ(actor_kind_from_string("traffic"), ActorKind::kTraffic);
  EXPECT_FALSE(actor_kind_from_string("bus"));
}

struct Road {
  RoadNetwork net;
  RoutePath path;
  CorridorRequest req;
};

// The ego at x0 on a straight one-lane road of `length` metres, at 8 m/s.
Road road(double length, double x0) {
  Road r{fake::straight_road(length), {}, {}};
  r.path = RoutePath::build(r.net, {"E0"}, 0, "test");
  r.req.net = &r.net;
  r.req.path = &r.path;
  r.req.ego = {x0, 0.0, 0.0, 0.0, 8.0, 0.0};
  r.req.s_hint = x0;
  r.req.mode = CorridorMode::kOwnLane;
  r.req.target_speed = 10.0;
  r.req.min_width = 2 * planner::default_circles(r.req.vehicle).radius + 0.2;
  return r;
}

Actor vehicle(const std::string& id, ActorKind kind, double x, double y, double speed) {
  Actor a;
  a.id = id;
  a.kind = kind;
  a.box = {x, y, 0.0, 4.6, 1.8};
  a.speed = speed;
  return a;
}

TEST(StopReasons, TheBuilderSetsTheReasonAndItsDetails) {
  Road r = road(300.0, 20.0);
  CorridorBuild c = build_corridor(r.req);
  EXPECT_EQ(c.stop.reason, StopReason::kNone);
  EXPECT_EQ(sentence(c.stop), "");
  r.req.signal_distance = 40.0;
  r.req.signal_id = "J7";
  r.req.signal_state = 'r';
  c = build_corridor(r.req);
  EXPECT_EQ(c.stop.reason, StopReason::kRedLight) << sentence(c.stop);
  EXPECT_EQ(c.stop.id, "J7");
  EXPECT_EQ(sentence(c.stop), "red light J7");
  r.req.signal_state = 'y';
  c = build_corridor(r.req);
  EXPECT_EQ(c.stop.reason, StopReason::kYellowLight) << sentence(c.stop);
  EXPECT_EQ(sentence(c.stop), "yellow light J7");
  r.req.signal_distance = -1.0;
  r.req.actors = {vehicle("lead", ActorKind::kTraffic, 40.0, 0.0, 2.0)};
  c = build_corridor(r.req);
  EXPECT_EQ(c.stop.reason, StopReason::kBehindLead) << sentence(c.stop);
  EXPECT_EQ(c.stop.id, "lead");
  EXPECT_EQ(sentence(c.stop), "behind lead");
  r.req.actors = {vehicle("p0", ActorKind::kParked, 50.0, 0.0, 0.0)};
  c = build_corridor(r.req);
  EXPECT_EQ(c.stop.reason, StopReason::kBlocked) << sentence(c.stop);
  // The front bumper stops 0.3 m before where the corridor narrows.
  EXPECT_NEAR(c.stop.distance, c.max_travel + 0.3, 1e-9);
  EXPECT_EQ(sentence(c.stop), "corridor blocked " + std::to_string(c.stop.distance) + " m ahead");
  Road end = road(40.0, 20.0);
  c = build_corridor(end.req);
  EXPECT_EQ(c.stop.reason, StopReason::kEndOfRoute) << sentence(c.stop);
  EXPECT_EQ(sentence(c.stop), "end of the route");
}

TEST(StopReasons, SentencesCarryTheDetails) {
  EXPECT_EQ(sentence(TravelStop::ahead(StopReason::kBlockedByOncoming, 12.5)),
            "corridor blocked 12.500000 m ahead by oncoming traffic");
  EXPECT_EQ(sentence(TravelStop::ahead(StopReason::kBlocked, 12.5)),
            "corridor blocked 12.500000 m ahead");
  EXPECT_EQ(sentence(TravelStop::tight_turn(10.25, 3.5, 5.0)),
            "turn of radius 3.5 m 10.25 m ahead, tighter than the car's turning radius 5 m");
  EXPECT_EQ(sentence(TravelStop::ahead(StopReason::kCorridorFolds, 8.0)),
            "corridor folds 8.000000 m ahead");
  EXPECT_EQ(sentence(TravelStop::of(StopReason::kEndOfRoute)), "end of the route");
  EXPECT_EQ(sentence(TravelStop::named(StopReason::kBehindLead, "veh3")), "behind veh3");
  EXPECT_EQ(sentence(TravelStop::named(StopReason::kRedLight, "J3")), "red light J3");
  EXPECT_EQ(sentence(TravelStop::named(StopReason::kYellowLight, "J3")), "yellow light J3");
  EXPECT_EQ(sentence(TravelStop{}), "");
}

TEST(StopReasons, NamesRoundTrip) {
  const std::vector<std::pair<StopReason, std::string>> all = {
      {StopReason::kNone, "none"},
      {StopReason::kBlocked, "blocked"},
      {StopReason::kBlockedByOncoming, "blocked_by_oncoming"},
      {StopReason::kTightTurn, "tight_turn"},
      {StopReason::kEndOfRoute, "end_of_route"},
      {StopReason::kBehindLead, "behind_lead"},
      {StopReason::kRedLight, "red_light"},
      {StopReason::kYellowLight, "yellow_light"},
      {StopReason::kCorridorFolds, "corridor_folds"}};
  for (const auto& [r, name] : all) {
    EXPECT_EQ(to_string(r), name);
    EXPECT_EQ(stop_reason_from_string(name), r);
  }
  EXPECT_FALSE(stop_reason_from_string("red light"));
  EXPECT_FALSE(stop_reason_from_string(""));
}

}  // namespace
}  // namespace sim
