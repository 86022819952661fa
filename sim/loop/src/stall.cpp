#include "sim/loop/stall.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

double stall_allowance(double v, double target_speed, double room_m, const StallCheck& c) {
  const double T = c.window_s;
  double reach;
  if (v >= target_speed) {
    reach = target_speed * T;
  } else {
    const double t1 = std::min(T, (target_speed - v) / c.accel);
    reach = v * t1 + 0.5 * c.accel * t1 * t1 + target_speed * (T - t1);
  }
  if (room_m >= 0.0) reach = std::min(reach, 0.5 * room_m);
  return std::max(0.0, reach);
}

double planned_distance(const std::vector<planner::State>& states, double dt, const StallCheck& c) {
  const int last = std::min<int>(static_cast<int>(states.size()) - 1,
                                 static_cast<int>(std::lround(c.window_s / dt)));
  double d = 0.0;
  for (int k = 1; k <= last; ++k)
    d += std::hypot(states[k].x - states[k - 1].x, states[k].y - states[k - 1].y);
  return d;
}

bool is_stall(double planned_m, double allowed_m, double ego_progress_m, const StallCheck& c) {
  return allowed_m >= c.min_allowed_m && planned_m < c.ratio * allowed_m &&
         ego_progress_m < c.progress_m;
}

}  // namespace sim
