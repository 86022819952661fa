#include "sim/loop/corridor_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/builtin_problems.hpp"
#include "planner/polyline.hpp"
#include "sim/loop/prediction.hpp"

namespace sim {
namespace {

using planner::kPi;

// Oncoming vehicles predicted for the planner: the nearest few (each adds a row per state and
// circle to the NLP).
constexpr size_t kMaxPredicted = 6;
// An oncoming vehicle within this of the route's reverse heading is predicted along the route;
// one more askew (turning at a junction) straight on [rad].
constexpr double kAlongPath = 0.35;
// Same-direction vehicles in the lanes beside the ego's are predicted from this far behind the
// ego's rear axle on [m].
constexpr double kBesideBehind = 15.0;
// How far beyond the window oncoming traffic is predicted from [m].
constexpr double kOncomingReach = 60.0;

// Piecewise-linear lateral extents along the window, in window arc length: left/right at a,
// left_b/right_b at b (equal on lanes; varying inside junctions).
struct Interval {
  double a, b, left, right, left_b, right_b;
  double left_at(double s) const {
    return b > a ? left + (s - a) / (b - a) * (left_b - left) : left;
  }
  double right_at(double s) const {
    return b > a ? right + (s - a) / (b - a) * (right_b - right) : right;
  }
  double min_left() const { return std::min(left, left_b); }
  double max_right() const { return std::max(right, right_b); }
  Interval cut(double s0, double s1) const {
    return {s0, s1, left_at(s0), right_at(s0), left_at(s1), right_at(s1)};
  }
};

void apply_notch(std::vector<Interval>& iv, double s0, double s1, bool right_side, double level) {
  std::vector<Interval> out;
  for (const Interval& x : iv) {
    if (x.b <= s0 || x.a >= s1) {
      out.push_back(x);
      continue;
    }
    if (x.a < s0) out.push_back(x.cut(x.a, s0));
    Interval mid = x.cut(std::max(x.a, s0), std::min(x.b, s1));
    if (right_side) {
      mid.right = std::max(mid.right, level);
      mid.right_b = std::max(mid.right_b, level);
    } else {
      mid.left = std::min(mid.left, level);
      mid.left_b = std::min(mid.left_b, level);
    }
    out.push_back(mid);
    if (x.b > s1) out.push_back(x.cut(s1, x.b));
  }
  iv = std::move(out);
}

// How far out a side reaches anywhere over [a, b] of the window (left: highest, right: lowest).
double outermost(const std::vector<Interval>& iv, double a, double b, bool right_side) {
  double e = right_side ? INFINITY : -INFINITY;
  for (const Interval& x : iv) {
    if (x.b <= a || x.a >= b) continue;
    const Interval y = x.cut(std::max(x.a, a), std::min(x.b, b));
    e = right_side ? std::min({e, y.right, y.right_b}) : std::max({e, y.left, y.left_b});
  }
  return e;
}

// The approach to a parked car's cut-out at `s_cut` narrows in steps of 1 m over kTaper metres
// instead of at a wall, but only ahead of `s_front` (the ego's front bumper, so that the
// corridor never moves onto the car). A car waiting behind a parked car for oncoming traffic
// stopped with its front circle at the wall, 0.6-1.7 m behind it, where it could no longer steer
// out beside it from standstill (issue 8, class 1); the taper keeps it a car length back, on a
// slope it can drive along.
void taper_before(std::vector<Interval>& iv, double s_cut, bool right_side, double level,
                  double s_front, double min_width) {
  constexpr double kTaper = 5.0, kStep = 1.0;  // [m]
  const int steps = static_cast<int>(kTaper / kStep);
  for (int k = 1; k <= steps; ++k) {
    const double a = s_cut - kTaper + (k - 1) * kStep, b = a + kStep;
    if (a < s_front + 0.5 || a < 0.0) continue;
    const double base = outermost(iv, a, b, right_side);
    if (!std::isfinite(base)) continue;
    double step = base + (level - base) * k / (steps + 1.0);
    // At least 1 m wider than the car passes: a taper must neither block a chicane of parked
    // cars nor squeeze the plan into a channel between the tapers of cars on both sides.
    constexpr double kRoom = 1.0;  // [m]
    double other = right_side ? INFINITY : -INFINITY;
    for (const Interval& x : iv) {
      if (x.b <= a || x.a >= b) continue;
      other = right_side ? std::min(other, x.min_left()) : std::max(other, x.max_right());
    }
    step = right_side ? std::min(step, other - min_width - kRoom)
                      : std::max(step, other + min_width + kRoom);
    if (right_side ? step > base : step < base) apply_notch(iv, a, b, right_side, step);
  }
}

// A parked car's cut-out: along the window [m], its side, and the level the side moved to.
struct Notch {
  double s0, s1;
  bool right;
  double level;
};

// Gaps between parked cars on the same side shorter than kBay are closed at the lower of the two
// cut-outs' levels, unless the route is inside a junction there: a careful driver passing a row
// of parked cars stays out of the short bays between them. Left open, the lateral cost pulled
// the plan into each bay, and the car stopped in one with its front 0.8 m behind the next car
// and too little room to swerve out (issue 8, class 1: 10 of the 14 stalls on the Berlin map).
void close_bays(std::vector<Interval>& iv, std::vector<Notch> notches, const RoutePath& path,
                double s0) {
  constexpr double kBay = 15.0;  // [m]
  std::sort(notches.begin(), notches.end(),
            [](const Notch& a, const Notch& b) { return a.s0 < b.s0; });
  auto in_junction = [&](double a, double b) {
    for (const PathPiece& p : path.pieces()) {
      if (p.lane->internal && p.s0 < b + s0 && p.s0 + p.length > a + s0) return true;
    }
    return false;
  };
  for (size_t i = 0; i < notches.size(); ++i) {
    for (size_t j = i + 1; j < notches.size(); ++j) {
      const Notch &a = notches[i], &b = notches[j];
      if (b.s0 - a.s1 > kBay) break;
      if (a.right != b.right) continue;
      if (b.s0 > a.s1 && !in_junction(a.s1, b.s0)) {
        apply_notch(iv, a.s1, b.s0, a.right,
                    a.right ? std::min(a.level, b.level) : std::max(a.level, b.level));
      }
      break;  // the next car on this side
    }
  }
}

// Clips the sides to the road surface in pieces of 1 m, each at the least reach within 0.5 m of
// it, where the road ends before the side (a traffic island between two roads that fork).
void clip_to_road(std::vector<Interval>& iv, const RoadReach& reach, double s0, double len) {
  constexpr double kPiece = 0.5, kAround = 0.25, kSlack = 1e-3;  // [m]
  for (double a = 0.0; a < len; a += kPiece) {
    const double b = std::min(a + kPiece, len);
    for (const bool right_side : {false, true}) {
      const double r = reach.least(s0 + a - kAround, s0 + b + kAround, right_side ? -1 : 1);
      if (!std::isfinite(r)) continue;
      const double level = right_side ? -r : r;
      const double side = outermost(iv, a, b, right_side);
      if (right_side ? side < level - kSlack : side > level + kSlack)
        apply_notch(iv, a, b, right_side, level);
    }
  }
}

// Distance from c along the normal (side +1 left, -1 right) to the junction's outline, capped.
double junction_reach(const Junction& j, Point2 c, double heading, double side) {
  const double cap = 6.0;
  const Point2 d{-side * std::sin(heading), side * std::cos(heading)};
  double best = cap;
  const size_t n = j.shape.size();
  for (size_t k = 0; k < n; ++k) {
    const Point2 p = j.shape[k], q = j.shape[(k + 1) % n];
    const double ex = q.x - p.x, ey = q.y - p.y;
    const double den = d.x * ey - d.y * ex;
    if (std::abs(den) < 1e-12) continue;
    const double t = ((p.x - c.x) * ey - (p.y - c.y) * ex) / den;    // along d
    const double u = ((p.x - c.x) * d.y - (p.y - c.y) * d.x) / den;  // along the edge
    if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

planner::OffsetProfile profile(const std::vector<Interval>& iv, bool left) {
  planner::OffsetProfile p;
  for (const Interval& x : iv) {
    p.push_back({x.a, left ? x.left : x.right});
    p.push_back({x.b, left ? x.left_b : x.right_b});
  }
  // Drop zero-length repeats (equal s and value) so that walls stay single.
  planner::OffsetProfile q;
  for (const auto& e : p) {
    if (!q.empty() && std::abs(q.back().first - e.first) < 1e-9 &&
        std::abs(q.back().second - e.second) < 1e-9)
      continue;
    q.push_back(e);
  }
  return q;
}

// Offsetting a polyline far to the inner side of a bend folds it into loops; cut every loop out
// at its self-intersection (the envelope that remains is the true offset curve).
Polyline2 remove_loops(Polyline2 p) {
  auto cross = [](Point2 a, Point2 b, Point2 c, Point2 d, Point2* x) {
    const double rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
    const double den = rx * sy - ry * sx;
    if (std::abs(den) < 1e-12) return false;
    const double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
    const double u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / den;
    if (t <= 1e-9 || t >= 1.0 - 1e-9 || u <= 1e-9 || u >= 1.0 - 1e-9) return false;
    *x = {a.x + t * rx, a.y + t * ry};
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i + 1 < p.size() && !changed; ++i) {
      // The loops of a fold are local: look a bounded number of points ahead.
      for (size_t j = i + 2; j + 1 < p.size() && j < i + 200 && !changed; ++j) {
        Point2 x;
        if (cross(p[i], p[i + 1], p[j], p[j + 1], &x)) {
          p.erase(p.begin() + i + 1, p.begin() + j + 1);
          p.insert(p.begin() + i + 1, x);
          changed = true;
        }
      }
    }
  }
  return p;
}

// Arc length along `ref` of the first point where the two sides cross; infinite if they do not.
double first_crossing(const Polyline2& left, const Polyline2& right, const Polyline2& ref) {
  double first = std::numeric_limits<double>::infinity();
  const planner::Polyline r(ref, false);
  for (size_t i = 0; i + 1 < left.size(); ++i) {
    const Point2 a = left[i], b = left[i + 1];
    for (size_t j = 0; j + 1 < right.size(); ++j) {
      const Point2 c = right[j], d = right[j + 1];
      if (std::max(c.x, d.x) < std::min(a.x, b.x) || std::min(c.x, d.x) > std::max(a.x, b.x) ||
          std::max(c.y, d.y) < std::min(a.y, b.y) || std::min(c.y, d.y) > std::max(a.y, b.y))
        continue;
      const double rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
      const double den = rx * sy - ry * sx;
      if (std::abs(den) < 1e-12) continue;
      const double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
      const double u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / den;
      if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) continue;
      const Point2 x{a.x + t * rx, a.y + t * ry};
      first = std::min(first, r.project(x, planner::ProjectionMethod::kLinear).s);
    }
  }
  return first;
}

}  // namespace

double idm_acceleration(double v, double v_desired, double gap, double v_lead, const IdmParams& p) {
  const double v0 = std::max(v_desired, 0.1);
  const double s_star =
      p.min_gap +
      std::max(0.0, v * p.time_headway + v * (v - v_lead) / (2.0 * std::sqrt(p.accel * p.decel)));
  const double g = std::max(gap, 0.1);
  return p.accel * (1.0 - std::pow(v / v0, 4) - (s_star / g) * (s_star / g));
}

std::pair<double, double> lane_extent(const RoadNetwork& net, const Lane& lane, CorridorMode mode) {
  double left = 0.5 * lane.width, right = -0.5 * lane.width;
  // Inside a junction the parallel internal lanes of the same bundle count as same-direction
  // lanes (a turn onto a two-lane street may use both).
  if (mode == CorridorMode::kOwnLane) return {left, right};
  const Edge* e = net.edge(lane.edge);
  // Contiguous passenger lanes on either side (higher index is further left).
  for (int idx = lane.index + 1;; ++idx) {
    const Lane* l = net.lane(lane.edge, idx);
    if (l == nullptr || !l->passenger) break;
    left += l->width;
  }
  for (int idx = lane.index - 1; idx >= 0; --idx) {
    const Lane* l = net.lane(lane.edge, idx);
    if (l == nullptr || !l->passenger) break;
    right -= l->width;
  }
  if (mode == CorridorMode::kWholeRoad && e != nullptr) {
    // Only if our lanes reach the edge's left side: the opposite edge's lanes continue from there.
    const bool leftmost = net.lane(lane.edge, static_cast<int>(e->lanes.size())) == nullptr;
    if (const Edge* o = net.opposite(*e); o != nullptr && leftmost) {
      for (int idx = static_cast<int>(o->lanes.size()) - 1; idx >= 0; --idx) {
        const Lane* l = net.lane(o->id, idx);
        if (l == nullptr || !l->passenger) break;
        left += l->width;
      }
    }
  }
  return {left, right};
}

CorridorBuild build_corridor(const CorridorRequest& r) {
  const RoutePath& path = *r.path;
  const RoadNetwork& net = *r.net;
  CorridorBuild out;
  out.target_speed = r.target_speed;
  const planner::Projection ep = path.project_near({r.ego.x, r.ego.y}, r.s_hint);
  out.ego_s = std::clamp(ep.s, 0.0, path.length());
  const double front = r.vehicle.wheelbase + r.vehicle.front_overhang();
  const double back = r.vehicle.rear_overhang + 10.0;
  const double reach = std::max(r.ego.v, r.target_speed) * r.horizon + 25.0;
  double s0 = std::max(0.0, out.ego_s - back);
  double s1 = std::min(path.length(), out.ego_s + front + reach);
  if (s1 - s0 < 5.0) s0 = std::max(0.0, s1 - 5.0);

  // Extents per lane of the path; inside a junction, its outline (a car swings wide in a turn
  // that its lane alone is too tight for), at least the lanes' own extent.
  std::vector<Interval> iv;
  for (size_t k = 0; k < path.pieces().size(); ++k) {
    const PathPiece& p = path.pieces()[k];
    const double a = std::max(p.s0, s0), b = std::min(p.s0 + p.length, s1);
    if (b <= a) continue;
    const auto [left, right] = lane_extent(net, *p.lane, r.mode);
    const Junction* j = p.lane->internal && r.mode != CorridorMode::kOwnLane
                            ? net.junction_of(p.lane->id)
                            : nullptr;
    if (j == nullptr || j->shape.size() < 3) {
      iv.push_back({a - s0, b - s0, left, right, left, right});
      continue;
    }
    // Rays to the outline, every metre; a junction's outline has notches at every crossing
    // street, so take the smallest reach within +-2 m and allow at most 2.5 m beyond the lanes.
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / 1.0)));
    std::vector<double> rl(pieces), rr(pieces);
    for (int q = 0; q < pieces; ++q) {
      const double sm = a + (b - a) * (q + 0.5) / pieces;
      const Point2 c = path.point_at(sm);
      const double h = path.heading_at(sm);
      rl[q] = std::clamp(junction_reach(*j, c, h, 1.0), left, left + 2.5);
      rr[q] = std::clamp(junction_reach(*j, c, h, -1.0), -right, -right + 2.5);
    }
    // Linear between the stations' values, so that the boundary has no steps inside the junction.
    std::vector<double> ml(pieces), mr(pieces), sm(pieces);
    for (int q = 0; q < pieces; ++q) {
      ml[q] = rl[q];
      mr[q] = rr[q];
      for (int w = std::max(0, q - 2); w <= std::min(pieces - 1, q + 2); ++w) {
        ml[q] = std::min(ml[q], rl[w]);
        mr[q] = std::min(mr[q], rr[w]);
      }
      sm[q] = a + (b - a) * (q + 0.5) / pieces - s0;
    }
    iv.push_back({a - s0, sm[0], ml[0], -mr[0], ml[0], -mr[0]});
    for (int q = 0; q + 1 < pieces; ++q)
      iv.push_back({sm[q], sm[q + 1], ml[q], -mr[q], ml[q + 1], -mr[q + 1]});
    iv.push_back(
        {sm[pieces - 1], b - s0, ml[pieces - 1], -mr[pieces - 1], ml[pieces - 1], -mr[pieces - 1]});
  }
  if (iv.empty()) iv.push_back({0.0, s1 - s0, 1.75, -1.75, 1.75, -1.75});
  iv.front().a = 0.0;
  iv.back().b = s1 - s0;
  for (size_t k = 1; k < iv.size(); ++k) iv[k].a = iv[k - 1].b;
  if (r.road_reach != nullptr) clip_to_road(iv, *r.road_reach, s0, s1 - s0);

  const Polyline2 ref_pts = path.slice(s0, s1);
  const planner::Polyline ref(ref_pts, false);

  // Obstacles: parked cars (inflated) and, where the corridor uses the opposite lanes, oncoming
  // traffic swept over the horizon.
  const double lane_half = [&]() {
    const PathPiece& p = path.pieces()[path.piece_at(out.ego_s)];
    return 0.5 * p.lane->width;
  }();
  double lead_s = std::numeric_limits<double>::infinity(), lead_speed = 0.0;
  // How far from the reference the corridor reaches anywhere in the window [m].
  double reach_lat = 0.0;
  for (const Interval& x : iv)
    reach_lat = std::max({reach_lat, x.left, x.left_b, -x.right, -x.right_b});
  std::vector<std::pair<double, double>> oncoming_cuts;  // along the window [m]
  struct Oncoming {
    double s;  // on the path [m]
    const Actor* actor;
    double lateral;      // [m], left positive
    bool along_path;     // predicted along the path (oncoming, same direction), else straight on
    int direction = -1;  // along the path: -1 oncoming, +1 the same direction
  };
  std::vector<Oncoming> moving;
  std::vector<Notch> parked_notches;
  // Oncoming traffic is looked for further ahead than the window reaches: at 10 m/s it covers
  // 60 m of the horizon towards the ego (a car first seen 63 m ahead met a passing ego head-on).
  const double s_far = std::min(path.length(), s1 + (r.predict_oncoming ? kOncomingReach : 0.0));
  const planner::Polyline far_ref(path.slice(s0, s_far), false);
  for (const Actor& a : r.actors) {
    OrientedBox box = a.box;
    planner::Projection pc = ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
    if (a.kind == Actor::Kind::kTraffic && r.predict_oncoming && s_far > s1 &&
        pc.s >= ref.length() - 1e-6) {
      const planner::Projection q =
          far_ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
      const double rel_far = std::remainder(
          a.box.heading - far_ref.heading_at(std::clamp(q.s, 0.0, far_ref.length())), 2.0 * kPi);
      if (std::abs(rel_far) > 0.75 * kPi && q.s > ref.length() &&
          std::abs(q.dist) <= reach_lat + 0.5 * std::hypot(a.box.length, a.box.width) + 1.0) {
        moving.push_back({q.s + s0, &a, q.dist, std::abs(rel_far) > kPi - kAlongPath});
        continue;
      }
    }
    // Traffic beyond the corridor's reach is no obstacle and no lead: on a curved reference its
    // nearest point may be anywhere (issue 8, class 4: a car 77 m off matched the far end).
    if (a.kind == Actor::Kind::kTraffic &&
        std::abs(pc.dist) > reach_lat + 0.5 * std::hypot(a.box.length, a.box.width) + 1.0)
      continue;
    const double rel = std::remainder(
        a.box.heading - ref.heading_at(std::clamp(pc.s, 0.0, ref.length())), 2.0 * kPi);
    const bool oncoming = std::abs(rel) > 0.75 * kPi;
    if (a.kind == Actor::Kind::kParked) {
      box = box.inflated(r.obstacle_margin);
    } else if (oncoming && r.mode == CorridorMode::kWholeRoad && r.predict_oncoming) {
      // Behind the ego's rear bumper it has passed; else the planner avoids it in time.
      if (pc.s + s0 + 0.5 * a.box.length > out.ego_s - r.vehicle.rear_overhang - 1.0)
        moving.push_back({pc.s + s0, &a, pc.dist, std::abs(rel) > kPi - kAlongPath});
      continue;
    } else if (r.predict_oncoming && std::abs(rel) > 0.25 * kPi && std::abs(rel) < 0.75 * kPi) {
      // Crossing the route (at a junction): avoided in time, going straight on.
      moving.push_back({pc.s + s0, &a, pc.dist, false});
      continue;
    } else if (oncoming && r.mode == CorridorMode::kWholeRoad) {
      // Swept towards the ego only as far as where the two will have passed each other: the
      // places it sweeps after that the ego has already left. Sweeping the whole horizon (at
      // 10 m/s, 60 m) moved the corridor's side onto an ego in the middle of passing a parked
      // car and left the planner no feasible plan (issue 8). The meeting is taken at half the
      // ego's speed (the plan may slow down), and the ego's length is passed too.
      const double gap = (pc.s + s0 - 0.5 * a.box.length) - (out.ego_s + front);
      const double v_ego = 0.5 * std::max(0.0, r.ego.v);
      const double meet =
          a.speed > 0.0 ? a.speed * (std::max(0.0, gap) + r.vehicle.length) / (a.speed + v_ego)
                        : 0.0;
      const double sweep = std::min(a.speed * r.horizon, meet + 2.0);
      box.x += 0.5 * sweep * std::cos(box.heading);
      box.y += 0.5 * sweep * std::sin(box.heading);
      box.length += sweep;
      box = box.inflated(r.obstacle_margin);
    } else {
      // Traffic in our lane ahead is the lead vehicle for the car-following rule.
      const planner::Projection pa =
          ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
      const double s_a = pa.s + s0;
      const bool in_lane = std::abs(pa.dist) < lane_half + 0.5 * a.box.width - 0.3;
      if (!oncoming && s_a > out.ego_s && in_lane) {
        const double rear = s_a - 0.5 * a.box.length;
        if (rear < lead_s) {
          lead_s = rear;
          lead_speed = a.speed;
          out.lead_id = a.id;
        }
      } else if (!oncoming && !in_lane && r.predict_oncoming &&
                 s_a + 0.5 * a.box.length > out.ego_s - kBesideBehind) {
        // Same-direction traffic in the lanes beside: the planner avoids it in time where it
        // swerves into those lanes (issue 8: hersfeld_passable-13 swerved around a parked car
        // into a car driving beside it).
        moving.push_back({s_a, &a, pa.dist, true, +1});
      }
      continue;
    }
    double smin = INFINITY, smax = -INFINITY, lmin = INFINITY, lmax = -INFINITY;
    for (const Point2& c : box.corners()) {
      const planner::Projection pc = ref.project(c, planner::ProjectionMethod::kLinear);
      smin = std::min(smin, pc.s);
      smax = std::max(smax, pc.s);
      lmin = std::min(lmin, pc.dist);
      lmax = std::max(lmax, pc.dist);
    }
    if (smax < 0.0 || smin > s1 - s0) continue;
    // Corners landing far apart along the reference (a box across a bend's two legs) are not
    // one obstacle beside the reference; a cut-out spanning them would close the window.
    if (smax - smin > box.length + box.width + 2.0) continue;
    // Does it reach into the corridor anywhere along its extent?
    bool touches = false;
    double room_if_right = INFINITY, room_if_left = INFINITY;
    for (const Interval& x : iv) {
      if (x.b <= smin || x.a >= smax) continue;
      if (lmax > std::min(x.right, x.right_b) && lmin < std::max(x.left, x.left_b)) touches = true;
      room_if_right = std::min(room_if_right, x.min_left() - std::max(x.max_right(), lmax));
      room_if_left = std::min(room_if_left, std::min(x.min_left(), lmin) - x.max_right());
    }
    if (!touches) continue;
    bool right_side = room_if_right >= room_if_left;
    double level = right_side ? lmax : lmin;
    if (a.kind == Actor::Kind::kTraffic) {
      // Oncoming traffic keeps to its side: its swept box (straight, while the road may bend)
      // narrows the corridor from the left down to the ego's own lane, never across it.
      right_side = false;
      level = std::max(lmin, lane_half);
    }
    if (a.kind == Actor::Kind::kParked)
      taper_before(iv, smin, right_side, level, out.ego_s - s0 + front, r.min_width);
    apply_notch(iv, smin, smax, right_side, level);
    out.cut.push_back(a.id);
    if (a.kind == Actor::Kind::kTraffic) oncoming_cuts.push_back({smin, smax});
    if (a.kind == Actor::Kind::kParked) parked_notches.push_back({smin, smax, right_side, level});
  }
  close_bays(iv, parked_notches, path, s0);

  // The nearest oncoming and crossing vehicles, predicted over the horizon.
  const auto ego_distance = [&](const Oncoming& o) {
    return std::hypot(o.actor->box.x - r.ego.x, o.actor->box.y - r.ego.y);
  };
  std::sort(moving.begin(), moving.end(), [&](const Oncoming& a, const Oncoming& b) {
    return ego_distance(a) < ego_distance(b);
  });
  const int n_states = static_cast<int>(std::lround(r.horizon / r.dt)) + 1;
  PredictionMargins margins;
  margins.side = r.obstacle_margin;
  for (size_t k = 0; k < moving.size() && k < kMaxPredicted; ++k) {
    const Oncoming& o = moving[k];
    out.moving.push_back(o.along_path ? predict_along(path, *o.actor, o.s, o.lateral, o.direction,
                                                      n_states, r.dt, margins)
                                      : predict_straight(*o.actor, n_states, r.dt, margins));
  }

  // Where the corridor is too narrow for the car, it ends; the front bumper stops before.
  const double ego_rel = out.ego_s - s0;
  double limit = INFINITY;
  for (const Interval& x : iv) {
    if (x.b <= ego_rel) continue;
    if (x.min_left() - x.max_right() < r.min_width) {
      const double block = std::max(x.a, ego_rel);  // where it narrows
      limit = std::max(0.0, block + s0 - out.ego_s - 0.3);
      out.stop = TravelStop::ahead(StopReason::kBlocked, block + s0 - out.ego_s);
      // Narrowed there by oncoming traffic: the car waits for it to pass (not stuck).
      for (const auto& [a, b] : oncoming_cuts) {
        if (x.a < b && x.b > a) {
          out.stop.reason = StopReason::kBlockedByOncoming;
          break;
        }
      }
      // The corridor must still reach past the car's front.
      s1 = std::min(s1, s0 + std::max(block, ego_rel + front + 1.0));
      break;
    }
  }
  // A turn tighter than the car can drive: stop before it (issue 8, class 5).
  if (r.min_turn_radius > 0.0) {
    for (const PathTurn& t : path.turns()) {
      if (t.s0 < out.ego_s + front || t.s0 > s1) continue;
      if (t.radius >= r.min_turn_radius) continue;
      const double stop = std::max(0.0, t.s0 - out.ego_s - 0.3);
      if (stop < limit) {
        limit = stop;
        out.stop = TravelStop::tight_turn(t.s0 - out.ego_s, t.radius, r.min_turn_radius);
      }
      break;
    }
  }
  if (s1 >= path.length() - 1e-6 && path.length() - out.ego_s < limit) {
    limit = std::max(0.0, path.length() - out.ego_s - 0.5);
    out.stop = TravelStop::of(StopReason::kEndOfRoute);
  }
  if (std::isfinite(lead_s)) {
    out.lead_gap = lead_s - (out.ego_s + front);
    const double a_idm = idm_acceleration(r.ego.v, r.target_speed, out.lead_gap, lead_speed, r.idm);
    out.target_speed = std::clamp(r.ego.v + a_idm * r.idm.horizon, 0.0, r.target_speed);
    const double lead_limit =
        std::max(0.0, lead_s + lead_speed * r.idm.horizon - r.idm.min_gap - out.ego_s);
    if (lead_limit < limit) {
      limit = lead_limit;
      out.stop = TravelStop::named(StopReason::kBehindLead, out.lead_id);
    }
  }
  // Red (and yellow, where the car can still stop comfortably) means stop at the line.
  if (r.signal_distance >= 0.0) {
    const char st = r.signal_state;
    const bool red = st == 'r' || st == 'R' || st == 'u';
    const bool yellow = st == 'y' || st == 'Y';
    const double comfortable = r.ego.v * r.ego.v / (2.0 * 2.5) + 1.0;
    if ((red && r.signal_distance > 0.3 * comfortable) ||
        (yellow && r.signal_distance > comfortable)) {
      const double stop = std::max(0.0, front + r.signal_distance - 1.0);
      if (stop < limit) {
        limit = stop;
        out.stop =
            TravelStop::named(red ? StopReason::kRedLight : StopReason::kYellowLight, r.signal_id);
      }
    }
  }
  out.max_travel = std::isfinite(limit) ? limit : -1.0;

  // Trim the intervals to the (possibly shortened) window and offset the reference.
  const double len = std::max(s1 - s0, 1.0);
  std::vector<Interval> trimmed;
  for (const Interval& x : iv) {
    if (x.a >= len) break;
    Interval y = x.cut(x.a, std::min(x.b, len));
    // Past a block the window still reaches beyond the car's front; where a cut-out closes the
    // corridor there, its sides would coincide (invalid input): keep them 0.1 m apart.
    auto open_up = [](double& l, double& r) {
      if (l - r >= 0.1) return;
      const double m = 0.5 * (l + r);
      l = m + 0.05;
      r = m - 0.05;
    };
    open_up(y.left, y.right);
    open_up(y.left_b, y.right_b);
    if (y.b - y.a > 1e-6) trimmed.push_back(y);
  }
  out.window_s0 = s0;
  out.window_s1 = s0 + len;
  out.reference = path.slice(s0, s0 + len);
  // At the route's end the corridor goes on straight, so that its sides do not end in the
  // hook that offsetting the last (often kinked) segment makes; the travel limit stays.
  if (s0 + len >= path.length() - 1e-6 && !trimmed.empty()) {
    constexpr double kExtension = 10.0;  // [m]
    const Point2 e = path.point_at(path.length()), b = path.point_at(path.length() - 2.0);
    const double h = std::atan2(e.y - b.y, e.x - b.x);
    out.reference.push_back({e.x + kExtension * std::cos(h), e.y + kExtension * std::sin(h)});
    const Interval& last = trimmed.back();
    trimmed.push_back(
        {last.b, last.b + kExtension, last.left_b, last.right_b, last.left_b, last.right_b});
  }
  out.left = remove_loops(planner::offset_polyline(out.reference, profile(trimmed, true), 1.0));
  out.right = remove_loops(planner::offset_polyline(out.reference, profile(trimmed, false), 1.0));
  // Sides that still cross (a fold the clean-ups missed) end the corridor before the crossing:
  // the planner gets a corridor it can use and a travel limit instead of invalid input.
  const double fold = first_crossing(out.left, out.right, out.reference);
  if (std::isfinite(fold)) {
    const double keep = std::max(fold - 1.0, ego_rel + front + 1.0);
    const double stop = std::max(0.0, fold - 1.0 - ego_rel);
    if (out.max_travel < 0.0 || stop < out.max_travel) {
      out.max_travel = stop;
      out.stop = TravelStop::ahead(StopReason::kCorridorFolds, fold - ego_rel);
    }
    out.reference = path.slice(s0, s0 + keep);
    std::vector<Interval> kept;
    for (const Interval& x : trimmed) {
      if (x.a < keep) kept.push_back(x.cut(x.a, std::min(x.b, keep)));
    }
    out.window_s1 = s0 + keep;
    out.left = remove_loops(planner::offset_polyline(out.reference, profile(kept, true), 1.0));
    out.right = remove_loops(planner::offset_polyline(out.reference, profile(kept, false), 1.0));
  }
  return out;
}

}  // namespace sim
