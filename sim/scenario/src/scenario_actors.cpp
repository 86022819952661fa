// The other road users of a scenario file: parked cars, and SUMO traffic (a route file and
// flows).

#include <filesystem>

#include "planner/planner.hpp"
#include "scenario_parts.hpp"

namespace sim::scenario_yaml {
namespace {

ParkedCar read_parked_car(const Reader& r, const YAML::Node& p, size_t i) {
  const std::string f = "parked[" + std::to_string(i) + "]";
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
  return c;
}

Flow read_flow(const Reader& r, const YAML::Node& fl, size_t i) {
  const std::string f = "traffic.flows[" + std::to_string(i) + "]";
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
  return flow;
}

}  // namespace

void read_parked(const Reader& r, const YAML::Node& parked, Scenario& s) {
  if (!parked.IsSequence()) r.fail("parked", "expected a list");
  r.list_size(parked, kMaxParked, "parked");
  for (size_t i = 0; i < parked.size(); ++i) s.parked.push_back(read_parked_car(r, parked[i], i));
}

void read_traffic(const Reader& r, const YAML::Node& t, Scenario& s) {
  namespace fs = std::filesystem;
  r.keys(t, {"route_file", "flows"}, "traffic");
  const std::string rf = r.text(t, "route_file", "traffic.route_file", "", false);
  if (!rf.empty()) {
    s.route_file = resolve(r.file, rf);
    if (!fs::exists(s.route_file)) r.fail("traffic.route_file", "file not found: " + s.route_file);
    if (!fs::is_regular_file(s.route_file))
      r.fail("traffic.route_file", "not a file: " + s.route_file);
  }
  if (const YAML::Node flows = t["flows"]) {
    if (!flows.IsSequence()) r.fail("traffic.flows", "expected a list");
    r.list_size(flows, kMaxFlows, "traffic.flows");
    for (size_t i = 0; i < flows.size(); ++i) s.flows.push_back(read_flow(r, flows[i], i));
  }
}

}  // namespace sim::scenario_yaml
