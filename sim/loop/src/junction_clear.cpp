#include "sim/loop/junction_clear.hpp"

namespace sim {

std::vector<JunctionSpan> junction_spans(const RoutePath& path, double join) {
  std::vector<JunctionSpan> out;
  for (const PathPiece& p : path.pieces()) {
    if (!p.lane->internal) continue;
    const double a = p.s0, b = p.s0 + p.length;
    if (!out.empty() && a - out.back().b < join)
      out.back().b = b;
    else
      out.push_back({a, b});
  }
  return out;
}

int junction_ahead(const std::vector<JunctionSpan>& spans, double front, double slack) {
  for (size_t k = 0; k < spans.size(); ++k) {
    if (spans[k].b <= front) continue;
    return spans[k].a > front - slack ? static_cast<int>(k) : -1;
  }
  return -1;
}

int junction_blocked(const std::vector<JunctionSpan>& spans, const PlannedStop& stop, double decel,
                     double margin) {
  // A car that stands may stand a little past the junction's start, where the hold left it (it
  // holds the front circle, along the planner's reference line, bent in a turn).
  constexpr double kStandingSlack = 2.0, kStanding = 0.5;  // [m], [m/s]
  const bool standing = stop.speed < kStanding;
  // A stop at the route's end is where the run ends, not a wait.
  constexpr double kRouteEnd = 5.0;  // [m]
  if (stop.route_end - stop.stop_front < kRouteEnd) return -1;
  for (int k = junction_ahead(spans, stop.ego_front, standing ? kStandingSlack : 0.0);
       k >= 0 && k < static_cast<int>(spans.size()); ++k) {
    const JunctionSpan& j = spans[k];
    if (stop.stop_rear >= j.b) continue;    // stops past it
    if (stop.stop_front <= j.a) return -1;  // stops before it
    const double braking = stop.speed * stop.speed / (2.0 * decel);
    return standing || j.a - margin - stop.ego_front >= braking ? k : -1;
  }
  return -1;
}

}  // namespace sim
