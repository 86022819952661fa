#include "curb_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sim/loop/corridor_builder.hpp"

namespace sim {
namespace {

// The parameters t for which c + t n lies in the box (slab method); false if none.
bool cut_by_box(Point2 c, Point2 n, const OrientedBox& b, double* t0, double* t1) {
  const double ux = std::cos(b.heading), uy = std::sin(b.heading);
  const double dx = c.x - b.x, dy = c.y - b.y;
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  const double axes[2][3] = {{ux, uy, 0.5 * b.length}, {-uy, ux, 0.5 * b.width}};
  for (const auto& a : axes) {
    const double p = dx * a[0] + dy * a[1];    // coordinate of c along the axis
    const double q = n.x * a[0] + n.y * a[1];  // its rate along t
    if (std::abs(q) < 1e-12) {
      if (std::abs(p) > a[2]) return false;
      continue;
    }
    double ta = (-a[2] - p) / q, tb = (a[2] - p) / q;
    if (ta > tb) std::swap(ta, tb);
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
  }
  *t0 = lo;
  *t1 = hi;
  return lo <= hi;
}

}  // namespace

std::pair<double, double> uncut_extent(const RoadNetwork& net, const RoutePath& path,
                                       CorridorMode mode, const RoadReach* reach, double s) {
  auto [left, right] = lane_extent(net, *path.pieces()[path.piece_at(s)].lane, mode);
  if (reach != nullptr) {
    left = std::min(left, reach->least(s, s, 1));
    right = std::max(right, -reach->least(s, s, -1));
  }
  return {left, right};
}

double curb_gap(const RoadNetwork& net, const RoutePath& path, CorridorMode mode,
                const RoadReach* reach, const std::vector<OrientedBox>& boxes,
                const OrientedBox& target, double s_from, double s_to) {
  double worst = std::numeric_limits<double>::infinity();
  s_from = std::max(0.0, s_from);
  s_to = std::min(path.length(), s_to);
  for (double s = s_from; s <= s_to; s += 0.1) {
    const Point2 c = path.point_at(s);
    const double h = path.heading_at(s);
    const Point2 n{-std::sin(h), std::cos(h)};
    double a, b;
    if (!cut_by_box(c, n, target, &a, &b)) continue;
    const auto [left, right] = uncut_extent(net, path, mode, reach, s);
    std::vector<std::pair<double, double>> occupied;
    for (const OrientedBox& box : boxes) {
      if (cut_by_box(c, n, box, &a, &b) && b > right && a < left)
        occupied.push_back({std::max(a, right), std::min(b, left)});
    }
    std::sort(occupied.begin(), occupied.end());
    double widest = 0.0, edge = right;
    for (const auto& [lo, hi] : occupied) {
      widest = std::max(widest, lo - edge);
      edge = std::max(edge, hi);
    }
    widest = std::max(widest, left - edge);
    worst = std::min(worst, widest);
  }
  return worst;
}

}  // namespace sim
