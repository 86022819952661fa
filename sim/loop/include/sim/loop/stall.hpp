#pragma once
// When a warm-started plan has stalled (issue 8, class 1): the plan barely moves in its first
// seconds although the road, the target speed and the travel limit let the car drive on, and the
// ego itself has not been getting anywhere. The loop then re-solves the cycle cold.

#include <vector>

#include "planner/types.hpp"

namespace sim {

struct StallCheck {
  double window_s = 2.0;  ///< planned distance counted over the plan's first window_s [s]
  double accel = 1.0;     ///< a careful driver's start-up acceleration for the allowance [m/s^2]
  double ratio = 0.3;     ///< a stall plans less than ratio x the allowance
  double min_allowed_m = 0.3;  ///< below this allowance (standing at a limit) nothing stalls
  double progress_m = 1.0;     ///< the ego moved less than this over the last window_s [m]
};

/// Distance [m] a careful driver may cover within c.window_s from speed v [m/s]: accelerating at
/// c.accel up to the target speed (or holding a higher speed at the target), no farther than half
/// the room to the travel limit (room_m < 0: no limit).
double stall_allowance(double v, double target_speed, double room_m, const StallCheck& c);

/// Path length [m] of a plan's states within its first c.window_s (states dt apart).
double planned_distance(const std::vector<planner::State>& states, double dt, const StallCheck& c);

/// True if a plan that covers `planned_m` in c.window_s, where `allowed_m` is allowed, while the
/// ego moved `ego_progress_m` over the last c.window_s, has stalled.
bool is_stall(double planned_m, double allowed_m, double ego_progress_m, const StallCheck& c);

}  // namespace sim
