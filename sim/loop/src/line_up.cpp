#include "sim/loop/line_up.hpp"

#include <algorithm>
#include <cmath>

#include "planner/builtin_problems.hpp"

namespace sim {

double LineUp::weight(double s) const {
  const double d = s < s0 ? s0 - s : (s > s1 ? s - s1 : 0.0);
  return d >= kEase ? 0.0 : 0.5 * (1.0 + std::cos(planner::kPi * d / kEase));
}

Polyline2 lined_up(const LineUp& g, const RoutePath& path, double window_s0, double len,
                   const std::function<Point2(double)>& base, double step) {
  Polyline2 out;
  const int m = std::max(1, static_cast<int>(std::ceil(len / step - 1e-9)));
  for (int k = 0; k <= m; ++k) {
    const double s = std::min(k * step, len), w = g.weight(s);
    const Point2 b = base(s), c = path.point_at(window_s0 + s);
    const double h = path.heading_at(window_s0 + s);
    const Point2 gap{c.x - g.centre * std::sin(h), c.y + g.centre * std::cos(h)};
    out.push_back({(1.0 - w) * b.x + w * gap.x, (1.0 - w) * b.y + w * gap.y});
  }
  return out;
}

}  // namespace sim
