// The checks of a scenario against its map: routes that exist and connect, starts, goals,
// parked cars and flows on lanes that are there, and a start that does not end the run.

#include <cmath>
#include <sstream>

#include "scenario_reader.hpp"
#include "sim/io/geometry.hpp"
#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {
namespace {

using scenario_yaml::Reader;

// Every edge of `route` in the map, each connected to the one before.
void check_route(const Reader& r, const RoadNetwork& net, const std::vector<std::string>& route,
                 const std::string& field) {
  for (size_t i = 0; i < route.size(); ++i) {
    const Edge* e = net.edge(route[i]);
    if (e == nullptr || e->internal) {
      r.fail(field + "[" + std::to_string(i) + "]",
             "edge '" + route[i] + "' is not in the map " + net.path());
    }
    if (i > 0 && net.connections(route[i - 1], -1, route[i]).empty()) {
      r.fail(field + "[" + std::to_string(i) + "]",
             "edge '" + route[i] + "' does not connect to '" + route[i - 1] + "'");
    }
  }
}

// The ego's start lane (for passenger cars, long enough), its goal on the route and the lane of
// its lane change; returns the start lane.
const Lane& check_ego(const Reader& r, const Scenario& s, const RoadNetwork& net) {
  check_route(r, net, s.ego.route, "ego.route");
  const Lane* start = net.lane(s.ego.route[0], s.ego.start_lane);
  if (start == nullptr) {
    r.fail("ego.start.lane",
           "edge '" + s.ego.route[0] + "' has no lane " + std::to_string(s.ego.start_lane));
  }
  if (!start->passenger)
    r.fail("ego.start.lane", "lane '" + start->id + "' is not for passenger cars");
  if (s.ego.start_pos > start->length) {
    r.fail("ego.start.pos",
           "beyond the end of lane '" + start->id + "' (" + std::to_string(start->length) + " m)");
  }
  bool goal_on_route = false;
  for (const auto& e : s.ego.route) goal_on_route |= e == s.ego.goal_edge;
  if (!goal_on_route) r.fail("ego.goal.edge", "edge '" + s.ego.goal_edge + "' is not on ego.route");
  const Lane* goal = net.lane(s.ego.goal_edge, 0);
  if (goal && s.ego.goal_pos > goal->length) {
    r.fail("ego.goal.pos", "beyond the end of edge '" + s.ego.goal_edge + "' (" +
                               std::to_string(goal->length) + " m)");
  }
  if (s.ego.lane_change.time >= 0.0) {
    bool any = false;
    for (const auto& e : s.ego.route) any |= net.lane(e, s.ego.lane_change.lane) != nullptr;
    if (!any)
      r.fail("ego.lane_change.lane",
             "no edge of the route has lane " + std::to_string(s.ego.lane_change.lane));
  }
  return *start;
}

// Each parked car on a lane of the map, within its length and width.
void check_parked(const Reader& r, const Scenario& s, const RoadNetwork& net) {
  for (size_t i = 0; i < s.parked.size(); ++i) {
    const ParkedCar& c = s.parked[i];
    const std::string f = "parked[" + std::to_string(i) + "]";
    const Edge* e = net.edge(c.edge);
    if (e == nullptr) r.fail(f + ".edge", "edge '" + c.edge + "' is not in the map " + net.path());
    const Lane* l = net.lane(c.edge, c.lane);
    if (l == nullptr)
      r.fail(f + ".lane", "edge '" + c.edge + "' has no lane " + std::to_string(c.lane));
    if (c.pos > l->length)
      r.fail(f + ".pos",
             "beyond the end of lane '" + l->id + "' (" + std::to_string(l->length) + " m)");
    if (std::abs(c.lat) > 0.5 * l->width) {
      std::ostringstream os;
      os << "the car's centre is off its lane: |lat| = " << std::abs(c.lat)
         << " > half the lane width " << 0.5 * l->width;
      r.fail(f + ".lat", os.str());
    }
  }
}

// Each flow's route in the map, its lane and position on the route's first edge.
void check_flows(const Reader& r, const Scenario& s, const RoadNetwork& net) {
  for (size_t i = 0; i < s.flows.size(); ++i) {
    const std::string f = "traffic.flows[" + std::to_string(i) + "]";
    check_route(r, net, s.flows[i].route, f + ".route");
    const Lane* fl = net.lane(s.flows[i].route[0], s.flows[i].lane);
    if (fl == nullptr) {
      r.fail(f + ".lane",
             "edge '" + s.flows[i].route[0] + "' has no lane " + std::to_string(s.flows[i].lane));
    }
    if (s.flows[i].pos > fl->length) {
      r.fail(f + ".pos",
             "beyond the end of lane '" + fl->id + "' (" + std::to_string(fl->length) + " m)");
    }
  }
}

// Scenarios that end before they start: a goal not ahead of the start, a parked car on the
// ego's start footprint, a start footprint off the road.
void check_start(const Scenario& s, const RoadNetwork& net, const Lane& start) {
  const Reader r{s.file};
  if (s.ego.goal_edge == s.ego.route[0] &&
      s.ego.goal_pos <= s.ego.start_pos + s.loop.goal_tolerance) {
    std::ostringstream os;
    os << "the goal (" << s.ego.goal_pos << " m) is not ahead of the start (" << s.ego.start_pos
       << " m) on edge '" << s.ego.goal_edge << "' by more than loop.goal_tolerance ("
       << s.loop.goal_tolerance << " m)";
    r.fail("ego.goal.pos", os.str());
  }
  double h = 0.0;
  const Point2 p = lane_point(start, s.ego.start_pos, 0.0, &h);
  const OrientedBox fp = footprint({p.x, p.y, h, 0.0, 0.0, 0.0}, s.ego.vehicle);
  for (size_t i = 0; i < s.parked.size(); ++i) {
    const double d = distance(fp, parked_box(net, s.parked[i]));
    if (d <= 0.0) {
      r.fail("parked[" + std::to_string(i) + "]",
             "overlaps the ego's footprint at its start (ego.start)");
    }
  }
  const RoadSurface road(net);
  for (const Point2& c : fp.corners()) {
    if (!road.on_road(c, 0.1)) {
      std::ostringstream os;
      os << "the ego's footprint at the start leaves the road at (" << c.x << ", " << c.y
         << "); move ego.start.pos or choose a smaller ego.vehicle";
      r.fail("ego.start", os.str());
    }
  }
}

}  // namespace

void validate_scenario(const Scenario& s, const RoadNetwork& net) {
  const Reader r{s.file};
  const Lane& start = check_ego(r, s, net);
  check_parked(r, s, net);
  check_start(s, net, start);
  check_flows(r, s, net);
}

}  // namespace sim
