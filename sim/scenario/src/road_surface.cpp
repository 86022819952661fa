#include "sim/scenario/road_surface.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <optional>
#include <vector>

#include "sim/io/geometry.hpp"

namespace sim {
namespace {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

// How far a lane's mitred corner may reach along each side beyond the capsules, in half widths
// (a turn of up to 2 atan 2 = 127 degrees is mitred in full, a sharper one clipped).
constexpr double kMiterLimit = 2.0;

BBox bounds(const std::vector<Point2>& poly) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return BBox(BPoint(x0, y0), BPoint(x1, y1));
}

}  // namespace

std::optional<std::vector<Point2>> miter_wedge(Point2 a, Point2 v, Point2 b, double h) {
  const double l1 = std::hypot(v.x - a.x, v.y - a.y), l2 = std::hypot(b.x - v.x, b.y - v.y);
  if (l1 < 1e-9 || l2 < 1e-9) return std::nullopt;
  const Point2 d1{(v.x - a.x) / l1, (v.y - a.y) / l1}, d2{(b.x - v.x) / l2, (b.y - v.y) / l2};
  const double cross = d1.x * d2.y - d1.y * d2.x, dot = d1.x * d2.x + d1.y * d2.y;
  if (std::abs(cross) < 1e-6 && dot > 0) return std::nullopt;  // straight on
  // The convex side is the right one of a left turn and the left one of a right turn.
  const double side = cross > 0 ? 1.0 : -1.0;
  const Point2 n1{side * d1.y, -side * d1.x}, n2{side * d2.y, -side * d2.x};
  const double turn = std::atan2(std::abs(cross), dot);
  const double reach = h * std::min(std::tan(0.5 * turn), kMiterLimit);
  const Point2 p1{v.x + h * n1.x, v.y + h * n1.y}, p2{v.x + h * n2.x, v.y + h * n2.y};
  return std::vector<Point2>{v,
                             p1,
                             {p1.x + reach * d1.x, p1.y + reach * d1.y},
                             {p2.x - reach * d2.x, p2.y - reach * d2.y},
                             p2};
}

struct RoadSurface::Index {
  struct Seg {
    Point2 a, b;
    double half_width;
  };
  std::vector<Seg> segs;
  std::vector<std::vector<Point2>> polygons;  ///< junction outlines and lanes' mitred corners
  bgi::rtree<std::pair<BBox, int>, bgi::rstar<16>> seg_tree, polygon_tree;
  double max_half = 0.0;
};

RoadSurface::RoadSurface(const RoadNetwork& net) : index_(std::make_unique<Index>()) {
  std::vector<std::pair<BBox, int>> sv, pv;
  auto add_polygon = [&](std::vector<Point2> poly) {
    pv.push_back({bounds(poly), static_cast<int>(index_->polygons.size())});
    index_->polygons.push_back(std::move(poly));
  };
  for (const Lane& l : net.lanes()) {
    if (!l.passenger) continue;
    const double h = 0.5 * l.width;
    for (size_t k = 0; k + 1 < l.shape.size(); ++k) {
      const Point2 a = l.shape[k], b = l.shape[k + 1];
      index_->max_half = std::max(index_->max_half, h);
      sv.push_back({BBox(BPoint(std::min(a.x, b.x) - h, std::min(a.y, b.y) - h),
                         BPoint(std::max(a.x, b.x) + h, std::max(a.y, b.y) + h)),
                    static_cast<int>(index_->segs.size())});
      index_->segs.push_back({a, b, h});
      if (k == 0) continue;
      if (auto w = miter_wedge(l.shape[k - 1], a, b, h)) add_polygon(std::move(*w));
    }
  }
  for (const Junction& j : net.junctions()) {
    if (j.shape.size() >= 3) add_polygon(j.shape);
  }
  index_->seg_tree = decltype(index_->seg_tree)(sv.begin(), sv.end());
  index_->polygon_tree = decltype(index_->polygon_tree)(pv.begin(), pv.end());
}

RoadSurface::~RoadSurface() = default;

bool RoadSurface::on_road(Point2 p, double tol) const {
  const BBox q(BPoint(p.x - tol, p.y - tol), BPoint(p.x + tol, p.y + tol));
  std::vector<std::pair<BBox, int>> hits;
  index_->seg_tree.query(bgi::intersects(q), std::back_inserter(hits));
  for (const auto& h : hits) {
    const auto& s = index_->segs[h.second];
    if (point_segment_distance(p, s.a, s.b) <= s.half_width + tol) return true;
  }
  hits.clear();
  index_->polygon_tree.query(bgi::intersects(q), std::back_inserter(hits));
  for (const auto& h : hits) {
    if (inside_polygon(p, index_->polygons[h.second])) return true;
  }
  return false;
}

}  // namespace sim
