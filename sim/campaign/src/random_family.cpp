#include "sim/campaign/random_family.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "curb_gap.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/yaml_reader.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/route_path.hpp"
#include "sim/scenario/signal_wait.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;
using planner::kPi;
constexpr double kPastGoal = 20.0;  // route beyond the goal [m]

// ---------------------------------------------------------------------------------------------
// Parsing

// The shared reader (sim/io/yaml_reader.hpp), `where` the family's place in a campaign file,
// with the family's ranges, traffic and vehicle.
struct FamilyReader : YamlReader {
  using YamlReader::YamlReader;

  void bounded(double v, double lo, double hi, const std::string& f) const {
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "expected a value in [" << lo << ", " << hi << "], got " << v;
      fail(f, os.str());
    }
  }
  // A range is [min, max] or one number; both ends within [lo, hi].
  void range(const YAML::Node& parent, const std::string& key, const std::string& f, double lo,
             double hi, Range* out) const {
    const YAML::Node n = parent[key];
    if (!n) return;
    if (n.IsScalar()) {
      out->min = out->max = number(n, f);
    } else if (n.IsSequence() && n.size() == 2) {
      out->min = number(n[0], f + "[0]");
      out->max = number(n[1], f + "[1]");
    } else {
      fail(f, "expected [min, max] or a number");
    }
    bounded(out->min, lo, hi, f);
    bounded(out->max, lo, hi, f);
    if (out->min > out->max) {
      std::ostringstream os;
      os << "expected min <= max, got [" << out->min << ", " << out->max << "]";
      fail(f, os.str());
    }
  }
  void scalar(const YAML::Node& parent, const std::string& key, const std::string& f, double lo,
              double hi, double* out) const {
    if (const YAML::Node n = parent[key]) {
      *out = number(n, f);
      bounded(*out, lo, hi, f);
    }
  }
  void traffic(const YAML::Node& parent, const std::string& key, const std::string& f,
               TrafficDraw* out) const {
    const YAML::Node n = parent[key];
    if (!n) return;
    if (n.IsScalar()) {
      const std::string v = n.Scalar();
      if (v != "off" && v != "false" && v != "no") fail(f, "expected off or {period, speed}");
      out->enabled = false;
      return;
    }
    keys(n, {"period", "speed"}, f);
    out->enabled = true;
    range(n, "period", f + ".period", 0.5, 600.0, &out->period);
    if (out->period.min <= 0.0) fail(f + ".period", "expected a period > 0");
    range(n, "speed", f + ".speed", 0.5, 40.0, &out->speed);
  }
  void vehicle(const YAML::Node& n, planner::VehicleParams* vp) const {
    keys(n, {"length", "width", "wheelbase", "rear_overhang"}, "vehicle");
    scalar(n, "length", "vehicle.length", 1.0, 20.0, &vp->length);
    scalar(n, "width", "vehicle.width", 0.5, 4.0, &vp->width);
    scalar(n, "wheelbase", "vehicle.wheelbase", 0.5, 15.0, &vp->wheelbase);
    if (!n["rear_overhang"])
      vp->rear_overhang = planner::default_rear_overhang(vp->length, vp->wheelbase);
    scalar(n, "rear_overhang", "vehicle.rear_overhang", 0.0, 10.0, &vp->rear_overhang);
    if (vp->wheelbase + vp->rear_overhang > vp->length)
      fail("vehicle.wheelbase", "wheelbase + rear_overhang exceeds the length");
  }
};

bool valid_name(const std::string& s) {
  return !s.empty() &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
}

// ---------------------------------------------------------------------------------------------
// Drawing

// Uniform in [a, b], rounded to a millimetre (a thousandth) so that the text written is exactly
// the value the geometry was checked with.
double quantised(double v) { return std::round(v * 1000.0) / 1000.0; }

struct Draw {
  std::mt19937_64 g;
  double uniform(const Range& r) { return quantised(r.min + (r.max - r.min) * unit_uniform(g)); }
  size_t pick(size_t n) { return std::min(n - 1, static_cast<size_t>(unit_uniform(g) * n)); }
};

// The rightmost lane of an edge that passenger cars may use, or null.
const Lane* curb_lane(const RoadNetwork& net, const std::string& edge) {
  const Edge* e = net.edge(edge);
  if (e == nullptr) return nullptr;
  for (int k : e->lanes) {
    if (net.lanes()[k].passenger) return &net.lanes()[k];
  }
  return nullptr;
}

// The connection RoutePath::build takes from `lane` of `from` to `to` (the same rule: the
// nearest passenger lane, first found), or null.
const Connection* path_connection(const RoadNetwork& net, const std::string& from, int lane,
                                  const std::string& to) {
  const Connection* next = nullptr;
  int best = 1 << 30;
  for (const Connection* c : net.connections(from, -1, to)) {
    const Lane* fl = net.lane(from, c->from_lane);
    const int d = std::abs(c->from_lane - lane);
    if (fl && fl->passenger && d < best) {
      best = d;
      next = c;
    }
  }
  return next;
}

struct RouteDraw {
  std::vector<std::string> edges;
  int start_lane = 0;
  double start_pos = 0.0;
  std::string reject;  // why the walk failed (empty: it did not)
};

// A random walk over the network's connections from a random edge, in the lane the path will
// use, without U-turns or revisits, until `need` metres of lanes lie ahead of the start.
RouteDraw walk_route(const RoadNetwork& net, Draw& d, double need) {
  RouteDraw rd;
  std::vector<const Edge*> starts;
  for (const Edge& e : net.edges()) {
    if (!e.internal && curb_lane(net, e.id) != nullptr) starts.push_back(&e);
  }
  if (starts.empty()) {
    rd.reject = "the map has no edge for passenger cars";
    return rd;
  }
  const Edge* e = starts[d.pick(starts.size())];
  const Lane* l = curb_lane(net, e->id);
  rd.start_lane = l->index;
  rd.start_pos = quantised(std::min(l->length * 0.5, 1.0 + 9.0 * unit_uniform(d.g)));
  rd.edges.push_back(e->id);
  double ahead = l->length - rd.start_pos;
  int lane = l->index;
  while (ahead < need) {
    std::vector<const Connection*> options;
    const Edge* opp = net.opposite(*e);
    for (const Connection& c : net.connections()) {
      if (c.from_edge != e->id || c.from_lane != lane) continue;
      const Edge* to = net.edge(c.to_edge);
      const Lane* tl = net.lane(c.to_edge, c.to_lane);
      if (to == nullptr || to->internal || tl == nullptr || !tl->passenger || to == opp) continue;
      if (std::find(rd.edges.begin(), rd.edges.end(), to->id) != rd.edges.end()) continue;
      bool dup = false;
      for (const Connection* o : options) dup |= o->to_edge == c.to_edge;
      if (!dup) options.push_back(&c);
    }
    if (options.empty()) {
      rd.reject = "dead end after " + std::to_string(rd.edges.size()) + " edges";
      return rd;
    }
    const Connection* c =
        path_connection(net, e->id, lane, options[d.pick(options.size())]->to_edge);
    if (c == nullptr || c->from_lane != lane) {
      rd.reject = "the path would change lanes at a junction";
      return rd;
    }
    for (const Lane* v : net.via_lanes(*c)) ahead += v->length;
    e = net.edge(c->to_edge);
    lane = c->to_lane;
    ahead += net.lane(e->id, lane)->length;
    rd.edges.push_back(e->id);
  }
  return rd;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  // Shortest form of the millimetre value: "1.500" -> "1.5", "2.000" -> "2.0".
  while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s == "-0.0" ? "0.0" : s;
}

std::string route_text(const std::vector<std::string>& r) {
  std::string s = "[";
  for (size_t i = 0; i < r.size(); ++i) s += (i ? ", " : "") + quoted(r[i]);
  return s + "]";
}

// The longest run of edges opposite to the route's (in reverse order), connected for cars.
std::vector<std::string> oncoming_route(const RoadNetwork& net,
                                        const std::vector<std::string>& route) {
  std::vector<std::string> best, cur;
  for (auto it = route.rbegin(); it != route.rend(); ++it) {
    const Edge* o = net.opposite(*net.edge(*it));
    if (o == nullptr || curb_lane(net, o->id) == nullptr) {
      cur.clear();
      continue;
    }
    if (!cur.empty() &&
        path_connection(net, cur.back(), curb_lane(net, cur.back())->index, o->id) == nullptr)
      cur.clear();
    cur.push_back(o->id);
    if (cur.size() > best.size()) best = cur;
  }
  return best;
}

}  // namespace

double unit_uniform(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0);
}

double passable_gap(const planner::VehicleParams& veh, double margin) {
  return 2.0 * planner::collision_circles(veh, kFamilyCircles).radius + 2.0 * margin;
}

double narrow_gap(const planner::VehicleParams& veh, double margin) {
  return veh.width + 2.0 * margin;
}

double min_turning_radius(const planner::VehicleParams& veh, double steer_max) {
  return veh.wheelbase / std::tan(steer_max);
}

namespace {

// name and map (relative to `base_dir`).
void read_family_header(const FamilyReader& r, const YAML::Node& node, const std::string& base_dir,
                        RandomFamily& f) {
  if (const YAML::Node n = node["name"]) {
    if (!n.IsScalar() || !valid_name(n.Scalar())) r.fail("name", "expected [a-z0-9_-]+");
    f.name = n.Scalar();
  }
  const YAML::Node m = node["map"];
  if (!m) r.fail("map", "missing (expected a .net.xml path)");
  if (!m.IsScalar()) r.fail("map", "expected a path");
  const fs::path mp(m.Scalar());
  f.map = (mp.is_absolute() ? mp : fs::path(base_dir) / mp).lexically_normal().string();
  if (!fs::exists(f.map)) r.fail("map", "file not found: " + f.map);
}

void read_parked_draw(const FamilyReader& r, const YAML::Node& p, RandomFamily& f) {
  r.keys(p, {"density", "length", "width", "lateral_offset", "angle"}, "parked");
  r.range(p, "density", "parked.density", 0.0, 20.0, &f.parked_density);
  r.range(p, "length", "parked.length", 2.0, 20.0, &f.parked_length);
  r.range(p, "width", "parked.width", 1.0, 3.0, &f.parked_width);
  r.range(p, "lateral_offset", "parked.lateral_offset", -1.0, 2.0, &f.parked_lateral_offset);
  r.range(p, "angle", "parked.angle", -45.0, 45.0, &f.parked_angle_deg);
}

// gap and corridor, each one of its names.
void read_family_modes(const FamilyReader& r, const YAML::Node& node, RandomFamily& f) {
  if (const YAML::Node g = node["gap"]) {
    const std::string v = g.IsScalar() ? g.Scalar() : "";
    if (v == "passable")
      f.gap = GapClass::kPassable;
    else if (v == "narrow")
      f.gap = GapClass::kNarrow;
    else
      r.fail("gap", "expected passable or narrow, got '" + v + "'");
  }
  if (const YAML::Node c = node["corridor"]) {
    const std::string v = c.IsScalar() ? c.Scalar() : "";
    if (v == "own_lane")
      f.corridor = CorridorMode::kOwnLane;
    else if (v == "same_direction")
      f.corridor = CorridorMode::kSameDirection;
    else if (v == "whole_road")
      f.corridor = CorridorMode::kWholeRoad;
    else
      r.fail("corridor", "expected own_lane, same_direction or whole_road, got '" + v + "'");
  }
}

// traffic, speeds and duration.
void read_family_traffic(const FamilyReader& r, const YAML::Node& node, RandomFamily& f) {
  if (const YAML::Node t = node["traffic"]) {
    r.keys(t, {"behind", "oncoming"}, "traffic");
    r.traffic(t, "behind", "traffic.behind", &f.behind);
    r.traffic(t, "oncoming", "traffic.oncoming", &f.oncoming);
  }
  r.range(node, "start_speed", "start_speed", 0.0, 40.0, &f.start_speed);
  r.range(node, "target_speed", "target_speed", 0.5, 40.0, &f.target_speed);
  if (const YAML::Node d = node["duration"]) {
    r.keys(d, {"factor", "plus"}, "duration");
    r.scalar(d, "factor", "duration.factor", 1.0, 100.0, &f.duration_factor);
    r.scalar(d, "plus", "duration.plus", 0.0, 3600.0, &f.duration_plus_s);
  }
}

// obstacle_margin, vehicle, steer_max and max_attempts.
void read_family_vehicle(const FamilyReader& r, const YAML::Node& node, RandomFamily& f) {
  r.scalar(node, "obstacle_margin", "obstacle_margin", 0.0, 2.0, &f.obstacle_margin);
  if (const YAML::Node v = node["vehicle"]) r.vehicle(v, &f.vehicle);
  r.scalar(node, "steer_max", "steer_max", 0.05, 1.2, &f.steer_max);
  double attempts = f.max_attempts;
  r.scalar(node, "max_attempts", "max_attempts", 1.0, 100000.0, &attempts);
  if (attempts != std::floor(attempts)) r.fail("max_attempts", "expected an integer");
  f.max_attempts = static_cast<int>(attempts);
}

}  // namespace

RandomFamily parse_random_family(const YAML::Node& node, const std::string& file,
                                 const std::string& where, const std::string& base_dir) {
  FamilyReader r{file, where};
  r.keys(node,
         {"name", "map", "route_length", "parked", "gap", "corridor", "traffic", "start_speed",
          "target_speed", "duration", "obstacle_margin", "vehicle", "steer_max", "max_attempts"},
         "");
  RandomFamily f;
  read_family_header(r, node, base_dir, f);
  r.range(node, "route_length", "route_length", 10.0, 5000.0, &f.route_length);
  if (const YAML::Node p = node["parked"]) read_parked_draw(r, p, f);
  read_family_modes(r, node, f);
  read_family_traffic(r, node, f);
  read_family_vehicle(r, node, f);
  return f;
}

RandomFamily load_random_family(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path, "", "cannot open the family file");
  const YAML::Node root = load_yaml_file(path);
  if (!root || !root.IsMap()) throw InputError(path, "", "expected a mapping at the top level");
  return parse_random_family(root, path, "", fs::path(path).parent_path().string());
}

namespace {

struct Placed {
  std::vector<ParkedCar> cars;
  double min_gap = std::numeric_limits<double>::infinity();
  int dropped = 0;
};

// Cars at the right curb of the route's edges between `s_from` and `s_to`, each kept only if it
// leaves the gap its family asks for (passable: >= pass; narrow: in [narrow, pass)).
Placed park_cars(const RandomFamily& f, const RoadNetwork& net, const RoutePath& path,
                 const RoadReach& reach, Draw& d, double s_from, double s_to) {
  Placed out;
  const double pass = passable_gap(f.vehicle, f.obstacle_margin);
  const double narrow = narrow_gap(f.vehicle, f.obstacle_margin);
  const double density = d.uniform(f.parked_density);
  const int n = static_cast<int>(std::lround(density * std::max(0.0, s_to - s_from) / 100.0));
  std::vector<OrientedBox> boxes;
  for (int k = 0; k < n; ++k) {
    // Everything a car needs is drawn up front, so that a dropped car consumes the same numbers.
    const double s = s_from + (s_to - s_from) * unit_uniform(d.g);
    ParkedCar c;
    c.length = d.uniform(f.parked_length);
    c.width = d.uniform(f.parked_width);
    c.angle_deg = d.uniform(f.parked_angle_deg);
    const double offset = d.uniform(f.parked_lateral_offset);
    const double target_gap = quantised(narrow + (pass - narrow) * unit_uniform(d.g));
    const PathPiece& piece = path.pieces()[path.piece_at(s)];
    const Lane* curb = piece.lane->internal ? nullptr : curb_lane(net, piece.lane->edge);
    const double pos = piece.lane->length / std::max(piece.length, 1e-9) * (s - piece.s0);
    const double half = 0.5 * c.length + 2.0;  // clear of the junctions at the lane's ends
    if (curb == nullptr || pos < half || pos > curb->length - half) {
      ++out.dropped;
      continue;
    }
    c.edge = curb->edge;
    c.lane = curb->index;
    c.pos = quantised(pos);
    const double a = std::abs(c.angle_deg) * kPi / 180.0;
    const double across = c.width * std::cos(a) + c.length * std::sin(a);
    c.lat = quantised(-0.5 * curb->width + offset + 0.5 * across);
    std::vector<OrientedBox> with = boxes;
    with.push_back(parked_box(net, c));
    const double span0 = s - 0.5 * c.length - 1.5, span1 = s + 0.5 * c.length + 1.5;
    double gap = curb_gap(net, path, f.corridor, &reach, with, with.back(), span0, span1);
    if (f.gap == GapClass::kNarrow && std::isfinite(gap)) {
      // Move the car across so that the gap beside it is the drawn one.
      c.lat = quantised(c.lat + gap - target_gap);
      with.back() = parked_box(net, c);
      gap = curb_gap(net, path, f.corridor, &reach, with, with.back(), span0, span1);
    }
    bool clear = std::abs(c.lat) <= 0.5 * curb->width && std::isfinite(gap);
    for (const OrientedBox& b : boxes) clear = clear && distance(b, with.back()) >= 0.8;
    const bool fits = f.gap == GapClass::kPassable ? gap >= pass : gap >= narrow && gap < pass;
    if (!clear || !fits) {
      ++out.dropped;
      continue;
    }
    c.id = "parked_" + std::to_string(out.cars.size());
    out.cars.push_back(c);
    boxes.push_back(with.back());
    out.min_gap = std::min(out.min_gap, gap);
  }
  // Scenario files list cars in any order; along the route reads best.
  std::stable_sort(out.cars.begin(), out.cars.end(), [&](const ParkedCar& a, const ParkedCar& b) {
    return path.s_of(a.edge, a.pos) < path.s_of(b.edge, b.pos);
  });
  return out;
}

// The narrowest corridor (the builder's lane extents clipped to the road surface) on the normal
// lanes of the route up to `s_to` [m], at stations every 0.5 m.
double narrowest_corridor(const RoadNetwork& net, const RoutePath& path, CorridorMode mode,
                          const RoadReach& reach, double s_to) {
  double w = std::numeric_limits<double>::infinity();
  for (double s = 0.0; s <= std::min(s_to, path.length()); s += 0.5) {
    if (path.pieces()[path.piece_at(s)].lane->internal) continue;
    const auto [left, right] = uncut_extent(net, path, mode, &reach, s);
    w = std::min(w, left - right);
  }
  return w;
}

}  // namespace

namespace {

// Why the scenario loader refuses a drawn text (empty if it accepts it): the text is loaded as
// `testbed run` would, with its map given as the network's own path.
std::string refusal(std::string text, const std::string& map_ref, const RoadNetwork& net) {
  const std::string key = "\nmap: " + map_ref + "\n";
  const auto at = text.find(key);
  if (at != std::string::npos)
    text.replace(at, key.size(), "\nmap: " + std::filesystem::absolute(net.path()).string() + "\n");
  char tmpl[] = "/tmp/testbed_draw_XXXXXX";
  const int fd = ::mkstemp(tmpl);
  if (fd < 0) return "";
  ::close(fd);
  const std::string file = std::string(tmpl) + ".yaml";
  std::rename(tmpl, file.c_str());
  std::ofstream(file) << text;
  std::string why;
  try {
    validate_scenario(load_scenario(file), net);
  } catch (const InputError& e) {
    why = e.field() + ": " + e.what();
  }
  std::remove(file.c_str());
  return why;
}

// True when the car's four corners at the start (rear axle at `pos` on the lane, heading along
// it), each kStartRoom farther out to its side, lie on the road: a start at the very beginning of
// a lane can stick out over the junction, and one at the end of a short lane can point at an
// island just beyond it (hersfeld_passable-84: the front corner 0.1 m from the island at 5.9 m/s,
// heading 10 degrees towards it, where no plan keeps off it).
bool stands_on_road(const RoadSurface& road, const Lane& lane, double pos,
                    const planner::VehicleParams& veh) {
  constexpr double kStartRoom = 0.25;  // [m]
  double h = 0.0;
  const Point2 p = lane_point(lane, pos, 0.0, &h);
  const double c = std::cos(h), s = std::sin(h);
  const double front = veh.length - veh.rear_overhang, half = 0.5 * veh.width + kStartRoom;
  for (const double lon : {-veh.rear_overhang, front}) {
    for (const double lat : {-half, half}) {
      if (!road.on_road({p.x + lon * c - lat * s, p.y + lon * s + lat * c})) return false;
    }
  }
  return true;
}

}  // namespace

namespace {

// The goal `length` along the path from s_start (moved out of a junction to the start of the
// next lane) and the route cut kPastGoal beyond it.
struct Goal {
  double s = 0.0;  // on the path [m]
  const PathPiece* piece = nullptr;
  double pos = 0.0;  // on its lane [m]
  std::vector<std::string> route;
};

// Places the goal; why it cannot be placed (empty if it can).
std::string place_goal(const RoadNetwork& net, const RoutePath& path, const RouteDraw& rd,
                       double s_start, double length, Goal& g) {
  g.s = s_start + length;
  int gi = path.piece_at(g.s);
  while (gi + 1 < static_cast<int>(path.pieces().size()) && path.pieces()[gi].lane->internal) ++gi;
  const PathPiece& gp = path.pieces()[gi];
  g.piece = &gp;
  g.s = std::max(g.s, gp.s0 + 1.0);
  const double goal_len = std::min(gp.lane->length, net.lane(gp.lane->edge, 0)->length);
  g.pos = quantised(
      std::min(gp.lane->length / std::max(gp.length, 1e-9) * (g.s - gp.s0), goal_len - 0.5));
  if (g.pos < 0.5) return "goal lane too short";
  // The route goes on past the goal (kPastGoal), so that reaching the goal does not mean
  // stopping at the end of the route.
  size_t last = gp.route_index;
  for (const PathPiece& p : path.pieces()) {
    if (p.route_index >= 0 && p.s0 + p.length < g.s + kPastGoal) last = p.route_index;
  }
  last = std::min(rd.edges.size() - 1, last + 1);
  if (path.pieces().back().s0 + path.pieces().back().length < g.s + kPastGoal)
    return "the route ends at the goal";
  g.route.assign(rd.edges.begin(), rd.edges.begin() + last + 1);
  return "";
}

// The smallest radius of the path's turns before s_end (infinite for none) [m].
double sharpest_turn(const RoutePath& path, double s_end) {
  double sharpest = std::numeric_limits<double>::infinity();
  for (const PathTurn& t : path.turns()) {
    if (t.s0 < s_end) sharpest = std::min(sharpest, t.radius);
  }
  return sharpest;
}

// A careful driver's comfortable lateral acceleration in a turn and deceleration before it
// [m/s^2] (the planner's limits are 3 and 4).
constexpr double kComfortLatAcc = 1.5, kComfortDecel = 1.5;

}  // namespace

double approach_speed(const RoutePath& path, double s_start) {
  double v2 = std::numeric_limits<double>::infinity();
  for (const PathTurn& t : path.turns()) {
    if (t.s1 <= s_start || !std::isfinite(t.radius)) continue;
    const double d = std::max(0.0, t.s0 - s_start);
    v2 = std::min(v2, kComfortLatAcc * t.radius + 2.0 * kComfortDecel * d);
  }
  return std::sqrt(v2);
}

namespace {

// The speeds and traffic drawn for one scenario (behind: [0], oncoming: [1]).
struct Speeds {
  double start = 0.0, target = 0.0;
  double period[2] = {0.0, 0.0}, speed[2] = {0.0, 0.0};
};

Speeds draw_speeds(const RandomFamily& f, Draw& d) {
  Speeds v;
  v.start = d.uniform(f.start_speed);
  v.target = d.uniform(f.target_speed);
  const TrafficDraw td[2] = {f.behind, f.oncoming};
  for (int k = 0; k < 2; ++k) {
    v.period[k] = d.uniform(td[k].period);
    v.speed[k] = d.uniform(td[k].speed);
  }
  return v;
}

// Everything one attempt drew, for the scenario's text.
struct Drawing {
  const RouteDraw& rd;
  const Goal& goal;
  const Placed& parked;
  const Speeds& v;
  std::vector<std::string> oncoming;  // the oncoming flow's route
  double duration = 0.0, s_start = 0.0, sharpest = 0.0, r_min = 0.0;
  double red_wait = 0.0;  // the longest the lights on the route may hold the car (in duration)
};

// One line on what was drawn.
std::string draw_note(const Drawing& w) {
  std::ostringstream note;
  note << "route " << num(w.goal.s - w.s_start) << " m over " << w.goal.route.size() << " edges, "
       << w.parked.cars.size() << " parked cars";
  if (!w.parked.cars.empty()) note << " (narrowest gap " << num(w.parked.min_gap) << " m)";
  note << ", sharpest turn "
       << (std::isfinite(w.sharpest) ? num(w.sharpest) + " m" : std::string("none")) << " (car "
       << num(w.r_min) << " m)";
  if (w.red_wait > 0.0) note << ", red lights up to " << num(w.red_wait) << " s";
  return note.str();
}

// The ego's section and the corridor mode.
void write_ego(std::ostream& y, const RandomFamily& f, const Drawing& w) {
  y << "ego:\n  route: " << route_text(w.goal.route) << "\n  start: {lane: " << w.rd.start_lane
    << ", pos: " << num(w.rd.start_pos) << ", speed: " << num(w.v.start) << "}\n"
    << "  goal: {edge: " << quoted(w.goal.piece->lane->edge) << ", pos: " << num(w.goal.pos)
    << "}\n"
    << "  target_speed: " << num(w.v.target) << "\n"
    << "  vehicle: {length: " << num(f.vehicle.length) << ", width: " << num(f.vehicle.width)
    << ", wheelbase: " << num(f.vehicle.wheelbase)
    << ", rear_overhang: " << num(f.vehicle.rear_overhang) << "}\n";
  y << "corridor: {lanes: " << to_string(f.corridor) << "}\n";
}

// The parked cars and the flows behind and oncoming.
void write_others(std::ostream& y, const RandomFamily& f, const RoadNetwork& net,
                  const Drawing& w) {
  if (!w.parked.cars.empty()) {
    y << "parked:\n";
    for (const ParkedCar& c : w.parked.cars) {
      y << "  - {edge: " << quoted(c.edge) << ", lane: " << c.lane << ", pos: " << num(c.pos)
        << ", lat: " << num(c.lat) << ", length: " << num(c.length) << ", width: " << num(c.width)
        << ", angle: " << num(c.angle_deg) << "}\n";
    }
  }
  std::ostringstream flows;
  if (f.behind.enabled) {
    flows << "    - {route: " << route_text(w.goal.route) << ", lane: " << w.rd.start_lane
          << ", period: " << num(w.v.period[0]) << ", speed: " << num(w.v.speed[0])
          << ", begin: 2.0}\n";
  }
  if (f.oncoming.enabled && !w.oncoming.empty()) {
    flows << "    - {route: " << route_text(w.oncoming)
          << ", lane: " << curb_lane(net, w.oncoming[0])->index
          << ", period: " << num(w.v.period[1]) << ", speed: " << num(w.v.speed[1]) << "}\n";
  }
  if (!flows.str().empty()) y << "traffic:\n  flows:\n" << flows.str();
}

// The scenario file's text.
std::string scenario_text(const RandomFamily& f, const RoadNetwork& net, const Drawing& w,
                          std::uint64_t seed, int attempt, const std::string& map_ref,
                          const std::string& name, const std::string& note) {
  std::ostringstream y;
  y << "# Drawn by `testbed draw` from family " << f.name << ", seed " << seed << " (attempt "
    << attempt << "): " << note << ".\n";
  y << "name: " << name << "\nmap: " << map_ref << "\nduration: " << num(w.duration)
    << "\nseed: " << (seed % 1000000007ULL) << "\n";
  write_ego(y, f, w);
  write_others(y, f, net, w);
  if (f.steer_max != planner::Limits{}.steer_max)
    y << "planner: {limits: {steer_max: " << num(f.steer_max) << "}}\n";
  y << "loop: {obstacle_margin: " << num(f.obstacle_margin) << "}\n";
  y << "expect: success\n";
  return y.str();
}

// What one draw keeps fixed over its attempts.
struct DrawSetup {
  const RandomFamily& f;
  const RoadNetwork& net;
  RoadSurface road;
  double r_min, front, min_width;
  std::uint64_t seed;
  const std::string& map_ref;
  const std::string& name;
};

// One attempt: the scenario, or why it was rejected (in `reject`).
std::optional<DrawnScenario> draw_once(const DrawSetup& c, Draw& d, int attempt,
                                       std::string& reject) {
  const RandomFamily& f = c.f;
  const RoadNetwork& net = c.net;
  const auto rejected = [&](std::string why) {
    reject = std::move(why);
    return std::nullopt;
  };
  const double length = d.uniform(f.route_length);
  RouteDraw rd = walk_route(net, d, length + kPastGoal + 5.0);
  if (!rd.reject.empty()) return rejected(rd.reject);
  if (!stands_on_road(c.road, *net.lane(rd.edges[0], rd.start_lane), rd.start_pos, f.vehicle))
    return rejected("the car would not stand on the road at the start");
  const RoutePath path = RoutePath::build(net, rd.edges, rd.start_lane, net.path());
  const double s_start = path.s_of(rd.edges[0], rd.start_pos);
  Goal goal;
  if (std::string why = place_goal(net, path, rd, s_start, length, goal); !why.empty())
    return rejected(why);
  const double sharpest = sharpest_turn(path, goal.s + kPastGoal);
  if (sharpest < c.r_min) {
    std::ostringstream os;
    os << "a turn of radius " << num(sharpest) << " m < " << num(c.r_min) << " m";
    return rejected(os.str());
  }
  const RoadReach reach(path, c.road);
  if (narrowest_corridor(net, path, f.corridor, reach, goal.s + c.front) < c.min_width)
    return rejected("a lane narrower than " + num(c.min_width) + " m");
  const Placed parked = park_cars(f, net, path, reach, d, s_start + 12.0, goal.s - 3.0);
  if (f.gap == GapClass::kNarrow && parked.cars.empty())
    return rejected("no narrow gap could be placed");
  Speeds v = draw_speeds(f, d);
  const double red_wait = route_signal_wait(net, goal.route);
  // Rounded down to the millimetre per second the scenario's text keeps.
  v.start = std::min(v.start, std::floor(1000.0 * approach_speed(path, s_start)) / 1000.0);
  const Drawing w{
      rd,
      goal,
      parked,
      v,
      oncoming_route(net, goal.route),
      std::ceil(f.duration_plus_s +
                f.duration_factor * (goal.s - s_start) / std::max(v.target, 0.5) + red_wait),
      s_start,
      sharpest,
      c.r_min,
      red_wait};
  const std::string note = draw_note(w);
  const std::string text = scenario_text(f, net, w, c.seed, attempt, c.map_ref, c.name, note);
  // What testbed run will refuse (a start footprint off the road, say) is redrawn here.
  if (std::string refused = refusal(text, c.map_ref, net); !refused.empty())
    return rejected(refused);
  return DrawnScenario{text, "success", note, attempt};
}

}  // namespace

DrawnScenario draw_scenario(const RandomFamily& f, const RoadNetwork& net, std::uint64_t seed,
                            const std::string& map_ref, const std::string& name) {
  Draw d{std::mt19937_64(seed)};
  // The builder's rule (closed_loop.cpp) for kFamilyCircles: a corridor narrower than this is
  // blocked (for four circles it is narrower still).
  const DrawSetup c{f,
                    net,
                    RoadSurface(net),
                    min_turning_radius(f.vehicle, f.steer_max),
                    f.vehicle.length - f.vehicle.rear_overhang,
                    2.0 * planner::collision_circles(f.vehicle, kFamilyCircles).radius + 0.2,
                    seed,
                    map_ref,
                    name};
  std::string last_reject;
  for (int attempt = 1; attempt <= f.max_attempts; ++attempt) {
    if (std::optional<DrawnScenario> drawn = draw_once(c, d, attempt, last_reject)) return *drawn;
  }
  throw std::runtime_error("family " + f.name + ": no acceptable draw in " +
                           std::to_string(f.max_attempts) + " attempts (last: " + last_reject +
                           ")");
}

}  // namespace sim
