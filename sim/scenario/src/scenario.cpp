#include "sim/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include "planner/planner.hpp"
#include "sim/io/enum_names.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/geometry.hpp"
#include "sim/scenario/outcome.hpp"
#include "sim/scenario/road_surface.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxRouteEdges = 1000, kMaxParked = 1000, kMaxFlows = 100;
constexpr double kMaxPos = 1e5;        // along a lane [m]
constexpr double kMaxDuration = 3600;  // [s]
constexpr int kMaxLane = 15;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file, field, what);
  }

  void keys(const YAML::Node& n, const std::set<std::string>& allowed,
            const std::string& field) const {
    if (!n.IsMap()) fail(field, "expected a mapping");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar()) fail(field, "expected a mapping with plain keys");
      const std::string k = it->first.as<std::string>();
      const std::string f = field.empty() ? k : field + "." + k;
      if (!allowed.count(k)) fail(f, "unknown key");
      // YAML keeps the first of two equal keys silently; a second one is almost always a typo.
      if (!seen.insert(k).second) fail(f, "duplicate key");
    }
  }

  // A number in [lo, hi] (the range keeps the work of a run bounded), with the range in the
  // message.
  void in_range(double v, double lo, double hi, const std::string& field, const char* unit = "",
                bool lo_open = false) const {
    if ((lo_open ? v > lo : v >= lo) && v <= hi) return;
    std::ostringstream os;
    os << "expected a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]" << unit
       << ", got " << v;
    fail(field, os.str());
  }

  void list_size(const YAML::Node& n, size_t most, const std::string& field) const {
    if (n.size() > most)
      fail(field, "has " + std::to_string(n.size()) + " entries, at most " + std::to_string(most) +
                      " allowed");
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n || !n.IsScalar()) fail(field, "expected a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(field, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }

  double number(const YAML::Node& parent, const std::string& key, const std::string& field,
                double fallback, bool required) const {
    const YAML::Node n = parent[key];
    if (!n) {
      if (required) fail(field, "missing (expected a number)");
      return fallback;
    }
    return number(n, field);
  }

  int integer(const YAML::Node& parent, const std::string& key, const std::string& field,
              int fallback, bool required) const {
    const double v = number(parent, key, field, fallback, required);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(field, "expected an integer");
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& parent, const std::string& key, const std::string& field,
                   const std::string& fallback, bool required) const {
    const YAML::Node n = parent[key];
    if (!n) {
      if (required) fail(field, "missing (expected a string)");
      return fallback;
    }
    if (!n.IsScalar()) fail(field, "expected a string");
    return n.Scalar();
  }

  std::vector<std::string> strings(const YAML::Node& parent, const std::string& key,
                                   const std::string& field, bool required) const {
    const YAML::Node n = parent[key];
    if (!n) {
      if (required) fail(field, "missing (expected a list of edge ids)");
      return {};
    }
    if (!n.IsSequence() || n.size() == 0) fail(field, "expected a non-empty list of edge ids");
    list_size(n, kMaxRouteEdges, field);
    std::vector<std::string> out;
    for (size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) fail(field + "[" + std::to_string(i) + "]", "expected an edge id");
      out.push_back(n[i].Scalar());
    }
    return out;
  }

  void at_least(double v, double lo, const std::string& field, bool strict = false) const {
    if (strict ? !(v > lo) : !(v >= lo)) {
      std::ostringstream os;
      os << "expected a number " << (strict ? "> " : ">= ") << lo << ", got " << v;
      fail(field, os.str());
    }
  }
};

std::string resolve(const std::string& scenario_file, const std::string& rel) {
  const fs::path p(rel);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

constexpr EnumName<CorridorMode> kCorridorModes[] = {
    {CorridorMode::kOwnLane, "own_lane"},
    {CorridorMode::kSameDirection, "same_direction"},
    {CorridorMode::kWholeRoad, "whole_road"}};

bool valid_name(const std::string& s) {
  return !s.empty() && s.size() <= 100 &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
}

// One `planner:` override, from the text of its YAML scalar (none for a YAML null) to the typed
// field (the table in planner_settings.hpp says which fields there are and of which kind).
void apply_planner_override(const Reader& r, const std::string& key,
                            const std::optional<std::string>& text, PlannerSettings* s) {
  const std::string field = "planner." + key;
  const SettingField* f = find_setting(key);
  if (f == nullptr || !f->in_scenarios) r.fail(field, "unknown planner parameter");
  if (!text) {
    if (f->kind != SettingKind::kOptionalNumber) r.fail(field, "expected a value");
    read_setting(*f, nullptr, r.file, field, s);
    return;
  }
  const std::string& value = *text;
  nlohmann::json v;
  switch (f->kind) {
    case SettingKind::kNumber:
    case SettingKind::kOptionalNumber:
      v = r.number(YAML::Node(value), field);
      break;
    case SettingKind::kCount:
    case SettingKind::kInteger: {
      const double d = r.number(YAML::Node(value), field);
      if (d != std::floor(d) || std::abs(d) > 1e9 || (f->kind == SettingKind::kCount && d < 1))
        r.fail(field, f->kind == SettingKind::kCount ? "expected a positive integer"
                                                     : "expected an integer");
      v = static_cast<long long>(d);
      break;
    }
    case SettingKind::kFlag:
      if (value == "true" || value == "yes" || value == "1") {
        v = true;
      } else if (value == "false" || value == "no" || value == "0") {
        v = false;
      } else {
        r.fail(field, "expected true or false, got '" + value + "'");
      }
      break;
    case SettingKind::kChoice:
    case SettingKind::kText:
      v = value;
      break;
  }
  read_setting(*f, v, r.file, field, s);
}

}  // namespace

const char* to_string(CorridorMode m) { return enum_name(kCorridorModes, m); }

OrientedBox parked_box(const RoadNetwork& net, const ParkedCar& car) {
  const Lane* lane = net.lane(car.edge, car.lane);
  if (lane == nullptr) return {};
  double heading = 0.0;
  const Point2 c = lane_point(*lane, car.pos, car.lat, &heading);
  return {c.x, c.y, heading + car.angle_deg * planner::kPi / 180.0, car.length, car.width};
}

bool is_outcome(const std::string& s) { return outcome_from_string(s).has_value(); }

Scenario load_scenario(const std::string& path) {
  Reader r{path};
  if (!fs::exists(path)) r.fail("", "cannot open the scenario file");
  if (fs::is_directory(path)) r.fail("", "is a folder, expected a scenario file (YAML)");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    r.fail("", std::string("malformed YAML: ") + e.what());
  } catch (const YAML::Exception& e) {
    r.fail("", std::string("cannot read: ") + e.what());
  }
  if (!root || !root.IsMap()) r.fail("", "expected a mapping at the top level");
  r.keys(root,
         {"name", "map", "duration", "seed", "ego", "corridor", "parked", "traffic", "planner",
          "expect", "loop"},
         "");
  Scenario s;
  s.file = path;
  s.name = r.text(root, "name", "name", "", true);
  if (!valid_name(s.name))
    r.fail("name", "expected [a-z0-9_-]{1,100}, got '" + s.name.substr(0, 120) + "'");
  const std::string map = r.text(root, "map", "map", "", true);
  if (map.empty()) r.fail("map", "expected the path of a SUMO network file, got ''");
  s.map = resolve(path, map);
  s.duration = r.number(root, "duration", "duration", 40.0, true);
  r.in_range(s.duration, 1.0, kMaxDuration, "duration", " s");
  if (root["seed"]) {
    const double seed = r.number(root["seed"], "seed");
    if (seed < 0 || seed != std::floor(seed) || seed > 9e15)
      r.fail("seed", "expected a non-negative integer");
    s.seed = static_cast<std::uint64_t>(seed);
  }

  const YAML::Node ego = root["ego"];
  if (!ego) r.fail("ego", "missing (expected a mapping)");
  r.keys(ego, {"route", "start", "goal", "target_speed", "vehicle", "lane_change"}, "ego");
  s.ego.route = r.strings(ego, "route", "ego.route", true);
  const YAML::Node st = ego["start"];
  if (!st) r.fail("ego.start", "missing (expected {lane, pos, speed})");
  r.keys(st, {"lane", "pos", "speed"}, "ego.start");
  s.ego.start_lane = r.integer(st, "lane", "ego.start.lane", 0, false);
  r.in_range(s.ego.start_lane, 0, kMaxLane, "ego.start.lane");
  s.ego.start_pos = r.number(st, "pos", "ego.start.pos", 0.0, true);
  r.in_range(s.ego.start_pos, 0.0, kMaxPos, "ego.start.pos", " m");
  s.ego.start_speed = r.number(st, "speed", "ego.start.speed", 0.0, false);
  r.in_range(s.ego.start_speed, 0.0, planner::kMaxSpeed, "ego.start.speed", " m/s");
  const YAML::Node goal = ego["goal"];
  if (!goal) r.fail("ego.goal", "missing (expected {edge, pos})");
  r.keys(goal, {"edge", "pos"}, "ego.goal");
  s.ego.goal_edge = r.text(goal, "edge", "ego.goal.edge", "", true);
  s.ego.goal_pos = r.number(goal, "pos", "ego.goal.pos", 0.0, true);
  r.in_range(s.ego.goal_pos, 0.0, kMaxPos, "ego.goal.pos", " m");
  s.ego.target_speed = r.number(ego, "target_speed", "ego.target_speed", 10.0, true);
  r.in_range(s.ego.target_speed, 0.0, planner::kMaxSpeed, "ego.target_speed", " m/s");
  if (const YAML::Node v = ego["vehicle"]) {
    r.keys(v, {"length", "width", "wheelbase", "rear_overhang"}, "ego.vehicle");
    planner::VehicleParams& vp = s.ego.vehicle;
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
  if (const YAML::Node lc = ego["lane_change"]) {
    r.keys(lc, {"time", "lane"}, "ego.lane_change");
    s.ego.lane_change.time = r.number(lc, "time", "ego.lane_change.time", 0.0, true);
    r.in_range(s.ego.lane_change.time, 0.0, kMaxDuration, "ego.lane_change.time", " s");
    s.ego.lane_change.lane = r.integer(lc, "lane", "ego.lane_change.lane", 0, true);
    r.in_range(s.ego.lane_change.lane, 0, kMaxLane, "ego.lane_change.lane");
  }

  if (const YAML::Node c = root["corridor"]) {
    r.keys(c, {"lanes"}, "corridor");
    const std::string m = r.text(c, "lanes", "corridor.lanes", "same_direction", false);
    const auto mode = enum_value(kCorridorModes, m);
    if (!mode)
      r.fail("corridor.lanes", "expected " + enum_names(kCorridorModes) + ", got '" + m + "'");
    s.corridor = *mode;
  }

  if (const YAML::Node parked = root["parked"]) {
    if (!parked.IsSequence()) r.fail("parked", "expected a list");
    r.list_size(parked, kMaxParked, "parked");
    for (size_t i = 0; i < parked.size(); ++i) {
      const std::string f = "parked[" + std::to_string(i) + "]";
      const YAML::Node p = parked[i];
      r.keys(p, {"edge", "lane", "pos", "lat", "length", "width", "angle"}, f);
      ParkedCar c;
      c.id = "parked_" + std::to_string(i);
      c.edge = r.text(p, "edge", f + ".edge", "", true);
      c.lane = r.integer(p, "lane", f + ".lane", 0, false);
      r.in_range(c.lane, 0, kMaxLane, f + ".lane");
      c.pos = r.number(p, "pos", f + ".pos", 0.0, true);
      r.in_range(c.pos, 0.0, kMaxPos, f + ".pos", " m");
      c.lat = r.number(p, "lat", f + ".lat", 0.0, false);
      r.in_range(c.lat, -10.0, 10.0, f + ".lat", " m");
      c.length = r.number(p, "length", f + ".length", c.length, false);
      r.in_range(c.length, 0.5, 20.0, f + ".length", " m");
      c.width = r.number(p, "width", f + ".width", c.width, false);
      r.in_range(c.width, 0.3, 4.0, f + ".width", " m");
      c.angle_deg = r.number(p, "angle", f + ".angle", 0.0, false);
      r.in_range(c.angle_deg, -360.0, 360.0, f + ".angle", " deg");
      s.parked.push_back(c);
    }
  }

  if (const YAML::Node t = root["traffic"]) {
    r.keys(t, {"route_file", "flows"}, "traffic");
    const std::string rf = r.text(t, "route_file", "traffic.route_file", "", false);
    if (!rf.empty()) {
      s.route_file = resolve(path, rf);
      if (!fs::exists(s.route_file))
        r.fail("traffic.route_file", "file not found: " + s.route_file);
      if (!fs::is_regular_file(s.route_file))
        r.fail("traffic.route_file", "not a file: " + s.route_file);
    }
    if (const YAML::Node flows = t["flows"]) {
      if (!flows.IsSequence()) r.fail("traffic.flows", "expected a list");
      r.list_size(flows, kMaxFlows, "traffic.flows");
      for (size_t i = 0; i < flows.size(); ++i) {
        const std::string f = "traffic.flows[" + std::to_string(i) + "]";
        const YAML::Node fl = flows[i];
        r.keys(fl, {"route", "period", "lane", "speed", "pos", "begin", "end"}, f);
        Flow flow;
        flow.route = r.strings(fl, "route", f + ".route", true);
        flow.period = r.number(fl, "period", f + ".period", 5.0, true);
        // At most one vehicle every half second per flow: SUMO queues every insertion.
        r.in_range(flow.period, 0.5, kMaxDuration, f + ".period", " s");
        flow.lane = r.integer(fl, "lane", f + ".lane", 0, false);
        r.in_range(flow.lane, 0, kMaxLane, f + ".lane");
        flow.speed = r.number(fl, "speed", f + ".speed", 10.0, false);
        r.in_range(flow.speed, 0.0, planner::kMaxSpeed, f + ".speed", " m/s");
        if (fl["pos"]) {
          flow.pos = r.number(fl["pos"], f + ".pos");
          r.in_range(flow.pos, 0.0, kMaxPos, f + ".pos", " m");
        }
        flow.begin = r.number(fl, "begin", f + ".begin", 0.0, false);
        r.in_range(flow.begin, 0.0, kMaxDuration, f + ".begin", " s");
        if (fl["end"]) {
          flow.end = r.number(fl["end"], f + ".end");
          r.in_range(flow.end, 0.0, kMaxDuration, f + ".end", " s");
        }
        s.flows.push_back(flow);
      }
    }
  }

  if (const YAML::Node p = root["planner"]) {
    if (!p.IsMap()) r.fail("planner", "expected a mapping of parameter overrides");
    std::set<std::string> seen;
    // In file order; no text for a YAML null (an optional number's "none").
    std::vector<std::pair<std::string, std::optional<std::string>>> overrides;
    std::function<void(const YAML::Node&, const std::string&)> flatten =
        [&](const YAML::Node& n, const std::string& prefix) {
          for (auto it = n.begin(); it != n.end(); ++it) {
            if (!it->first.IsScalar()) r.fail("planner." + prefix, "expected plain keys");
            const std::string k = prefix + it->first.as<std::string>();
            if (!seen.insert(k).second) r.fail("planner." + k, "duplicate key");
            // Overrides nest one level (limits.a_max); deeper maps, or YAML aliases that
            // multiply entries, would only make work.
            if (seen.size() > 200) r.fail("planner", "more than 200 overrides");
            if (it->second.IsMap() && !prefix.empty())
              r.fail("planner." + k,
                     "expected a value (overrides nest one level, as limits.a_max)");
            if (it->second.IsMap()) {
              flatten(it->second, k + ".");
            } else if (it->second.IsScalar()) {
              overrides.emplace_back(k, it->second.Scalar());
            } else if (it->second.IsNull()) {
              overrides.emplace_back(k, std::nullopt);
            } else {
              r.fail("planner." + k, "expected a value");
            }
          }
        };
    // The structure first (a nesting error wins over an unknown name), then the values.
    flatten(p, "");
    for (const auto& [key, value] : overrides) apply_planner_override(r, key, value, &s.planner);
  }

  if (root["expect"]) {
    s.expect = r.text(root, "expect", "expect", "success", false);
    if (!is_outcome(s.expect)) {
      r.fail("expect", "expected one of " + outcome_names() + "; got '" + s.expect + "'");
    }
  }

  if (const YAML::Node lp = root["loop"]) {
    r.keys(lp,
           {"plan_period", "ego_step", "obstacle_margin", "stuck_time", "max_failed_cycles",
            "goal_tolerance"},
           "loop");
    LoopSettings& L = s.loop;
    L.plan_period = r.number(lp, "plan_period", "loop.plan_period", L.plan_period, false);
    r.in_range(L.plan_period, 0.02, 1.0, "loop.plan_period", " s");
    L.ego_step = r.number(lp, "ego_step", "loop.ego_step", L.ego_step, false);
    r.in_range(L.ego_step, 0.001, std::min(0.1, L.plan_period), "loop.ego_step",
               " s (at most loop.plan_period)");
    L.obstacle_margin =
        r.number(lp, "obstacle_margin", "loop.obstacle_margin", L.obstacle_margin, false);
    r.in_range(L.obstacle_margin, 0.0, 2.0, "loop.obstacle_margin", " m");
    L.stuck_time = r.number(lp, "stuck_time", "loop.stuck_time", L.stuck_time, false);
    r.in_range(L.stuck_time, 0.0, kMaxDuration, "loop.stuck_time", " s", true);
    L.max_failed_cycles =
        r.integer(lp, "max_failed_cycles", "loop.max_failed_cycles", L.max_failed_cycles, false);
    r.in_range(L.max_failed_cycles, 1, 100000, "loop.max_failed_cycles");
    L.goal_tolerance =
        r.number(lp, "goal_tolerance", "loop.goal_tolerance", L.goal_tolerance, false);
    r.in_range(L.goal_tolerance, 0.0, 50.0, "loop.goal_tolerance", " m");
  }
  // The planner's own checks on the settings it will run with, so that a bad override fails
  // before anything runs.
  check_planner_settings(s);
  return s;
}

// Scenarios that end before they start: a goal not ahead of the start, a parked car on the
// ego's start footprint, a start footprint off the road.
void check_start(const Scenario& s, const RoadNetwork& net, const Lane& start) {
  Reader r{s.file};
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

void validate_scenario(const Scenario& s, const RoadNetwork& net) {
  Reader r{s.file};
  auto check_route = [&](const std::vector<std::string>& route, const std::string& field) {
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
  };
  check_route(s.ego.route, "ego.route");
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
  check_start(s, net, *start);
  for (size_t i = 0; i < s.flows.size(); ++i) {
    const std::string f = "traffic.flows[" + std::to_string(i) + "]";
    check_route(s.flows[i].route, f + ".route");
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

void check_planner_settings(const Scenario& s) {
  Reader r{s.file};
  planner::PlanningProblem p;
  const planner::SolverOptions& o = s.planner.options;
  p.limits = s.planner.limits;
  p.weights = s.planner.weights;
  p.horizon = s.planner.horizon;
  p.dt = s.planner.dt;
  if (std::string e = planner::validate_options(o); !e.empty()) {
    const auto colon = e.find(':');
    r.fail("planner." + e.substr(0, colon), e.substr(colon + 2));
  }
  if (std::string e = planner::linear_solver_unavailable(o.linear_solver); !e.empty())
    r.fail("planner.linear_solver", e.substr(e.find(':') + 2));
  // A straight corridor stands in for the ones the loop will build.
  p.vehicle = s.ego.vehicle;
  p.target_speed = s.ego.target_speed;
  p.start.v = s.ego.start_speed;
  p.reference = {{0.0, 0.0}, {10.0, 0.0}};
  p.left = {{0.0, 2.0}, {10.0, 2.0}};
  p.right = {{0.0, -2.0}, {10.0, -2.0}};
  if (std::string e = planner::validate_problem(p); !e.empty()) {
    const auto colon = e.find(':');
    const std::string field = e.substr(0, colon);
    const std::string where = field.rfind("vehicle.", 0) == 0 ? "ego." + field
                              : field == "target_speed"       ? "ego.target_speed"
                              : field == "start.v"            ? "ego.start.speed"
                                                              : "planner." + field;
    r.fail(where, e.substr(colon + 2));
  }
}

}  // namespace sim
