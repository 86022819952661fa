// The limits on the ego's travel: where the corridor is blocked, before a turn too tight for the
// car, at the route's end, behind the lead vehicle, at a red or yellow light, and before a
// junction the car would stop in.

#include <algorithm>
#include <cmath>

#include "corridor_parts.hpp"

namespace sim::corridor {

namespace {

// Where a car waiting for oncoming traffic that closes the corridor at path s `block` stops its
// front bumper (path s): kHoldBack before the start of the parked cars the narrowing lies beside (a
// row of them back to its first), or before the narrowing. Standing 0.3 m behind a parked car
// beside an oncoming queue, it could not steer out once the queue had gone (hersfeld_passable-114).
double wait_before(double block, const std::vector<ParkedSeen>& parked) {
  double from = block;
  for (bool moved = true; moved;) {
    moved = false;
    for (const ParkedSeen& p : parked) {
      if (p.s0 < from - 1e-9 && from <= p.s1 + 0.5) from = p.s0, moved = true;
    }
  }
  return from - kHoldBack;
}

}  // namespace

std::optional<Block> limit_at_block(const CorridorRequest& r, Window& w, const Extents& iv,
                                    const ActorsPlaced& actors, TravelLimit& limit) {
  const auto& oncoming_cuts = actors.oncoming_cuts;
  // Where the corridor is too narrow for the car, it ends; the front bumper stops before.
  const double ego_rel = w.ego_s - w.s0;
  for (const Interval& x : iv) {
    if (x.b <= ego_rel) continue;
    if (x.min_left() - x.max_right() >= r.min_width) continue;
    const double block = std::max(x.a, ego_rel);  // where it narrows
    limit.limit = std::max(0.0, block + w.s0 - w.ego_s - 0.3);
    limit.stop = TravelStop::ahead(StopReason::kBlocked, block + w.s0 - w.ego_s);
    // Narrowed there by oncoming traffic: the car waits for it to pass (not stuck).
    const bool by_oncoming =
        std::any_of(oncoming_cuts.begin(), oncoming_cuts.end(),
                    [&](const auto& c) { return x.a < c.second && x.b > c.first; });
    if (by_oncoming) {
      limit.stop.reason = StopReason::kBlockedByOncoming;
      // Unless its front is past that already (it is beside the parked cars).
      const double wait = wait_before(block + w.s0, actors.parked) - 0.3 - w.ego_s;
      if (wait >= w.front) limit.limit = std::min(wait, limit.limit);
    }
    const Block found{block + w.s0, x.b + w.s0, by_oncoming};
    // The corridor must still reach past the car's front.
    w.s1 = std::min(w.s1, w.s0 + std::max(block, ego_rel + w.front + 1.0));
    return found;
  }
  return std::nullopt;
}

void limit_at_tight_turn(const CorridorRequest& r, const Window& w, TravelLimit& limit) {
  // A turn tighter than the car can drive: stop before it (issue 8, class 5).
  if (r.min_turn_radius <= 0.0) return;
  for (const PathTurn& t : r.path->turns()) {
    if (t.s0 < w.ego_s + w.front || t.s0 > w.s1) continue;
    if (t.radius >= r.min_turn_radius) continue;
    limit.lower(std::max(0.0, t.s0 - w.ego_s - 0.3),
                TravelStop::tight_turn(t.s0 - w.ego_s, t.radius, r.min_turn_radius));
    return;
  }
}

void limit_at_route_end(const CorridorRequest& r, const Window& w, TravelLimit& limit) {
  const double length = r.path->length();
  if (w.s1 >= length - 1e-6 && length - w.ego_s < limit.limit) {
    limit.limit = std::max(0.0, length - w.ego_s - 0.5);
    limit.stop = TravelStop::of(StopReason::kEndOfRoute);
  }
}

void limit_behind_lead(const CorridorRequest& r, const Window& w, const Lead& lead,
                       CorridorBuild& out, TravelLimit& limit) {
  if (!std::isfinite(lead.s)) return;
  out.lead_gap = lead.s - (w.ego_s + w.front);
  const double a_idm = idm_acceleration(r.ego.v, r.target_speed, out.lead_gap, lead.speed, r.idm);
  out.target_speed = std::clamp(r.ego.v + a_idm * r.idm.horizon, 0.0, r.target_speed);
  const double lead_limit =
      std::max(0.0, lead.s + lead.speed * r.idm.horizon - r.idm.min_gap - w.ego_s);
  limit.lower(lead_limit, TravelStop::named(StopReason::kBehindLead, lead.id));
}

void limit_at_light(const CorridorRequest& r, const Window& w, TravelLimit& limit) {
  // Red (and yellow, where the car can still stop comfortably) means stop at the line.
  if (r.signal_distance < 0.0) return;
  const char st = r.signal_state;
  const bool red = st == 'r' || st == 'R' || st == 'u';
  const bool yellow = st == 'y' || st == 'Y';
  const double comfortable = r.ego.v * r.ego.v / (2.0 * 2.5) + 1.0;
  if ((red && r.signal_distance > 0.3 * comfortable) ||
      (yellow && r.signal_distance > comfortable)) {
    limit.lower(
        std::max(0.0, w.front + r.signal_distance - 1.0),
        TravelStop::named(red ? StopReason::kRedLight : StopReason::kYellowLight, r.signal_id));
  }
}

void limit_before_junction(const CorridorRequest& r, const Window& w, const Lead& lead,
                           TravelLimit& limit) {
  // Limits where the car stops unless the situation changes: a blocked corridor, a lead vehicle
  // that stands (a moving one's limit moves on with it). Where a plan only ends slowly, holding
  // it before a junction left two runs waiting where they had room (hersfeld_passable-2, -62).
  constexpr double kStanding = 0.5;   // [m/s]
  constexpr double kPastLimit = 0.4;  // the bumper ahead of the limited front circle [m]
  constexpr double kMargin = 1.0;     // the front circle's hold before the junction [m]
  if (r.junctions == nullptr || !std::isfinite(limit.limit)) return;
  const StopReason why = limit.stop.reason;
  const bool stops = why == StopReason::kBlocked || why == StopReason::kBlockedByOncoming ||
                     why == StopReason::kCorridorFolds ||
                     (why == StopReason::kBehindLead && lead.speed < kStanding);
  if (!stops) return;
  const double front = w.ego_s + limit.limit + kPastLimit;
  const PlannedStop stop{w.ego_s + w.front, r.ego.v, front, front - r.vehicle.length,
                         r.path->length()};
  const int j = junction_blocked(*r.junctions, stop, 3.0, kMargin);
  if (j < 0) return;
  // Never behind where the front circle stands now (a limit behind it has no plan).
  const double circle = w.front - 0.5;
  limit.limit = std::max((*r.junctions)[j].a - kMargin - w.ego_s, circle);
}

}  // namespace sim::corridor
