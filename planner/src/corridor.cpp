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

namespace {

struct Fillet {
  bool apply = false;
  double tangent = 0.0;  // distance from the vertex to the tangent points
};

// Appends the fillet of corner p1 (incoming direction d1, turn angle `turn`) to out.
void append_fillet(Point2 p1, Point2 d1, double turn, double tangent, double step,
                   Polyline2& out) {
  const double r = tangent / std::tan(0.5 * std::abs(turn));
  const Point2 a{p1.x - tangent * d1.x, p1.y - tangent * d1.y};
  const double side = turn > 0.0 ? 1.0 : -1.0;
  const Point2 c{a.x - side * r * d1.y, a.y + side * r * d1.x};
  const int pieces = std::max(1, static_cast<int>(std::ceil(r * std::abs(turn) / step)));
  const double ax = a.x - c.x, ay = a.y - c.y;
  for (int k = 0; k <= pieces; ++k) {
    const double ang = turn * k / pieces;
    const double cs = std::cos(ang), sn = std::sin(ang);
    const Point2 q{c.x + cs * ax - sn * ay, c.y + sn * ax + cs * ay};
    // Neighbouring fillets meet at edge midpoints: do not repeat the junction.
    if (!out.empty() && std::hypot(q.x - out.back().x, q.y - out.back().y) < 1e-6) continue;
    out.push_back(q);
  }
}

// Offsets a polyline by `dist` towards `side` (+1 left, -1 right) with mitred vertices.
Polyline2 offset(const Polyline2& pts, double dist, double side) {
  const size_t n = pts.size();
  Polyline2 out(n);
  std::vector<Point2> nrm(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dx = pts[k + 1].x - pts[k].x, dy = pts[k + 1].y - pts[k].y;
    const double l = std::max(std::hypot(dx, dy), 1e-12);
    nrm[k] = {-side * dy / l, side * dx / l};
  }
  for (size_t k = 0; k < n; ++k) {
    Point2 m = k == 0 ? nrm[0] : k + 1 == n ? nrm[n - 2] : Point2{nrm[k - 1].x + nrm[k].x, nrm[k - 1].y + nrm[k].y};
    const double ml = std::hypot(m.x, m.y);
    m = ml > 1e-9 ? Point2{m.x / ml, m.y / ml} : nrm[std::min(k, n - 2)];
    // The mitre length keeps both adjacent edges exactly `dist` away.
    const Point2& ref = nrm[k == 0 ? 0 : k - 1];
    const double cosh = std::max(0.2, m.x * ref.x + m.y * ref.y);
    out[k] = {pts[k].x + dist / cosh * m.x, pts[k].y + dist / cosh * m.y};
  }
  return out;
}

}  // namespace

Polyline2 smooth_boundary(const Polyline2& pts, CorridorSide corridor,
                          const SmoothingOptions& o) {
  if (pts.size() < 3) return pts;
  const size_t n = pts.size();
  // Turning towards the corridor: the corridor's interior angle is below 180 degrees there.
  const double towards = corridor == CorridorSide::kLeftOfBoundary ? 1.0 : -1.0;
  std::vector<double> len(n - 1);
  std::vector<Point2> dir(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dx = pts[k + 1].x - pts[k].x, dy = pts[k + 1].y - pts[k].y;
    len[k] = std::hypot(dx, dy);
    dir[k] = len[k] > 1e-12 ? Point2{dx / len[k], dy / len[k]} : Point2{1.0, 0.0};
  }
  double bulge = 0.0;  // how far fillets of reflex corners moved onto the obstacle's side
  Polyline2 out;
  out.reserve(2 * n);
  out.push_back(pts[0]);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Point2 d1 = dir[i - 1], d2 = dir[i];
    const double turn = std::atan2(d1.x * d2.y - d1.y * d2.x, d1.x * d2.x + d1.y * d2.y);
    const double a = std::abs(turn);
    double tangent = 0.0;
    if (len[i - 1] > 1e-9 && len[i] > 1e-9 && a >= o.min_angle && a < 3.0) {
      // Fillets of neighbouring corners may use up to half of each edge.
      const double half = 0.5 * std::min(len[i - 1], len[i]);
      const double q = std::tan(0.25 * a);  // cut (or bulge) = tangent * tan(turn / 4)
      if (turn * towards > 0.0) {
        tangent = std::min(half, o.max_cut / q);
      } else if (a <= o.gentle_angle) {
        tangent = std::min(half, o.max_bulge / q);
        bulge = std::max(bulge, tangent * q);
      }
    }
    if (tangent > 1e-9) {
      append_fillet(pts[i], d1, turn, tangent, o.step, out);
    } else {
      out.push_back(pts[i]);
    }
  }
  out.push_back(pts[n - 1]);
  // A fillet at a reflex corner passes within `bulge` of the corner on the obstacle's side: move
  // the whole boundary that far towards the corridor, so that it stays on the safe side.
  if (bulge > 0.0) out = offset(out, bulge, towards);
  return out;
}

Polyline2 smooth_reference(const Polyline2& pts, const SmoothingOptions& o) {
  // Not a safety boundary: both kinds of corners are rounded as far as the edges allow.
  SmoothingOptions r = o;
  r.max_bulge = o.max_cut;
  r.gentle_angle = 3.0;
  Polyline2 out = pts;
  // Round left turns, then right turns, each with the corridor-side rule that cuts them.
  out = smooth_boundary(out, CorridorSide::kLeftOfBoundary, SmoothingOptions{r.min_angle, r.max_cut, 0.0, 0.0, r.step});
  out = smooth_boundary(out, CorridorSide::kRightOfBoundary, SmoothingOptions{r.min_angle, r.max_cut, 0.0, 0.0, r.step});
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
    l = smooth_boundary(l, CorridorSide::kRightOfBoundary, o.smoothing);
    r = smooth_boundary(r, CorridorSide::kLeftOfBoundary, o.smoothing);
    ref = smooth_reference(ref, o.smoothing);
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
