// The closed loop's junction rule (junction_clear.hpp): where a cycle's plan stops, and the hold
// before a junction that the stop would block.

#include <cmath>

#include "sim/loop/closed_loop.hpp"

namespace sim {

using planner::PlanResult;

// Where the cycle's plan brings the car to a stop, if it does: at the travel limit if the corridor
// is blocked there or a standing lead vehicle holds it (the car stops there unless that changes:
// a plan that must stop at the limit may still run at 4 m/s at its end, hersfeld_passable-5), or
// where it would come to rest braking at kDecel after its end if it ends slowing below
// `slow_share` of the speed the road allows there (the target speed, or less in a bend: a plan
// slow for a bend is not stopping; a plan that creeps towards a car it cannot pass ends at
// 1-2 m/s).
std::optional<PlannedStop> ClosedLoop::planned_stop(const CorridorBuild& cb, const PlanResult& r,
                                                    double slow_share) const {
  constexpr double kDecel = 2.0;      // [m/s^2]
  constexpr double kPastLimit = 0.4;  // the bumper ahead of the limited front circle [m]
  const planner::State& end = r.states.back();
  double travelled = 0.0;
  for (size_t k = 1; k < r.states.size(); ++k)
    travelled += std::hypot(r.states[k].x - r.states[k - 1].x, r.states[k].y - r.states[k - 1].y);
  const double s_end = path_.project_near({end.x, end.y}, s_ego_ + travelled).s;
  const double road_speed = std::min(
      cb.target_speed,
      curve_speed(r.used_reference, {end.x, end.y}, 5.0, 15.0, setup_.limits.centri_acc_max));
  double front = INFINITY;
  if (end.v < slow_share * road_speed) front = s_end + front_m_ + end.v * end.v / (2.0 * kDecel);
  if (cb.max_travel >= 0.0 && limit_stops_car(cb))
    front = std::min(front, s_ego_ + cb.max_travel + kPastLimit);
  if (!std::isfinite(front)) return std::nullopt;
  return PlannedStop{s_ego_ + front_m_, ego_.state().v, front, front - veh_.length, path_.length()};
}

// The travel limits where the car stops unless the situation changes: a blocked corridor, and a
// lead vehicle that stands (a moving one's limit moves on with it).
bool ClosedLoop::limit_stops_car(const CorridorBuild& cb) const {
  constexpr double kStanding = 0.5;  // [m/s]
  switch (cb.stop.reason) {
    case StopReason::kBlocked:
    case StopReason::kBlockedByOncoming:
    case StopReason::kCorridorFolds:
      return true;
    case StopReason::kBehindLead:
      for (const Actor& a : actors_)
        if (a.id == cb.lead_id) return a.speed < kStanding;
      return false;
    default:
      return false;
  }
}

// Don't block the junction (junction_clear.hpp): a plan that stops with the car's body in a
// junction it has not entered yet is planned again to hold the car before the junction, and the
// car is held until a plan no longer stops in it (stopping: below 80 % of the road's speed then,
// against 50 % before, so that a hold does not flicker; a long junction is not cleared within
// the horizon from a standstill, real_hersfeld_bend_oncoming).
void ClosedLoop::keep_junction_clear(const CorridorBuild& cb, PlannedCycle* pc) {
  constexpr double kMargin = 1.0;     // the front circle's hold before the junction [m]
  constexpr double kHeldSlack = 2.0;  // how far a held bumper may stand past its start [m]
  const int held_at = held_at_;
  held_at_ = -1;
  if (!planner::has_trajectory(pc->result.status)) return;
  const std::optional<PlannedStop> stop = planned_stop(cb, pc->result, held_at >= 0 ? 0.8 : 0.5);
  if (!stop) return;
  int j = -1;
  if (held_at >= 0 && held_at == junction_ahead(junctions_, stop->ego_front, kHeldSlack)) {
    const JunctionSpan& h = junctions_[held_at];
    if (stop->stop_front > h.a && stop->stop_rear < h.b) j = held_at;
  } else {
    j = junction_blocked(junctions_, *stop, 3.0, kMargin);
  }
  if (j < 0) return;
  // Not behind where the front circle stands (a limit behind it has no plan).
  const double limit = std::max(junctions_[j].a - kMargin - s_ego_, front_m_ - 0.5);
  if (cb.max_travel >= 0.0 && cb.max_travel <= limit) return;
  CorridorBuild held = cb;
  held.max_travel = limit;
  replanner_.replan_held(problem_for(held), pc);
  if (pc->kept == KeptPlan::kHeld) held_at_ = j;
}

}  // namespace sim
