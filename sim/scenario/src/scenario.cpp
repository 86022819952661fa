#include "sim/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "planner/planner.hpp"
#include "scenario_parts.hpp"
#include "sim/io/enum_names.hpp"
#include "sim/io/geometry.hpp"
#include "sim/scenario/outcome.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;
using scenario_yaml::Reader;

constexpr EnumName<CorridorMode> kCorridorModes[] = {
    {CorridorMode::kOwnLane, "own_lane"},
    {CorridorMode::kSameDirection, "same_direction"},
    {CorridorMode::kWholeRoad, "whole_road"}};

bool valid_name(const std::string& s) {
  return !s.empty() && s.size() <= 100 &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
}

// The file as a YAML mapping with known top-level keys.
YAML::Node load_root(const Reader& r) {
  const std::string& path = r.file;
  if (!fs::exists(path)) r.fail("", "cannot open the scenario file");
  if (fs::is_directory(path)) r.fail("", "is a folder, expected a scenario file (YAML)");
  const YAML::Node root = load_yaml_file(path);
  if (!root || !root.IsMap()) r.fail("", "expected a mapping at the top level");
  r.keys(root,
         {"name", "map", "duration", "seed", "ego", "corridor", "parked", "traffic", "planner",
          "expect", "loop"},
         "");
  return root;
}

// name, map, duration and seed.
void read_header(const Reader& r, const YAML::Node& root, Scenario& s) {
  s.file = r.file;
  s.name = r.text(root, "name", "name", "", true);
  if (!valid_name(s.name))
    r.fail("name", "expected [a-z0-9_-]{1,100}, got '" + s.name.substr(0, 120) + "'");
  const std::string map = r.text(root, "map", "map", "", true);
  if (map.empty()) r.fail("map", "expected the path of a SUMO network file, got ''");
  s.map = scenario_yaml::resolve(r.file, map);
  s.duration = r.number(root, "duration", "duration", 40.0, true);
  r.in_range(s.duration, 1.0, scenario_yaml::kMaxDuration, "duration", " s");
  if (root["seed"]) {
    const double seed = r.number(root["seed"], "seed");
    if (seed < 0 || seed != std::floor(seed) || seed > 9e15)
      r.fail("seed", "expected a non-negative integer");
    s.seed = static_cast<std::uint64_t>(seed);
  }
}

CorridorMode read_corridor(const Reader& r, const YAML::Node& c) {
  r.keys(c, {"lanes"}, "corridor");
  const std::string m = r.text(c, "lanes", "corridor.lanes", "same_direction", false);
  const auto mode = enum_value(kCorridorModes, m);
  if (!mode)
    r.fail("corridor.lanes", "expected " + enum_names(kCorridorModes) + ", got '" + m + "'");
  return *mode;
}

std::string read_expect(const Reader& r, const YAML::Node& root) {
  const std::string expect = r.text(root, "expect", "expect", "success", false);
  if (!is_outcome(expect)) {
    r.fail("expect", "expected one of " + outcome_names() + "; got '" + expect + "'");
  }
  return expect;
}

// loop: each field of the table in loop_settings.hpp, in its order, checked against its range.
void read_loop(const Reader& r, const YAML::Node& lp, LoopSettings& L) {
  std::set<std::string> keys;
  for (const LoopField& f : loop_fields()) keys.insert(f.key);
  r.keys(lp, keys, "loop");
  for (const LoopField& f : loop_fields()) {
    const std::string field = f.name();
    const double v = f.kind == SettingKind::kInteger
                         ? r.integer(lp, f.key, field, L.*f.integer, false)
                         : r.number(lp, f.key, field, L.*f.number, false);
    r.in_range(v, f.lo, f.upper(L), field, f.unit, f.lo_open);
    f.set(L, v);
  }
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
  const Reader r{path};
  const YAML::Node root = load_root(r);
  Scenario s;
  read_header(r, root, s);
  scenario_yaml::read_ego(r, root["ego"], s);
  if (const YAML::Node c = root["corridor"]) s.corridor = read_corridor(r, c);
  if (const YAML::Node parked = root["parked"]) scenario_yaml::read_parked(r, parked, s);
  if (const YAML::Node t = root["traffic"]) scenario_yaml::read_traffic(r, t, s);
  if (const YAML::Node p = root["planner"]) scenario_yaml::read_planner_overrides(r, p, &s.planner);
  if (root["expect"]) s.expect = read_expect(r, root);
  if (const YAML::Node lp = root["loop"]) read_loop(r, lp, s.loop);
  // The planner's own checks on the settings it will run with, so that a bad override fails
  // before anything runs.
  check_planner_settings(s);
  return s;
}

}  // namespace sim
