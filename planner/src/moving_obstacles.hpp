#pragma once
// Moving obstacles as time-indexed constraints: each collision circle of state i keeps its radius
// from each predicted box of time i dt.

#include <functional>
#include <memory>

#include "planner/initial_guess.hpp"
#include "planner/nlp.hpp"
#include "planner/types.hpp"

namespace planner {

/// The constraint family: rows (state i = 1..n-1, obstacle k, circle c), each the signed
/// distance of circle c's centre from obstacle k's box at state i's time, >= its lower bound.
std::unique_ptr<ConstraintSet> make_moving_obstacle_constraints();

/// Copies the problem's obstacles into d and sets each row's lower bound to the circles' radius;
/// where a circle of the start (now, or after the first step whatever the controls) is already
/// closer than that, the bound starts at that clearance less a band and fades back to the radius,
/// as the corridor's does. d's start, circles and dt must be set.
void set_obstacle_bounds(const PlanningProblem& p, int quadrature_order, double recovery_rate,
                         NlpData* d);

/// First state (>= 1) of `states` whose circles come closer to an obstacle than the row's lower
/// bound less `tolerance`, or -1 if none does.
int first_obstacle_conflict(const NlpData& d, const std::vector<State>& states,
                            double tolerance = 0.05);

/// First state (>= 1) of `states` where a circle is too close to an obstacle, or where the
/// corridor leaves it no lateral room beside one (every sideways shift the corridor allows is too
/// close), or -1 if there is none.
int first_room_conflict(const NlpData& d, const std::vector<State>& states);

/// An initial guess that yields to the predicted obstacles: `rollout(travel_s)` (the
/// P-controller limited to that arc length of the front bumper) is run again, its travel limited
/// to stop short of where its front is at the first room conflict (1 m, then 2, 4, ...), until it
/// has none (at most a few times). The guess of a careful driver who waits beside a parked car for
/// oncoming traffic to pass; without obstacles it is rollout(travel_s).
Trajectory yielding_guess(const NlpData& d, double travel_s,
                          const std::function<Trajectory(double)>& rollout);

}  // namespace planner
