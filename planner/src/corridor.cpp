#include "planner/corridor.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace planner {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BLine = bg::model::linestring<BPoint>;

BLine to_boost(const Polyline2& pts) {
  BLine l;
  for (const auto& p : pts) l.push_back(BPoint(p.x, p.y));
  return l;
}

Polyline make_polyline(const Polyline2& pts, bool index, const char* field) {
  try {
    return Polyline(pts, index);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(field) + ": " + e.what());
  }
}

}  // namespace

Polyline2 smooth_boundary(const Polyline2& pts, CorridorSide corridor, double radius,
                          double min_angle, double step) {
  if (pts.size() < 3 || !(radius > 0.0)) return pts;
  const size_t n = pts.size();
  // A corner is convex as seen from the corridor when the boundary turns towards it.
  const double convex_sign = corridor == CorridorSide::kLeftOfBoundary ? 1.0 : -1.0;
  Polyline2 out;
  out.reserve(n * 2);
  out.push_back(pts[0]);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Point2 p0 = pts[i - 1], p1 = pts[i], p2 = pts[i + 1];
    const double l1 = std::hypot(p1.x - p0.x, p1.y - p0.y);
    const double l2 = std::hypot(p2.x - p1.x, p2.y - p1.y);
    if (l1 < 1e-9 || l2 < 1e-9) {
      out.push_back(p1);
      continue;
    }
    const Point2 d1{(p1.x - p0.x) / l1, (p1.y - p0.y) / l1};
    const Point2 d2{(p2.x - p1.x) / l2, (p2.y - p1.y) / l2};
    const double turn = std::atan2(d1.x * d2.y - d1.y * d2.x, d1.x * d2.x + d1.y * d2.y);
    if (turn * convex_sign <= 0.0 || std::abs(turn) < min_angle || std::abs(turn) > 3.1) {
      out.push_back(p1);
      continue;
    }
    const double half = 0.5 * std::abs(turn);
    const double tangent = std::min({radius * std::tan(half), 0.5 * l1, 0.5 * l2});
    const double r = tangent / std::tan(half);
    const Point2 a{p1.x - tangent * d1.x, p1.y - tangent * d1.y};
    // Centre on the turning side of the incoming edge.
    const double side = turn > 0.0 ? 1.0 : -1.0;
    const Point2 c{a.x - side * r * d1.y, a.y + side * r * d1.x};
    const int pieces = std::max(2, static_cast<int>(std::ceil(r * std::abs(turn) / step)));
    const double ax = a.x - c.x, ay = a.y - c.y;
    for (int k = 0; k <= pieces; ++k) {
      const double ang = turn * k / pieces;
      const double cs = std::cos(ang), sn = std::sin(ang);
      out.push_back({c.x + cs * ax - sn * ay, c.y + sn * ax + cs * ay});
    }
  }
  out.push_back(pts[n - 1]);
  return out;
}

bool polylines_intersect(const Polyline2& a, const Polyline2& b) {
  if (a.size() < 2 || b.size() < 2) return false;
  return bg::intersects(to_boost(a), to_boost(b));
}

std::unique_ptr<PreparedCorridor> prepare_corridor(const Polyline2& reference, const Polyline2& left,
                                                   const Polyline2& right,
                                                   const CorridorOptions& o) {
  // Validate the raw input first so that errors name what the caller passed.
  make_polyline(reference, false, "reference");
  make_polyline(left, false, "left");
  make_polyline(right, false, "right");
  if (polylines_intersect(left, right)) {
    throw std::invalid_argument("left/right: the corridor's sides cross or touch");
  }
  Polyline2 l = left, r = right, ref = reference;
  if (o.smooth) {
    l = smooth_boundary(l, CorridorSide::kRightOfBoundary, o.radius, o.min_angle, o.step);
    r = smooth_boundary(r, CorridorSide::kLeftOfBoundary, o.radius, o.min_angle, o.step);
  }
  if (o.resample) {
    ref = resample(ref, o.step);
    l = resample(l, o.step);
    r = resample(r, o.step);
  }
  return std::unique_ptr<PreparedCorridor>(new PreparedCorridor{
      make_polyline(ref, o.build_index, "reference"), make_polyline(l, o.build_index, "left"),
      make_polyline(r, o.build_index, "right")});
}

double corridor_width_at(const PreparedCorridor& c, double s, double reach) {
  const Point2 p = c.reference.point_at(s);
  const double h = c.reference.heading_at(s);
  const Point2 n{-std::sin(h), std::cos(h)};
  const Point2 a{p.x - reach * n.x, p.y - reach * n.y};
  const Point2 b{p.x + reach * n.x, p.y + reach * n.y};
  const auto lu = c.left.crossings(a, b);
  const auto ru = c.right.crossings(a, b);
  if (lu.empty() || ru.empty()) return std::numeric_limits<double>::infinity();
  // Offsets along the normal; the widest span between any right and left crossing bounds the
  // drivable cross-section from above.
  const double lmax = (*std::max_element(lu.begin(), lu.end()) - 0.5) * 2.0 * reach;
  const double rmin = (*std::min_element(ru.begin(), ru.end()) - 0.5) * 2.0 * reach;
  return lmax - rmin;
}

}  // namespace planner
