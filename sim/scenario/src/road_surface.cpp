#include "sim/scenario/road_surface.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <vector>

#include "sim/io/geometry.hpp"

namespace sim {
namespace {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
}  // namespace

struct RoadSurface::Index {
  struct Seg {
    Point2 a, b;
    double half_width;
  };
  std::vector<Seg> segs;
  std::vector<std::vector<Point2>> junctions;
  bgi::rtree<std::pair<BBox, int>, bgi::rstar<16>> seg_tree, junction_tree;
  double max_half = 0.0;
};

RoadSurface::RoadSurface(const RoadNetwork& net) : index_(std::make_unique<Index>()) {
  std::vector<std::pair<BBox, int>> sv, jv;
  for (const Lane& l : net.lanes()) {
    if (!l.passenger) continue;
    for (size_t k = 0; k + 1 < l.shape.size(); ++k) {
      const Point2 a = l.shape[k], b = l.shape[k + 1];
      const double h = 0.5 * l.width;
      index_->max_half = std::max(index_->max_half, h);
      sv.push_back({BBox(BPoint(std::min(a.x, b.x) - h, std::min(a.y, b.y) - h),
                         BPoint(std::max(a.x, b.x) + h, std::max(a.y, b.y) + h)),
                    static_cast<int>(index_->segs.size())});
      index_->segs.push_back({a, b, h});
    }
  }
  for (const Junction& j : net.junctions()) {
    if (j.shape.size() < 3) continue;
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const auto& p : j.shape) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
    jv.push_back(
        {BBox(BPoint(x0, y0), BPoint(x1, y1)), static_cast<int>(index_->junctions.size())});
    index_->junctions.push_back(j.shape);
  }
  index_->seg_tree = decltype(index_->seg_tree)(sv.begin(), sv.end());
  index_->junction_tree = decltype(index_->junction_tree)(jv.begin(), jv.end());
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
  index_->junction_tree.query(bgi::intersects(q), std::back_inserter(hits));
  for (const auto& h : hits) {
    if (inside_polygon(p, index_->junctions[h.second])) return true;
  }
  return false;
}

}  // namespace sim
