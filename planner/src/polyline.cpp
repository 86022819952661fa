#include "planner/polyline.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace planner {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BSegment = bg::model::segment<BPoint>;
using IndexValue = std::pair<BSegment, int>;

constexpr double kPi = 3.14159265358979323846;

double wrap_to_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

double squared_distance_to_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

}  // namespace

struct Polyline::Index {
  bgi::rtree<IndexValue, bgi::rstar<8>> tree;
};

Polyline::Polyline(const Polyline2& points, bool build_index) {
  pts_.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("point " + std::to_string(i) + " is not finite");
    }
    if (!pts_.empty() && std::hypot(p.x - pts_.back().x, p.y - pts_.back().y) < 1e-6) continue;
    pts_.push_back(p);
  }
  if (pts_.size() < 2) {
    throw std::invalid_argument("needs at least two distinct points (has " +
                                std::to_string(pts_.size()) + ")");
  }
  const int ns = num_segments();
  seg_len_.resize(ns);
  tangent_.resize(ns);
  seg_heading_.resize(ns);
  cum_s_.assign(pts_.size(), 0.0);
  for (int k = 0; k < ns; ++k) {
    const double dx = pts_[k + 1].x - pts_[k].x, dy = pts_[k + 1].y - pts_[k].y;
    seg_len_[k] = std::hypot(dx, dy);
    tangent_[k] = {dx / seg_len_[k], dy / seg_len_[k]};
    const double h = std::atan2(dy, dx);
    seg_heading_[k] = k == 0 ? h : seg_heading_[k - 1] + wrap_to_pi(h - seg_heading_[k - 1]);
    cum_s_[k + 1] = cum_s_[k] + seg_len_[k];
  }
  vertex_heading_.resize(pts_.size());
  vertex_heading_[0] = seg_heading_[0];
  vertex_heading_[ns] = seg_heading_[ns - 1];
  for (int k = 1; k < ns; ++k) vertex_heading_[k] = 0.5 * (seg_heading_[k - 1] + seg_heading_[k]);

  if (build_index) {
    std::vector<IndexValue> values;
    values.reserve(ns);
    for (int k = 0; k < ns; ++k) {
      values.emplace_back(BSegment(BPoint(pts_[k].x, pts_[k].y), BPoint(pts_[k + 1].x, pts_[k + 1].y)),
                          k);
    }
    index_ = std::make_unique<Index>();
    index_->tree = bgi::rtree<IndexValue, bgi::rstar<8>>(values.begin(), values.end());
  }
}

Polyline::~Polyline() = default;
Polyline::Polyline(Polyline&&) noexcept = default;
Polyline& Polyline::operator=(Polyline&&) noexcept = default;

int Polyline::nearest_segment(Point2 p, ProjectionMethod method) const {
  if (method == ProjectionMethod::kIndex && index_) {
    IndexValue out;
    index_->tree.query(bgi::nearest(BPoint(p.x, p.y), 1), &out);
    return out.second;
  }
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  const int ns = num_segments();
  for (int k = 0; k < ns; ++k) {
    const double d2 = squared_distance_to_segment(p, pts_[k], pts_[k + 1]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  return best;
}

Projection Polyline::project(Point2 p, ProjectionMethod method) const {
  return project_on(p, nearest_segment(p, method));
}

Projection Polyline::project_on(Point2 p, int k) const {
  const int ns = num_segments();
  const Point2 a = pts_[k];
  const Point2 u = tangent_[k];
  const double len = seg_len_[k];
  const double wx = p.x - a.x, wy = p.y - a.y;
  const double t = (wx * u.x + wy * u.y) / len;

  Projection r;
  r.segment = k;
  const bool extended_front = (k == 0 && t <= 0.0);
  const bool extended_back = (k == ns - 1 && t >= 1.0);
  const bool interior = (t > 0.0 && t < 1.0) || extended_front || extended_back;
  if (interior) {
    // Distance to the segment's line: affine in p, zero Hessian.
    r.t = t;
    r.foot = {a.x + t * len * u.x, a.y + t * len * u.y};
    r.dist = u.x * wy - u.y * wx;
    r.grad[0] = -u.y;
    r.grad[1] = u.x;
    r.s = cum_s_[k] + t * len;
    r.s_grad[0] = u.x;
    r.s_grad[1] = u.y;
    const double tc = std::clamp(t, 0.0, 1.0);
    const double dh = vertex_heading_[k + 1] - vertex_heading_[k];
    r.heading = vertex_heading_[k] + tc * dh;
    if (t > 0.0 && t < 1.0) {
      r.heading_grad[0] = dh / len * u.x;
      r.heading_grad[1] = dh / len * u.y;
    }
    r.curvature = dh / len;
    return r;
  }
  // Nearest feature is an interior vertex: Euclidean distance to it, signed by the side of the
  // vertex's pseudo-normal. This makes the distance C1 across the segment/vertex regions.
  const int v = t <= 0.0 ? k : k + 1;
  r.at_vertex = true;
  r.t = t <= 0.0 ? 0.0 : 1.0;
  r.foot = pts_[v];
  const double dx = p.x - pts_[v].x, dy = p.y - pts_[v].y;
  const double rr = std::hypot(dx, dy);
  double nx = -tangent_[v - 1].y - tangent_[v].y;
  double ny = tangent_[v - 1].x + tangent_[v].x;
  if (std::hypot(nx, ny) < 1e-12) {  // a cusp: fall back to the incoming segment's normal
    nx = -tangent_[v - 1].y;
    ny = tangent_[v - 1].x;
  }
  const double sign = (dx * nx + dy * ny) >= 0.0 ? 1.0 : -1.0;
  r.dist = sign * rr;
  if (rr > 1e-12) {
    const double ex = dx / rr, ey = dy / rr;
    r.grad[0] = sign * ex;
    r.grad[1] = sign * ey;
    r.hess[0] = sign * (1.0 - ex * ex) / rr;
    r.hess[1] = sign * (-ex * ey) / rr;
    r.hess[2] = sign * (1.0 - ey * ey) / rr;
  } else {
    const double nn = std::hypot(nx, ny);
    r.grad[0] = nx / nn;
    r.grad[1] = ny / nn;
  }
  r.s = cum_s_[v];
  r.heading = vertex_heading_[v];
  r.curvature = (seg_heading_[v] - seg_heading_[v - 1]) / (0.5 * (seg_len_[v - 1] + seg_len_[v]));
  return r;
}

std::vector<double> Polyline::crossings(Point2 a, Point2 b) const {
  std::vector<int> candidates;
  if (index_) {
    std::vector<IndexValue> hits;
    index_->tree.query(bgi::intersects(BSegment(BPoint(a.x, a.y), BPoint(b.x, b.y))),
                       std::back_inserter(hits));
    for (const auto& h : hits) candidates.push_back(h.second);
  } else {
    for (int k = 0; k < num_segments(); ++k) candidates.push_back(k);
  }
  std::vector<double> out;
  const double rx = b.x - a.x, ry = b.y - a.y;
  for (int k : candidates) {
    const Point2 p = pts_[k], q = pts_[k + 1];
    const double sx = q.x - p.x, sy = q.y - p.y;
    const double den = rx * sy - ry * sx;
    if (std::abs(den) < 1e-15) continue;  // parallel
    const double u = ((p.x - a.x) * sy - (p.y - a.y) * sx) / den;
    const double w = ((p.x - a.x) * ry - (p.y - a.y) * rx) / den;
    if (u >= 0.0 && u <= 1.0 && w >= 0.0 && w <= 1.0) out.push_back(u);
  }
  return out;
}

Point2 Polyline::point_at(double s) const {
  s = std::clamp(s, 0.0, length());
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(cum_s_.begin(), cum_s_.end(), s) - cum_s_.begin()) - 1, 0,
      num_segments() - 1);
  const double d = s - cum_s_[k];
  return {pts_[k].x + d * tangent_[k].x, pts_[k].y + d * tangent_[k].y};
}

double Polyline::heading_at(double s) const {
  s = std::clamp(s, 0.0, length());
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(cum_s_.begin(), cum_s_.end(), s) - cum_s_.begin()) - 1, 0,
      num_segments() - 1);
  const double tc = (s - cum_s_[k]) / seg_len_[k];
  return vertex_heading_[k] + tc * (vertex_heading_[k + 1] - vertex_heading_[k]);
}

Polyline2 resample(const Polyline2& pts, double step) {
  if (pts.size() < 2 || !(step > 0.0)) return pts;
  Polyline2 out;
  out.push_back(pts.front());
  for (size_t i = 1; i < pts.size(); ++i) {
    const Point2 a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / step - 1e-9)));
    for (int k = 1; k <= pieces; ++k) {
      const double f = static_cast<double>(k) / pieces;
      out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
    }
  }
  return out;
}

double polyline_length(const Polyline2& pts) {
  double s = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) s += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  return s;
}

}  // namespace planner
