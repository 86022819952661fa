// Squeezing through a narrow gap between parked cars. The obstacle margin is what a careful
// driver keeps at speed; where it closes the corridor, he passes the parked cars that narrow it
// with less, slowly. The planner's circles bulge beyond the car's sides (with six, 0.08 m), so
// the body keeps more than the squeeze margin beside the car. A car once squeezed stays so (the
// loop passes the list on): its cut-out must not widen back over the ego passing it. Open gaps
// barely wider than the circles that the reference runs into are squeezed too
// (CorridorRequest::squeeze_slack): there the plans swerved in too late and stalled.

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

#include "corridor_parts.hpp"
#include "planner/builtin_problems.hpp"

namespace sim::corridor {

namespace {

bool squeezes(const CorridorRequest& r) {
  return r.squeeze_margin >= 0.0 && r.squeeze_margin < r.obstacle_margin;
}

bool squeezed(const CorridorRequest& r, const std::string& id) {
  return r.squeezed != nullptr &&
         std::find(r.squeezed->begin(), r.squeezed->end(), id) != r.squeezed->end();
}

// The corridor's narrowest reach to the left and right over [s0, s1] of the window.
std::pair<double, double> narrowest(const Extents& iv, double s0, double s1) {
  double left = INFINITY, right = -INFINITY;
  for (const Interval& x : iv) {
    if (x.b <= s0 || x.a >= s1) continue;
    left = std::min(left, x.min_left());
    right = std::max(right, x.max_right());
  }
  return {left, right};
}

}  // namespace

double parked_margin(const CorridorRequest& r, const Actor& a) {
  return squeezes(r) && squeezed(r, a.id) ? r.squeeze_margin : r.obstacle_margin;
}

std::vector<std::string> squeeze_candidates(const CorridorRequest& r, const ActorsPlaced& actors,
                                            const Block& block) {
  std::vector<std::string> out;
  if (!squeezes(r) || block.by_oncoming) return out;
  for (const ParkedSeen& p : actors.parked) {
    if (p.squeezed || p.s1 <= block.s0 || p.s0 >= block.s1) continue;
    out.push_back(p.id);
  }
  return out;
}

std::optional<SqueezedGap> next_squeezed_gap(const CorridorRequest& r, const Window& w,
                                             const Extents& iv, const ActorsPlaced& actors) {
  const double rear = w.ego_s - r.vehicle.rear_overhang - w.s0, len = w.s1 - w.s0;
  std::optional<SqueezedGap> best;
  for (const ParkedSeen& p : actors.parked) {
    if (!p.squeezed) continue;
    SqueezedGap g{p.s0 - w.s0, std::min(p.s1 - w.s0, len), INFINITY, -INFINITY};
    if (g.s1 <= rear || g.s0 >= len || (best && g.s0 >= best->s0)) continue;
    std::tie(g.left, g.right) = narrowest(iv, g.s0, g.s1);
    if (std::isfinite(g.left) && std::isfinite(g.right) && g.left >= g.right) best = g;
  }
  return best;
}

std::vector<std::string> tight_gap_candidates(const CorridorRequest& r, const Window& w,
                                              const Extents& iv, const ActorsPlaced& actors) {
  std::vector<std::string> out;
  if (!squeezes(r) || r.squeeze_slack <= 0.0) return out;
  const double rear = w.ego_s - r.vehicle.rear_overhang - w.s0, len = w.s1 - w.s0;
  for (const ParkedSeen& p : actors.parked) {
    const double s0 = p.s0 - w.s0, s1 = p.s1 - w.s0;
    if (p.squeezed || s1 <= rear || s0 >= len) continue;
    const auto beside = [&](const std::pair<double, double>& c) {
      return c.second > s0 && c.first < s1;
    };
    if (std::any_of(actors.oncoming_cuts.begin(), actors.oncoming_cuts.end(), beside)) continue;
    const auto [left, right] = narrowest(iv, s0, std::min(s1, len));
    const bool runs_into = right > 0.0 || left < 0.0;
    if (runs_into && left - right < r.min_width + r.squeeze_slack) out.push_back(p.id);
  }
  return out;
}

void line_up_for_squeeze(const SqueezedGap& g, CorridorBuild& out) {
  const LineUp lu{g.s0, g.s1, 0.5 * (g.left + g.right)};
  const double len = out.window_s1 - out.window_s0;
  constexpr double kStep = 1.0;  // [m]
  planner::OffsetProfile prof;
  for (double s = 0.0; s < len; s += kStep) prof.push_back({s, lu.centre * lu.weight(s)});
  prof.push_back({len, lu.centre * lu.weight(len)});
  out.reference = planner::offset_polyline(out.reference, prof, kStep);
  out.line_up = lu;
}

}  // namespace sim::corridor
