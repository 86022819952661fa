#include "sim/loop/replanner.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

using planner::PlanResult;

const char* to_string(KeptPlan k) {
  switch (k) {
    case KeptPlan::kNotRetried:
      return "";
    case KeptPlan::kWarm:
      return "warm";
    case KeptPlan::kCold:
      return "cold";
    case KeptPlan::kOtherGuess:
      return "other_guess";
    case KeptPlan::kTight:
      return "tight";
    case KeptPlan::kBendSpeed:
      return "bend_speed";
  }
  return "?";
}

double curve_speed(const planner::Polyline2& ref, planner::Point2 p, double behind, double ahead,
                   double centri_max) {
  if (ref.size() < 3) return INFINITY;
  size_t near = 0;
  double best = INFINITY;
  for (size_t k = 0; k < ref.size(); ++k) {
    const double d = std::hypot(ref[k].x - p.x, ref[k].y - p.y);
    if (d < best) {
      best = d;
      near = k;
    }
  }
  // Arc length of each sample.
  std::vector<double> s(ref.size(), 0.0);
  for (size_t k = 1; k < ref.size(); ++k)
    s[k] = s[k - 1] + std::hypot(ref[k].x - ref[k - 1].x, ref[k].y - ref[k - 1].y);
  auto at = [&](double q) {
    q = std::clamp(q, 0.0, s.back());
    const size_t i = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), q) - s.begin());
    const size_t b = std::min(std::max<size_t>(i, 1), ref.size() - 1), a = b - 1;
    const double f = s[b] > s[a] ? (q - s[a]) / (s[b] - s[a]) : 0.0;
    return planner::Point2{ref[a].x + f * (ref[b].x - ref[a].x),
                           ref[a].y + f * (ref[b].y - ref[a].y)};
  };
  double kmax = 0.0;
  const double h = 1.5;
  for (double q = s[near] - behind; q <= s[near] + ahead; q += 0.5) {
    if (q - h < 0.0 || q + h > s.back()) continue;
    const planner::Point2 a = at(q - h), b = at(q), c = at(q + h);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double la = std::hypot(b.x - a.x, b.y - a.y), lb = std::hypot(c.x - b.x, c.y - b.y),
                 lc = std::hypot(c.x - a.x, c.y - a.y);
    if (la * lb * lc > 1e-9) kmax = std::max(kmax, std::abs(2.0 * cross) / (la * lb * lc));
  }
  return kmax > 1e-6 ? std::sqrt(centri_max / kmax) : INFINITY;
}

double bend_rescue_speed(const planner::PlanningProblem& p, double centri_acc_max) {
  // Half the limit: at the full limit the rescue still ended infeasible before the bends of
  // hersfeld_passable-45 and -80 (4.2 and 3.9 m/s), at half of it both solved (3.0, 2.7 m/s).
  constexpr double kShare = 0.5;
  constexpr double kBehind = 5.0;  // [m]
  constexpr double kLower = 0.9;   // a cap above 90 % of the target is no different problem
  const double reach = std::max(p.start.v, p.target_speed) * p.horizon;
  const double v =
      curve_speed(p.reference, {p.start.x, p.start.y}, kBehind, reach, kShare * centri_acc_max);
  return v < kLower * p.target_speed ? v : INFINITY;
}

bool plan_ends_slow(const PlanResult& r, const planner::PlanningProblem& p, bool has_lead,
                    double centri_acc_max) {
  if (has_lead || !planner::has_trajectory(r.status)) return false;
  // A travel limit explains a slow end only where the plan ends near it. Any limit used to switch
  // the rule off, and a plan stopping behind a parked car 60-150 m before the route's end was
  // never rescued while the car could still swerve (issue 8, class 1).
  constexpr double kNearLimit = 10.0;  // [m]
  if (p.max_travel >= 0.0) {
    double travelled = 0.0;
    for (size_t k = 1; k < r.states.size(); ++k)
      travelled += std::hypot(r.states[k].x - r.states[k - 1].x, r.states[k].y - r.states[k - 1].y);
    if (travelled > p.max_travel - kNearLimit) return false;
  }
  const planner::State& end = r.states.back();
  return end.v < 0.3 * p.target_speed &&
         end.v < 0.3 * curve_speed(r.used_reference, {end.x, end.y}, 5.0, 15.0, centri_acc_max);
}

RescueTrigger RescuePolicy::trigger(const PlanResult& r, const planner::PlanningProblem& p,
                                    bool has_lead, double t, double s_ego) {
  while (!progress_.empty() && progress_.front().first < t - check_.window_s - 0.05)
    progress_.pop_front();
  const bool has_plan = planner::has_trajectory(r.status);
  // A warm start that fails (it timed out or converged to an infeasible point): the shifted plan
  // can sit in a basin the P-controller guess avoids.
  if (r.warm_started && !has_plan) return RescueTrigger::kWarmFailed;
  // A cold solve cut off at the cycle's budget may converge with the rescue's: with a predicted
  // vehicle the warm start is often dropped (it runs into the vehicle), and the cold solve then
  // needed 83 iterations where the cycle has 60 (hersfeld_passable-56).
  if (!r.warm_started && r.status == planner::PlanStatus::kTimeout)
    return RescueTrigger::kColdTimedOut;
  if (!has_plan || !r.warm_started) return RescueTrigger::kNone;
  // A warm start can stay in the local optimum of stopping before an obstacle it could pass
  // (the previous plans approached it slowing down): the plan barely moves in its first seconds
  // although the target speed and the travel limit allow it, and the ego has not been getting
  // anywhere either.
  const bool full_window =
      !progress_.empty() && progress_.front().first <= t - check_.window_s + 0.05;
  const double ego_progress = full_window ? s_ego - progress_.front().second : INFINITY;
  const double room = p.max_travel >= 0.0 ? std::max(0.0, p.max_travel - front_m_) : -1.0;
  const bool stalled =
      plan_ends_slow(r, p, has_lead, centri_acc_max_) ||
      is_stall(planned_distance(r.states, p.dt, check_),
               stall_allowance(p.start.v, p.target_speed, room, check_), ego_progress, check_);
  if (!stalled) return RescueTrigger::kNone;
  // Past kFreeRescues fruitless rescues in a row, only every kRescueEvery-th stalled cycle.
  if (skip_ > 0) {
    --skip_;
    return RescueTrigger::kNone;
  }
  return RescueTrigger::kStalled;
}

std::optional<planner::PlanningProblem> RescuePolicy::slowed_for_bend(
    const planner::PlanningProblem& p) const {
  const double v = bend_rescue_speed(p, centri_acc_max_);
  if (!std::isfinite(v)) return std::nullopt;
  planner::PlanningProblem slow = p;
  slow.target_speed = v;
  return slow;
}

bool RescuePolicy::drives_farther(const PlanResult& slow, const PlanResult& stalled, double dt) {
  if (!planner::has_trajectory(slow.status)) return false;
  // Within the stall's window, as the stall was found: a stalled plan can reach farther by the
  // horizon's end than a slow one and still never start (berlin_narrow-16: it stands 1 s while
  // steering, then drives 4.9 m; a cold plan at 1 m/s from there covers 2.4 m).
  if (planned_distance(slow.states, dt, check_) <= planned_distance(stalled.states, dt, check_))
    return false;
  fruitless_ = 0;
  skip_ = 0;
  return true;
}

KeptPlan RescuePolicy::merge(PlanResult* r, PlanResult cold, RescueTrigger why) {
  const double both_ms = r->timing.total_ms + cold.timing.total_ms;
  const int both_it = r->iterations + cold.iterations;
  const bool any_cut = r->cut_off_by_time || cold.cut_off_by_time;
  KeptPlan kept = KeptPlan::kWarm;
  if (planner::has_trajectory(cold.status) &&
      (why != RescueTrigger::kStalled || cold.objective < r->objective)) {
    *r = std::move(cold);
    kept = KeptPlan::kCold;
    fruitless_ = 0;
  } else if (why == RescueTrigger::kStalled && ++fruitless_ >= kFreeRescues) {
    skip_ = kRescueEvery - 1;
  }
  r->timing.total_ms = both_ms;
  r->iterations = both_it;
  r->cut_off_by_time = any_cut;
  return kept;
}

void WarmStartMemory::keep(const PlanResult& r, double t) {
  warm_ = r.warm_start;
  t_ = t;
  have_ = true;
}

PlannedCycle Replanner::plan(const planner::PlanningProblem& p, bool has_lead, double t,
                             double s_ego, const planner::PlanningProblem* tight) {
  PlannedCycle out;
  // Shifted by the time since the last successful plan (one period normally, more after failed
  // cycles).
  out.elapsed_s = memory_.elapsed(t);
  out.result = cycle_(p, memory_.offer(), out.elapsed_s);
  const bool cycle_warm = out.result.warm_started;
  const RescueTrigger why = policy_.trigger(out.result, p, has_lead, t, s_ego);
  if (why != RescueTrigger::kNone) {
    PlanResult cold = rescue_(p, nullptr, 0.0);
    out.retry_iterations = cold.iterations;
    out.kept = policy_.merge(&out.result, std::move(cold), why);
    ++retried_cycles_;
    // A stall the cold solve did not improve: before a sharp turn the warm plans slow towards a
    // pose from which the turn cannot be made, while the full target speed carries the cold
    // iterates into the corridor's sides (hersfeld_passable-63: infeasible at 8.8 m/s, optimal
    // through the turn at 1.5-3.5 m/s from the same cycle).
    if (why == RescueTrigger::kStalled && out.kept == KeptPlan::kWarm) slow_down_stall(p, &out);
  }
  const auto failed = [&] { return !planner::has_trajectory(out.result.status); };
  if (failed() && !p.moving_obstacles.empty() && other_guess_)
    absorb(other_guess_(p, nullptr, 0.0), KeptPlan::kOtherGuess, &out);
  if (failed() && tight != nullptr && !tight->moving_obstacles.empty())
    absorb(rescue_(*tight, nullptr, 0.0), KeptPlan::kTight, &out);
  // Only for a cycle that had no warm start (a start from standstill, or after a second of
  // failures): with one, the failed cycle drives the rest of the previous plan and the warm
  // plans that follow recover, where a slower plan kept instead changed the approach to the bend
  // and the runs ended stuck or planner_failure (hersfeld_passable-2, -8).
  if (failed() && !cycle_warm) {
    if (const auto slow = policy_.slowed_for_bend(p))
      absorb(rescue_(*slow, nullptr, 0.0), KeptPlan::kBendSpeed, &out);
  }
  policy_.record_progress(t, s_ego);
  return out;
}

void Replanner::slow_down_stall(const planner::PlanningProblem& p, PlannedCycle* out) {
  const std::optional<planner::PlanningProblem> slow = policy_.slowed_for_bend(p);
  if (!slow) return;
  PlanResult y = rescue_(*slow, nullptr, 0.0);
  const bool keep = policy_.drives_farther(y, out->result, p.dt);
  absorb(std::move(y), KeptPlan::kBendSpeed, out, keep);
}

void Replanner::absorb(PlanResult y, KeptPlan kept, PlannedCycle* out) {
  const bool keep = planner::has_trajectory(y.status);
  absorb(std::move(y), kept, out, keep);
}

void Replanner::absorb(PlanResult y, KeptPlan kept, PlannedCycle* out, bool keep) {
  PlanResult& r = out->result;
  out->retry_iterations += y.iterations;
  const double both_ms = r.timing.total_ms + y.timing.total_ms;
  const int both_it = r.iterations + y.iterations;
  const bool any_cut = r.cut_off_by_time || y.cut_off_by_time;
  if (keep) {
    r = std::move(y);
    out->kept = kept;
  }
  r.timing.total_ms = both_ms;
  r.iterations = both_it;
  r.cut_off_by_time = any_cut;
  ++retried_cycles_;
}

}  // namespace sim
