// The ego's section of a scenario file: its route, start, goal, target speed, vehicle and
// scripted lane change.

#include "planner/planner.hpp"
#include "scenario_parts.hpp"

namespace sim::scenario_yaml {
namespace {

void read_start(const Reader& r, const YAML::Node& st, EgoSpec& ego) {
  if (!st) r.fail("ego.start", "missing (expected {lane, pos, speed})");
  r.keys(st, {"lane", "pos", "speed"}, "ego.start");
  ego.start_lane = r.integer(st, "lane", "ego.start.lane", 0, false);
  r.in_range(ego.start_lane, 0, kMaxLane, "ego.start.lane");
  ego.start_pos = r.number(st, "pos", "ego.start.pos", 0.0, true);
  r.in_range(ego.start_pos, 0.0, kMaxPos, "ego.start.pos", " m");
  ego.start_speed = r.number(st, "speed", "ego.start.speed", 0.0, false);
  r.in_range(ego.start_speed, 0.0, planner::kMaxSpeed, "ego.start.speed", " m/s");
}

void read_goal(const Reader& r, const YAML::Node& goal, EgoSpec& ego) {
  if (!goal) r.fail("ego.goal", "missing (expected {edge, pos})");
  r.keys(goal, {"edge", "pos"}, "ego.goal");
  ego.goal_edge = r.text(goal, "edge", "ego.goal.edge", "", true);
  ego.goal_pos = r.number(goal, "pos", "ego.goal.pos", 0.0, true);
  r.in_range(ego.goal_pos, 0.0, kMaxPos, "ego.goal.pos", " m");
}

void read_vehicle(const Reader& r, const YAML::Node& v, planner::VehicleParams& vp) {
  r.keys(v, {"length", "width", "wheelbase", "rear_overhang"}, "ego.vehicle");
  vp.length = r.number(v, "length", "ego.vehicle.length", vp.length, false);
  vp.width = r.number(v, "width", "ego.vehicle.width", vp.width, false);
  vp.wheelbase = r.number(v, "wheelbase", "ego.vehicle.wheelbase", vp.wheelbase, false);
  vp.rear_overhang = r.number(v, "rear_overhang", "ego.vehicle.rear_overhang",
                              planner::default_rear_overhang(vp.length, vp.wheelbase), false);
  // A car, van or small truck: beyond these sizes nothing in the loop was made for it.
  r.in_range(vp.length, 1.0, 20.0, "ego.vehicle.length", " m");
  r.in_range(vp.width, 0.5, 4.0, "ego.vehicle.width", " m");
  r.in_range(vp.wheelbase, 0.5, 15.0, "ego.vehicle.wheelbase", " m");
  r.in_range(vp.rear_overhang, 0.0, 5.0, "ego.vehicle.rear_overhang", " m");
  if (vp.wheelbase + vp.rear_overhang > vp.length) {
    r.fail("ego.vehicle.wheelbase", "wheelbase + rear_overhang exceeds the length");
  }
}

void read_lane_change(const Reader& r, const YAML::Node& lc, EgoSpec& ego) {
  r.keys(lc, {"time", "lane"}, "ego.lane_change");
  ego.lane_change.time = r.number(lc, "time", "ego.lane_change.time", 0.0, true);
  r.in_range(ego.lane_change.time, 0.0, kMaxDuration, "ego.lane_change.time", " s");
  ego.lane_change.lane = r.integer(lc, "lane", "ego.lane_change.lane", 0, true);
  r.in_range(ego.lane_change.lane, 0, kMaxLane, "ego.lane_change.lane");
}

}  // namespace

void read_ego(const Reader& r, const YAML::Node& ego, Scenario& s) {
  if (!ego) r.fail("ego", "missing (expected a mapping)");
  r.keys(ego, {"route", "start", "goal", "target_speed", "vehicle", "lane_change"}, "ego");
  s.ego.route = r.strings(ego, "route", "ego.route", true);
  read_start(r, ego["start"], s.ego);
  read_goal(r, ego["goal"], s.ego);
  s.ego.target_speed = r.number(ego, "target_speed", "ego.target_speed", 10.0, true);
  r.in_range(s.ego.target_speed, 0.0, planner::kMaxSpeed, "ego.target_speed", " m/s");
  if (const YAML::Node v = ego["vehicle"]) read_vehicle(r, v, s.ego.vehicle);
  if (const YAML::Node lc = ego["lane_change"]) read_lane_change(r, lc, s.ego);
}

}  // namespace sim::scenario_yaml
