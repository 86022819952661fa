// Squeezing through a narrow gap between parked cars. The obstacle margin is what a careful
// driver keeps at speed; where it closes the corridor, he passes the parked cars that narrow it
// with less, slowly. The planner's circles bulge beyond the car's sides (with six, 0.08 m), so
// the body keeps more than the squeeze margin beside the car. A car once squeezed stays so (the
// loop passes the list on): its cut-out must not widen back over the ego passing it.

#include <algorithm>
#include <cmath>
#include <optional>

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
    for (const Interval& x : iv) {
      if (x.b <= g.s0 || x.a >= g.s1) continue;
      g.left = std::min(g.left, x.min_left());
      g.right = std::max(g.right, x.max_right());
    }
    if (std::isfinite(g.left) && std::isfinite(g.right) && g.left >= g.right) best = g;
  }
  return best;
}

void line_up_for_squeeze(const SqueezedGap& g, CorridorBuild& out) {
  const double len = out.window_s1 - out.window_s0;
  const double centre = 0.5 * (g.left + g.right);
  // Eased in over kLineUp before the car and out after it (half a cosine: the slope at most
  // pi/2 centre/kLineUp).
  constexpr double kLineUp = 30.0, kStep = 1.0;  // [m]
  const auto shift = [&](double s) {
    const double d = s < g.s0 ? g.s0 - s : (s > g.s1 ? s - g.s1 : 0.0);
    return d >= kLineUp ? 0.0 : centre * 0.5 * (1.0 + std::cos(planner::kPi * d / kLineUp));
  };
  planner::OffsetProfile prof;
  for (double s = 0.0; s < len; s += kStep) prof.push_back({s, shift(s)});
  prof.push_back({len, shift(len)});
  out.reference = planner::offset_polyline(out.reference, prof, kStep);
}

}  // namespace sim::corridor
