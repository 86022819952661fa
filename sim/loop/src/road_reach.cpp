#include "sim/loop/road_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {
namespace {

// Same tolerance as the road-departure check's corners (monitor.cpp): a point within it of a
// lane or junction counts as road.
constexpr double kTolerance = 0.1;

// Off-road stretches shorter than this along a ray are seams between a lane's end and a
// junction's outline (the map has them a few centimetres wide), not the road's edge [m] -- unless
// they run into the road's edge on the next ray (see RoadReach's constructor).
constexpr double kSeam = 0.5;

// An off-road stretch of a ray: its march steps [k0, k1]; `edge` once it counts as the road's
// edge.
struct OffRoad {
  int k0, k1;
  bool edge;
};

// The off-road stretches along the ray from c along the unit vector d, up to cap; the first one
// of at least kSeam ends the ray. Empty with `inf` set where c itself is off the road.
std::vector<OffRoad> march_out(const RoadSurface& road, Point2 c, Point2 d, double march,
                               double cap, bool* inf) {
  std::vector<OffRoad> out;
  *inf = !road.on_road(c, kTolerance);
  if (*inf) return out;
  const int steps = static_cast<int>(std::floor(cap / march + 1e-9));
  const int seam = static_cast<int>(std::ceil(kSeam / march - 1e-9));
  for (int k = 1; k <= steps; ++k) {
    if (road.on_road({c.x + k * march * d.x, c.y + k * march * d.y}, kTolerance)) continue;
    if (out.empty() || out.back().k1 != k - 1) out.push_back({k, k, false});
    out.back().k1 = k;
    if (k - out.back().k0 + 1 >= seam) {
      out.back().edge = true;
      return out;
    }
  }
  return out;
}

// A short stretch that overlaps the road's edge on a neighbouring ray is part of it: the thin
// tip of a traffic island between two roads that fork, which a ray crosses in under kSeam (it
// narrowed berlin_passable-5's corridor 4.5 m late). Spreads until nothing changes.
void spread_edges(std::vector<std::vector<OffRoad>>& rays) {
  const auto touches = [](const OffRoad& a, const std::vector<OffRoad>& ray) {
    for (const OffRoad& b : ray)
      if (b.edge && a.k0 <= b.k1 && b.k0 <= a.k1) return true;
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < rays.size(); ++i)
      for (OffRoad& r : rays[i]) {
        if (r.edge) continue;
        r.edge =
            (i > 0 && touches(r, rays[i - 1])) || (i + 1 < rays.size() && touches(r, rays[i + 1]));
        changed |= r.edge;
      }
  }
}

// The last on-road distance before the ray's first edge stretch, at most cap.
double reach_of(const std::vector<OffRoad>& ray, bool inf, double march, double cap) {
  if (inf) return std::numeric_limits<double>::infinity();
  for (const OffRoad& r : ray)
    if (r.edge) return (r.k0 - 1) * march;
  return cap;
}

}  // namespace

RoadReach::RoadReach(const RoutePath& path, const RoadSurface& road, double step, double march,
                     double cap)
    : step_(step), cap_(cap) {
  const int n = static_cast<int>(std::floor(path.length() / step)) + 1;
  std::vector<std::vector<OffRoad>> left(n), right(n);
  std::vector<char> inf(n);
  for (int i = 0; i < n; ++i) {
    const double s = std::min(i * step, path.length());
    const Point2 c = path.point_at(s);
    // The normal of the centre line over 1 m either side: the offset sides' normals at a kink.
    const Point2 p = path.point_at(s - 1.0), q = path.point_at(s + 1.0);
    const double h = std::atan2(q.y - p.y, q.x - p.x);
    const Point2 d{-std::sin(h), std::cos(h)};
    bool off = false;
    left[i] = march_out(road, c, d, march, cap, &off);
    right[i] = march_out(road, c, {-d.x, -d.y}, march, cap, &off);
    inf[i] = off;
  }
  spread_edges(left);
  spread_edges(right);
  left_.resize(n);
  right_.resize(n);
  for (int i = 0; i < n; ++i) {
    left_[i] = reach_of(left[i], inf[i], march, cap);
    right_[i] = reach_of(right[i], inf[i], march, cap);
  }
}

double RoadReach::least(double a, double b, int side) const {
  const std::vector<double>& v = side > 0 ? left_ : right_;
  const int n = static_cast<int>(v.size());
  const int i0 = std::clamp(static_cast<int>(std::floor(a / step_)), 0, n - 1);
  const int i1 = std::clamp(static_cast<int>(std::ceil(b / step_)), 0, n - 1);
  double best = std::numeric_limits<double>::infinity();
  for (int i = i0; i <= i1; ++i) best = std::min(best, v[i]);
  return best < cap_ ? best : std::numeric_limits<double>::infinity();
}

}  // namespace sim
