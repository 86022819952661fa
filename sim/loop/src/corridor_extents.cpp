// The corridor's lateral extents along the window: per lane of the path, per junction its
// outline, clipped to the road surface; and the operations on them.

#include <algorithm>
#include <cmath>

#include "corridor_parts.hpp"

namespace sim::corridor {
namespace {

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

// The extents over [a, b] of the path inside junction `j`: its outline (a car swings wide in a
// turn that its lane alone is too tight for), at least the lanes' own extent (left, right).
void junction_extents(const RoutePath& path, const Junction& j, double a, double b, double s0,
                      double left, double right, Extents& iv) {
  // Rays to the outline, every metre; a junction's outline has notches at every crossing
  // street, so take the smallest reach within +-2 m and allow at most 2.5 m beyond the lanes.
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / 1.0)));
  std::vector<double> rl(pieces), rr(pieces);
  for (int q = 0; q < pieces; ++q) {
    const double sm = a + (b - a) * (q + 0.5) / pieces;
    const Point2 c = path.point_at(sm);
    const double h = path.heading_at(sm);
    rl[q] = std::clamp(junction_reach(j, c, h, 1.0), left, left + 2.5);
    rr[q] = std::clamp(junction_reach(j, c, h, -1.0), -right, -right + 2.5);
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

// Clips the sides to the road surface in pieces of 1 m, each at the least reach within 0.5 m of
// it, where the road ends before the side (a traffic island between two roads that fork).
void clip_to_road(Extents& iv, const RoadReach& reach, double s0, double len) {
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

// Makes the intervals tile the window [0, s1 - s0] without gaps (a lane of 3.5 m if the path has
// none there).
void tile_window(Extents& iv, const Window& w) {
  if (iv.empty()) iv.push_back({0.0, w.s1 - w.s0, 1.75, -1.75, 1.75, -1.75});
  iv.front().a = 0.0;
  iv.back().b = w.s1 - w.s0;
  for (size_t k = 1; k < iv.size(); ++k) iv[k].a = iv[k - 1].b;
}

// A lane's extents over [a, b] on the path, relative to the centre line. Where the line eases a
// step between lanes it runs beside its lane's centre (RoutePath::offset_at): the lane stays
// where it is, and a lane's width around the line is added (the car moves over into the next
// lane's place; clip_to_road cuts what is off the road).
void lane_interval(const RoutePath& path, int piece, double a, double b, double s0, double left,
                   double right, Extents& iv) {
  const PathPiece& p = path.pieces()[piece];
  // Cuts every metre along the ramps (the offset is a smoothstep; linear between the cuts).
  std::vector<double> cuts{a, b};
  for (double u = 0.0; u <= p.ramp_start; u += 1.0) cuts.push_back(p.s0 + u);
  for (double u = 0.0; u <= p.ramp_end; u += 1.0) cuts.push_back(p.s0 + p.length - u);
  cuts.erase(std::remove_if(cuts.begin(), cuts.end(), [&](double c) { return c < a || c > b; }),
             cuts.end());
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(),
                         [](double x, double y) { return std::abs(x - y) < 1e-9; }),
             cuts.end());
  const double half = 0.5 * p.lane->width;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double da = path.offset_at(cuts[k], piece), db = path.offset_at(cuts[k + 1], piece);
    if (da == 0.0 && db == 0.0) {
      iv.push_back({cuts[k] - s0, cuts[k + 1] - s0, left, right, left, right});
      continue;
    }
    iv.push_back({cuts[k] - s0, cuts[k + 1] - s0, std::max(left - da, half),
                  std::min(right - da, -half), std::max(left - db, half),
                  std::min(right - db, -half)});
  }
}

}  // namespace

void apply_notch(Extents& iv, double s0, double s1, bool right_side, double level) {
  Extents out;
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

double outermost(const Extents& iv, double a, double b, bool right_side) {
  double e = right_side ? INFINITY : -INFINITY;
  for (const Interval& x : iv) {
    if (x.b <= a || x.a >= b) continue;
    const Interval y = x.cut(std::max(x.a, a), std::min(x.b, b));
    e = right_side ? std::min({e, y.right, y.right_b}) : std::max({e, y.left, y.left_b});
  }
  return e;
}

double lateral_reach(const Extents& iv) {
  double reach = 0.0;
  for (const Interval& x : iv) reach = std::max({reach, x.left, x.left_b, -x.right, -x.right_b});
  return reach;
}

Window window_of(const CorridorRequest& r, double ego_s) {
  const RoutePath& path = *r.path;
  Window w;
  w.ego_s = ego_s;
  w.front = r.vehicle.wheelbase + r.vehicle.front_overhang();
  const double back = r.vehicle.rear_overhang + 10.0;
  const double reach = std::max(r.ego.v, r.target_speed) * r.horizon + 25.0;
  w.s0 = std::max(0.0, ego_s - back);
  w.s1 = std::min(path.length(), ego_s + w.front + reach);
  if (w.s1 - w.s0 < 5.0) w.s0 = std::max(0.0, w.s1 - 5.0);
  return w;
}

Extents path_extents(const CorridorRequest& r, const Window& w) {
  const RoutePath& path = *r.path;
  const RoadNetwork& net = *r.net;
  Extents iv;
  for (size_t k = 0; k < path.pieces().size(); ++k) {
    const PathPiece& p = path.pieces()[k];
    const double a = std::max(p.s0, w.s0), b = std::min(p.s0 + p.length, w.s1);
    if (b <= a) continue;
    const auto [left, right] = lane_extent(net, *p.lane, r.mode);
    const Junction* j = p.lane->internal && r.mode != CorridorMode::kOwnLane
                            ? net.junction_of(p.lane->id)
                            : nullptr;
    if (j == nullptr || j->shape.size() < 3) {
      lane_interval(path, static_cast<int>(k), a, b, w.s0, left, right, iv);
      continue;
    }
    junction_extents(path, *j, a, b, w.s0, left, right, iv);
  }
  tile_window(iv, w);
  if (r.road_reach != nullptr) clip_to_road(iv, *r.road_reach, w.s0, w.s1 - w.s0);
  return iv;
}

}  // namespace sim::corridor
