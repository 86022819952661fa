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
// junction's outline (the map has them a few centimetres wide), not the road's edge [m].
constexpr double kSeam = 0.5;

// Distance from c along the unit vector d to the last on-road sample before the first stretch of
// at least kSeam off the road, at most cap.
double march_out(const RoadSurface& road, Point2 c, Point2 d, double march, double cap) {
  if (!road.on_road(c, kTolerance)) return std::numeric_limits<double>::infinity();
  double last_on = 0.0;
  const int steps = static_cast<int>(std::floor(cap / march + 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * march;
    if (road.on_road({c.x + t * d.x, c.y + t * d.y}, kTolerance)) {
      last_on = t;
    } else if (t - last_on >= kSeam - 1e-9) {
      return last_on;
    }
  }
  return cap;
}

}  // namespace

RoadReach::RoadReach(const RoutePath& path, const RoadSurface& road, double step, double march,
                     double cap)
    : step_(step), cap_(cap) {
  const int n = static_cast<int>(std::floor(path.length() / step)) + 1;
  left_.resize(n);
  right_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double s = std::min(i * step, path.length());
    const Point2 c = path.point_at(s);
    // The normal of the centre line over 1 m either side: the offset sides' normals at a kink.
    const Point2 p = path.point_at(s - 1.0), q = path.point_at(s + 1.0);
    const double h = std::atan2(q.y - p.y, q.x - p.x);
    const Point2 d{-std::sin(h), std::cos(h)};
    left_[i] = march_out(road, c, d, march, cap);
    right_[i] = march_out(road, c, {-d.x, -d.y}, march, cap);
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
