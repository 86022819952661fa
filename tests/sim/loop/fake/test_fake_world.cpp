// The test doubles themselves: roads made in memory have the geometry they promise, and the
// fake world moves its scripted vehicles and reports its light as documented.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fake_roads.hpp"
#include "fake_world.hpp"
#include "sim/io/errors.hpp"

namespace sim {
namespace {

TEST(FakeRoads, StraightAndCurvedLanes) {
  const RoadNetwork s = fake::straight_road(120.0, 2, 3.5);
  ASSERT_EQ(s.lanes().size(), 2u);
  EXPECT_DOUBLE_EQ(s.lane("E0", 1)->shape.front().y, 3.5);
  EXPECT_DOUBLE_EQ(s.lane("E0", 0)->length, 120.0);
  const RoadNetwork c = fake::curved_road(25.0, M_PI / 2);
  const Lane& l = *c.lane("E0", 0);
  for (const Point2& p : l.shape) EXPECT_NEAR(std::hypot(p.x, p.y - 25.0), 25.0, 1e-9);
  EXPECT_NEAR(l.shape.back().x, 25.0, 1e-9);
  EXPECT_NEAR(l.shape.back().y, 25.0, 1e-9);
}

TEST(FakeRoads, ParseErrorsNameTheNetwork) {
  try {
    RoadNetwork::parse("<net><edge", "my network");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("my network"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RoadNetwork::parse("<net/>", "empty"), InputError);  // no lanes
}

TEST(FakeWorld, MovesScriptedVehiclesAndReportsTheLight) {
  const RoadNetwork net = fake::straight_road(200.0);
  Scenario sc;
  sc.file = "in memory";
  sc.ego.route = {"E0"};
  ParkedCar p;
  p.id = "parked_0";
  p.edge = "E0";
  p.pos = 90.0;
  sc.parked = {p};
  fake::FakeWorld w(0.1);
  Actor a;
  a.id = "car";
  a.box = {10.0, 0.0, 0.0, 4.6, 1.8};
  a.speed = 4.0;
  w.add_actor(a);
  w.set_signal({"tl", 50.0, {{0.0, 'r'}, {1.0, 'G'}}});
  w.start(sc, net, {{20.0, 0.0, 0.0, 0.0, 0.0, 0.0}, "E0", 0});
  std::vector<Actor> seen = w.actors();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].kind, ActorKind::kParked);
  EXPECT_DOUBLE_EQ(seen[0].box.x, 90.0);
  SignalAhead s = w.signal_ahead();
  EXPECT_TRUE(s.present);
  EXPECT_EQ(s.state, 'r');
  EXPECT_NEAR(s.distance, 50.0 - 20.0 - 4.0, 1e-9);  // from the front bumper
  for (int k = 0; k < 10; ++k) {
    w.set_ego({{30.0, 0.0, 0.0, 0.0, 0.0, 0.0}, "E0", 0});
    w.step();
  }
  EXPECT_NEAR(w.time(), 1.0, 1e-12);
  seen = w.actors();
  EXPECT_NEAR(seen[1].box.x, 14.0, 1e-9);
  s = w.signal_ahead();
  EXPECT_EQ(s.state, 'G');
  EXPECT_NEAR(s.distance, 16.0, 1e-9);
  w.set_ego({{47.0, 0.0, 0.0, 0.0, 0.0, 0.0}, "E0", 0});  // front bumper past the line
  EXPECT_FALSE(w.signal_ahead().present);
  EXPECT_EQ(w.ego_log().size(), 12u);
}

// A held vehicle brakes at 3 m/s^2 to stop with its front bumper at the hold's point and drives
// on at its speed once the hold is lifted.
TEST(FakeWorld, AHeldVehicleStopsAtThePointAndDrivesOnWhenReleased) {
  const RoadNetwork net = fake::straight_road(200.0);
  Scenario sc;
  sc.file = "in memory";
  sc.ego.route = {"E0"};
  fake::FakeWorld w(0.1);
  Actor a;
  a.id = "car";
  a.box = {10.0, 0.0, 0.0, 4.6, 1.8};  // front bumper at 12.3
  a.speed = 6.0;
  w.add_actor(a);
  w.start(sc, net, {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, "E0", 0});
  w.hold_traffic({{"car", 40.0, 0.0}});
  for (int k = 0; k < 100; ++k) w.step();
  Actor now = w.actors()[0];
  EXPECT_LT(now.speed, 1e-6);
  EXPECT_NEAR(now.box.x + 2.3, 40.0, 1e-6);
  ASSERT_EQ(w.hold_log().size(), 1u);
  w.hold_traffic({});
  const double x0 = now.box.x;
  for (int k = 0; k < 10; ++k) w.step();
  now = w.actors()[0];
  EXPECT_EQ(now.speed, 6.0);
  EXPECT_NEAR(now.box.x, x0 + 6.0, 1e-9);
}

}  // namespace
}  // namespace sim
