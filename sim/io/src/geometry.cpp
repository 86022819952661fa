#include "sim/io/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sim {

std::array<Point2, 4> OrientedBox::corners() const {
  const double c = std::cos(heading), s = std::sin(heading);
  const double hl = 0.5 * length, hw = 0.5 * width;
  auto at = [&](double u, double v) { return Point2{x + u * c - v * s, y + u * s + v * c}; };
  return {at(-hl, -hw), at(hl, -hw), at(hl, hw), at(-hl, hw)};
}

OrientedBox footprint(const planner::State& s, const planner::VehicleParams& v) {
  const double d = v.rear_axle_to_center();
  return {s.x + d * std::cos(s.theta), s.y + d * std::sin(s.theta), s.theta, v.length, v.width};
}

bool overlap(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = a.corners(), cb = b.corners();
  for (const OrientedBox* box : {&a, &b}) {
    for (int k = 0; k < 2; ++k) {
      const double ang = box->heading + k * 1.5707963267948966;
      const double ax = std::cos(ang), ay = std::sin(ang);
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const auto& p : ca) {
        const double d = p.x * ax + p.y * ay;
        amin = std::min(amin, d);
        amax = std::max(amax, d);
      }
      for (const auto& p : cb) {
        const double d = p.x * ax + p.y * ay;
        bmin = std::min(bmin, d);
        bmax = std::max(bmax, d);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

double point_segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, L2 = dx * dx + dy * dy;
  const double t = L2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / L2, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

double distance(const OrientedBox& a, const OrientedBox& b) {
  if (overlap(a, b)) return 0.0;
  const auto ca = a.corners(), cb = b.corners();
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 4; ++k) {
      d = std::min(d, point_segment_distance(ca[i], cb[k], cb[(k + 1) % 4]));
      d = std::min(d, point_segment_distance(cb[i], ca[k], ca[(k + 1) % 4]));
    }
  }
  return d;
}

bool inside_polygon(Point2 p, const std::vector<Point2>& poly) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if (((poly[i].y > p.y) != (poly[j].y > p.y)) &&
        (p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)) {
      in = !in;
    }
  }
  return in;
}

planner::Polyline2 simplify_polyline(const planner::Polyline2& pts, double tol) {
  if (pts.size() <= 2) return pts;
  std::vector<bool> keep(pts.size(), false);
  keep.front() = keep.back() = true;
  // Spans still to split, as an explicit stack (a recursion could be as deep as the polyline).
  std::vector<std::pair<size_t, size_t>> spans = {{0, pts.size() - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const double d = point_segment_distance(pts[i], pts[a], pts[b]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tol) {
      keep[at] = true;
      spans.push_back({a, at});
      spans.push_back({at, b});
    }
  }
  planner::Polyline2 out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (keep[i]) out.push_back(pts[i]);
  }
  return out;
}

}  // namespace sim
