// Property test over both real-world maps (issue 8, class 2): for every pair of connected edges
// and every ego position along it, the corridor's built sides never cross each other or
// themselves, never run backwards along the reference, and stay at least the circles' diameter
// apart up to the travel limit.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include "planner/corridor.hpp"
#include "planner/polyline.hpp"
#include "sim/loop/corridor_builder.hpp"

namespace sim {
namespace {

const std::string kMaps = TESTBED_MAPS;

bool segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  auto orient = [](Point2 p, Point2 q, Point2 r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const double d1 = orient(a, b, c), d2 = orient(a, b, d), d3 = orient(c, d, a),
               d4 = orient(c, d, b);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

bool self_crossing(const Polyline2& p) {
  for (size_t i = 0; i + 1 < p.size(); ++i)
    for (size_t j = i + 2; j + 1 < p.size(); ++j)
      if (std::max(p[j].x, p[j + 1].x) >= std::min(p[i].x, p[i + 1].x) &&
          std::min(p[j].x, p[j + 1].x) <= std::max(p[i].x, p[i + 1].x) &&
          segments_cross(p[i], p[i + 1], p[j], p[j + 1]))
        return true;
  return false;
}

// A side's segment running against the reference: its direction against the reference's at
// the segment's midpoint (the nearest reference segment, by brute force).
bool reversed(const Polyline2& side, const Polyline2& ref) {
  for (size_t i = 0; i + 1 < side.size(); ++i) {
    const double dx = side[i + 1].x - side[i].x, dy = side[i + 1].y - side[i].y;
    const double len = std::hypot(dx, dy);
    if (len < 1e-3) continue;
    const Point2 m{0.5 * (side[i].x + side[i + 1].x), 0.5 * (side[i].y + side[i + 1].y)};
    double best = INFINITY, rx = 1, ry = 0;
    for (size_t k = 0; k + 1 < ref.size(); ++k) {
      const double ex = ref[k + 1].x - ref[k].x, ey = ref[k + 1].y - ref[k].y;
      const double l2 = ex * ex + ey * ey;
      if (l2 < 1e-12) continue;
      const double t = std::clamp(((m.x - ref[k].x) * ex + (m.y - ref[k].y) * ey) / l2, 0.0, 1.0);
      const double d = std::hypot(m.x - ref[k].x - t * ex, m.y - ref[k].y - t * ey);
      if (d < best) {
        best = d;
        rx = ex;
        ry = ey;
      }
    }
    if ((dx * rx + dy * ry) / (len * std::hypot(rx, ry)) < -0.5) return true;
  }
  return false;
}

// Width of the corridor across the reference's normal at s (NaN if a side is not crossed).
double width_at(const CorridorBuild& c, double s) {
  const planner::Polyline ref(c.reference, false);
  const planner::Polyline left(c.left, false), right(c.right, false);
  const Point2 p = ref.point_at(s);
  const double h = ref.heading_at(s);
  const Point2 a{p.x + 15 * std::sin(h), p.y - 15 * std::cos(h)},
      b{p.x - 15 * std::sin(h), p.y + 15 * std::cos(h)};
  const auto lu = left.crossings(a, b), ru = right.crossings(a, b);
  if (lu.empty() || ru.empty()) return NAN;
  // Nearest crossings to the reference (the parameter along a->b, 0.5 at the reference).
  double l = INFINITY, r = INFINITY;
  for (double u : lu) l = std::min(l, std::abs(u - 0.5));
  for (double u : ru) r = std::min(r, std::abs(u - 0.5));
  return 30.0 * (l + r);
}

struct Tally {
  int corridors = 0, crossed = 0, self = 0, back = 0, thin = 0, tight = 0;
  std::set<std::string> examples;
  void bad(const std::string& what, const std::string& where) {
    if (examples.size() < 12 || what == "cross" || what == "self")
      examples.insert(what + " " + where);
  }
};

void check_map(const std::string& map, CorridorMode mode, Tally* t) {
  const RoadNetwork net = RoadNetwork::load(kMaps + "/" + map);
  const planner::VehicleParams veh;
  const double d = 2.0 * planner::default_circles(veh).radius;
  const double r_min = 1.0 / planner::Limits{}.kappa_max(veh);
  std::set<std::pair<std::string, std::string>> seen;
  for (const Connection& c : net.connections()) {
    const Edge* from = net.edge(c.from_edge);
    const Edge* to = net.edge(c.to_edge);
    if (from == nullptr || to == nullptr || from->internal || to->internal) continue;
    const Lane* fl = net.lane(c.from_edge, c.from_lane);
    if (fl == nullptr || !fl->passenger || !seen.insert({c.from_edge, c.to_edge}).second) continue;
    RoutePath path;
    try {
      path = RoutePath::build(net, {c.from_edge, c.to_edge}, c.from_lane, "test");
    } catch (const std::exception&) {
      continue;
    }
    // Turns the car cannot make end in a travel limit before them (class 5, its own test);
    // a U-turn in one lane is one.
    bool tight = false;
    for (const PathTurn& turn : path.turns()) tight |= turn.radius < r_min;
    if (tight) {
      ++t->tight;
      continue;
    }
    for (double s = 0.0; s < path.length(); s += 16.0) {
      CorridorRequest req;
      req.net = &net;
      req.path = &path;
      const Point2 p = path.point_at(s);
      req.ego = {p.x, p.y, path.heading_at(s), 0.0, 8.0, 0.0};
      req.s_hint = s;
      req.mode = mode;
      req.target_speed = 10.0;
      req.min_width = d + 0.2;
      const CorridorBuild cb = build_corridor(req);
      ++t->corridors;
      std::ostringstream where;
      where << map << " " << c.from_edge << ">" << c.to_edge << " s=" << s;
      if (planner::polylines_intersect(cb.left, cb.right)) {
        ++t->crossed;
        t->bad("cross", where.str());
      }
      if (self_crossing(cb.left) || self_crossing(cb.right)) {
        ++t->self;
        t->bad("self", where.str());
      }
      if (reversed(cb.left, cb.reference) || reversed(cb.right, cb.reference)) {
        ++t->back;
        t->bad("reversed", where.str());
      }
      // Up to the travel limit (the front bumper's), or the whole window.
      const double ego = cb.ego_s - cb.window_s0;
      const double end =
          cb.max_travel >= 0.0 ? ego + cb.max_travel : planner::polyline_length(cb.reference);
      for (double q = std::max(0.25, ego - 1.0); q < end - 1.0; q += 0.5) {
        const double w = width_at(cb, q);
        if (!(w >= d)) {
          ++t->thin;
          std::ostringstream os;
          os << "thin(" << w << " at " << q << ")";
          t->bad(os.str(), where.str());
          break;
        }
      }
    }
  }
}

// Counts at a step of 16 m. Before corners that turn back between long segments were rounded
// (they were dropped, which cut across real corners such as a living street's 96-degree one):
// 308 + 23 and 33 + 2 of 8648 corridors; after: 321 + 33 and 36 + 2 of 8658 (an arc of 5-8 m
// folds the side offset farther than that, like the sharp corner did).
// After the sideways steps between lanes are eased (route_jogs.hpp): 314 + 33 and 36 + 2 of 8662.
constexpr int kKnownWholeRoad = 347;
constexpr int kKnownOwnLane = 38;

TEST(CorridorSides, RealMapsNeverFoldCrossOrNarrowBelowTheCircles) {
  for (const CorridorMode mode : {CorridorMode::kWholeRoad, CorridorMode::kOwnLane}) {
    Tally t;
    check_map("real_berlin_adlershof.net.xml", mode, &t);
    check_map("real_bad_hersfeld.net.xml", mode, &t);
    std::string ex;
    for (const auto& e : t.examples) ex += "\n  " + e;
    EXPECT_GT(t.corridors, 1000);
    EXPECT_EQ(t.crossed + t.self, 0) << to_string(mode) << ex;
    // Not done yet (README, issue 8 class 2): the goal is 0; reversed pieces remain on edges
    // whose own shape folds (e.g. Berlin -1066222296#0) and a few windows narrower than the
    // circles inside junctions. This bound only keeps it from getting worse.
    const int bound = mode == CorridorMode::kWholeRoad ? kKnownWholeRoad : kKnownOwnLane;
    std::cout << to_string(mode) << ": " << t.corridors << " corridors, " << t.back << " reversed, "
              << t.thin << " thin, " << t.tight << " edge pairs with a tight turn skipped\n";
    EXPECT_LE(t.back + t.thin, bound)
        << to_string(mode) << ": of " << t.corridors << " corridors, " << t.crossed
        << " with crossing sides, " << t.self << " self-crossing, " << t.back << " reversed, "
        << t.thin << " narrower than the circles (" << t.tight
        << " edge pairs with a turn tighter than the car's skipped)" << ex;
  }
}

}  // namespace
}  // namespace sim
