// The typed glue of the loop: each enum's string table both ways, and the corridor builder's
// stop-reason sentences, produced by the builder itself on a road made in memory, mapped onto
// StopReason.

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

TEST(StopReasons, TheBuildersSentencesMapOntoTheEnum) {
  Road r = road(300.0, 20.0);
  EXPECT_EQ(stop_reason_of(build_corridor(r.req).stop_reason), StopReason::kNone);
  r.req.signal_distance = 40.0;
  r.req.signal_id = "J7";
  r.req.signal_state = 'r';
  CorridorBuild c = build_corridor(r.req);
  EXPECT_EQ(stop_reason_of(c.stop_reason), StopReason::kRedLight) << c.stop_reason;
  r.req.signal_state = 'y';
  c = build_corridor(r.req);
  EXPECT_EQ(stop_reason_of(c.stop_reason), StopReason::kYellowLight) << c.stop_reason;
  r.req.signal_distance = -1.0;
  r.req.actors = {vehicle("lead", ActorKind::kTraffic, 40.0, 0.0, 2.0)};
  c = build_corridor(r.req);
  EXPECT_EQ(stop_reason_of(c.stop_reason), StopReason::kBehindLead) << c.stop_reason;
  r.req.actors = {vehicle("p0", ActorKind::kParked, 50.0, 0.0, 0.0)};
  c = build_corridor(r.req);
  EXPECT_EQ(stop_reason_of(c.stop_reason), StopReason::kBlocked) << c.stop_reason;
  Road end = road(40.0, 20.0);
  c = build_corridor(end.req);
  EXPECT_EQ(stop_reason_of(c.stop_reason), StopReason::kEndOfRoute) << c.stop_reason;
}

TEST(StopReasons, OncomingTrafficAndUnknownSentences) {
  EXPECT_EQ(stop_reason_of("corridor blocked 12.500000 m ahead by oncoming traffic"),
            StopReason::kBlockedByOncoming);
  EXPECT_EQ(stop_reason_of("corridor blocked 12.500000 m ahead"), StopReason::kBlocked);
  EXPECT_EQ(stop_reason_of("turn of radius 3 m 10 m ahead, tighter than the car's turning "
                           "radius 5 m"),
            StopReason::kTightTurn);
  EXPECT_EQ(stop_reason_of("corridor folds 8 m ahead"), StopReason::kCorridorFolds);
  EXPECT_EQ(stop_reason_of("something new"), StopReason::kOther);
  EXPECT_EQ(stop_reason_of(""), StopReason::kNone);
  // Each name is the start of the sentences it stands for.
  for (StopReason s : {StopReason::kBlocked, StopReason::kTightTurn, StopReason::kEndOfRoute,
                       StopReason::kBehindLead, StopReason::kRedLight, StopReason::kYellowLight,
                       StopReason::kCorridorFolds})
    EXPECT_EQ(stop_reason_of(std::string(to_string(s)) + " 1 m"), s) << to_string(s);
}

}  // namespace
}  // namespace sim
