// The corridor's sides: the extents trimmed to the window, offset from the reference, cleaned
// of loops, and ended before the sides cross.

#include <algorithm>
#include <cmath>
#include <limits>

#include "corridor_parts.hpp"
#include "planner/builtin_problems.hpp"

namespace sim::corridor {
namespace {

planner::OffsetProfile profile(const Extents& iv, bool left) {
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

// The intervals cut to [0, len]. Past a block the window still reaches beyond the car's front;
// where a cut-out closes the corridor there, its sides would coincide (invalid input): they are
// kept 0.1 m apart.
Extents trimmed_to(const Extents& iv, double len) {
  auto open_up = [](double& l, double& r) {
    if (l - r >= 0.1) return;
    const double m = 0.5 * (l + r);
    l = m + 0.05;
    r = m - 0.05;
  };
  Extents trimmed;
  for (const Interval& x : iv) {
    if (x.a >= len) break;
    Interval y = x.cut(x.a, std::min(x.b, len));
    open_up(y.left, y.right);
    open_up(y.left_b, y.right_b);
    if (y.b - y.a > 1e-6) trimmed.push_back(y);
  }
  return trimmed;
}

// At the route's end the corridor goes on straight, so that its sides do not end in the hook
// that offsetting the last (often kinked) segment makes; the travel limit stays.
void extend_past_route_end(const RoutePath& path, Polyline2& reference, Extents& iv) {
  constexpr double kExtension = 10.0;  // [m]
  const Point2 e = path.point_at(path.length()), b = path.point_at(path.length() - 2.0);
  const double h = std::atan2(e.y - b.y, e.x - b.x);
  reference.push_back({e.x + kExtension * std::cos(h), e.y + kExtension * std::sin(h)});
  const Interval& last = iv.back();
  iv.push_back({last.b, last.b + kExtension, last.left_b, last.right_b, last.left_b, last.right_b});
}

void offset_from_reference(const Extents& iv, CorridorBuild& out) {
  out.left = remove_loops(planner::offset_polyline(out.reference, profile(iv, true), 1.0));
  out.right = remove_loops(planner::offset_polyline(out.reference, profile(iv, false), 1.0));
}

// Sides that still cross (a fold the clean-ups missed) end the corridor before the crossing:
// the planner gets a corridor it can use and a travel limit instead of invalid input.
void end_before_fold(const CorridorRequest& r, const Window& w, const Extents& iv,
                     CorridorBuild& out) {
  const double fold = first_crossing(out.left, out.right, out.reference);
  if (!std::isfinite(fold)) return;
  const double ego_rel = w.ego_s - w.s0;
  const double keep = std::max(fold - 1.0, ego_rel + w.front + 1.0);
  const double stop = std::max(0.0, fold - 1.0 - ego_rel);
  if (out.max_travel < 0.0 || stop < out.max_travel) {
    out.max_travel = stop;
    out.stop = TravelStop::ahead(StopReason::kCorridorFolds, fold - ego_rel);
  }
  out.reference = r.path->slice(w.s0, w.s0 + keep);
  Extents kept;
  for (const Interval& x : iv) {
    if (x.a < keep) kept.push_back(x.cut(x.a, std::min(x.b, keep)));
  }
  out.window_s1 = w.s0 + keep;
  offset_from_reference(kept, out);
}

}  // namespace

void offset_sides(const CorridorRequest& r, const Window& w, const Extents& iv,
                  CorridorBuild& out) {
  const RoutePath& path = *r.path;
  const double len = std::max(w.s1 - w.s0, 1.0);
  Extents trimmed = trimmed_to(iv, len);
  out.window_s0 = w.s0;
  out.window_s1 = w.s0 + len;
  out.reference = path.slice(w.s0, w.s0 + len);
  if (w.s0 + len >= path.length() - 1e-6 && !trimmed.empty())
    extend_past_route_end(path, out.reference, trimmed);
  offset_from_reference(trimmed, out);
  end_before_fold(r, w, trimmed, out);
}

}  // namespace sim::corridor
